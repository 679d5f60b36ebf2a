#include "YamlFields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <stdexcept>

namespace rfid_floor_localizer {

void YamlFields::fail(const std::string& place, const YAML::Node& node, const std::string& problem) const {
  std::string where = place;
  if (node.IsDefined() && node.Mark().line >= 0) {
    const std::string line = "line " + std::to_string(node.Mark().line + 1);
    where = place.empty() ? line : place + " (" + line + ")";
  }
  throw std::runtime_error(path_ + ": " + where + ": " + problem);
}

void YamlFields::fail(const std::string& problem) const { throw std::runtime_error(path_ + ": " + problem); }

YAML::Node YamlFields::load() const {
  try {
    return YAML::LoadFile(path_);
  } catch (const YAML::BadFile&) {
    fail("cannot open the file");
  } catch (const YAML::Exception& e) {
    // e.mark is the place of the syntax error; a file cut short usually ends inside a flow collection.
    fail("line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
         ": not valid YAML (truncated?): " + e.msg);
  }
}

void YamlFields::checkKeys(const YAML::Node& map, const std::string& place, const std::vector<std::string>& allowed,
                           const std::vector<std::string>& required) const {
  if (!map.IsMap()) fail(place, map, "must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(place, kv.first, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const auto& a : allowed) known |= a == key;
    const std::string sub = place.empty() ? key : place + "." + key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(sub, kv.first, "unknown key (allowed: " + list + ")");
    }
    if (!seen.insert(key).second) fail(sub, kv.first, "duplicate key");
  }
  for (const auto& r : required) {
    if (!seen.count(r)) fail(place.empty() ? r : place + "." + r, map, "missing");
  }
}

double YamlFields::finite(const YAML::Node& node, const std::string& place) const {
  if (!node.IsScalar()) fail(place, node, "must be a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v)) fail(place, node, "must be a number, got '" + node.Scalar() + "'");
  if (!std::isfinite(v)) fail(place, node, "must be finite, got '" + node.Scalar() + "'");
  return v;
}

long long YamlFields::integer(const YAML::Node& node, const std::string& place, long long min, long long max) const {
  if (!node.IsScalar()) fail(place, node, "must be an integer");
  const std::string& text = node.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
    fail(place, node, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" +
                          text + "'");
  }
  return v;
}

std::uint64_t YamlFields::unsignedInteger(const YAML::Node& node, const std::string& place) const {
  if (!node.IsScalar()) fail(place, node, "must be an integer >= 0");
  const std::string& text = node.Scalar();
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  // strtoull accepts "-1" (and wraps it): refuse any sign.
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE) {
    fail(place, node, "must be an integer in [0, 2^64), got '" + text + "'");
  }
  return static_cast<std::uint64_t>(v);
}

bool YamlFields::boolean(const YAML::Node& node, const std::string& place) const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) fail(place, node, "must be true or false");
  return v;
}

std::string YamlFields::string(const YAML::Node& node, const std::string& place) const {
  if (!node.IsScalar()) fail(place, node, "must be a string");
  return node.Scalar();
}

std::vector<double> YamlFields::finiteSequence(const YAML::Node& node, const std::string& place, std::size_t min_size,
                                               std::size_t max_size) const {
  if (!node.IsSequence() || node.size() < min_size || node.size() > max_size) {
    const std::string size = min_size == max_size ? std::to_string(min_size)
                                                  : std::to_string(min_size) + " to " + std::to_string(max_size);
    fail(place, node, "must be a list of " + size + " numbers");
  }
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(finite(node[i], place + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace rfid_floor_localizer
