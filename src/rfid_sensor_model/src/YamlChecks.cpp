#include "YamlChecks.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace rfid_sensor_model {
namespace yaml_checks {

void fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  std::string where = path;
  if (node.IsDefined() && node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  throw std::runtime_error(where + ": " + what);
}

YAML::Node loadFile(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw std::runtime_error(path + ": cannot open file");
  try {
    return YAML::Load(probe);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

void checkKeys(const std::string& path, const YAML::Node& node, const std::string& where,
               std::initializer_list<const char*> allowed, std::initializer_list<const char*> required) {
  if (!node.IsMap()) fail(path, node, where + " must be a map");
  std::vector<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* a) { return key == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(path, entry.first, "unknown key '" + key + "' in " + where + " (allowed: " + list + ")");
    }
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      fail(path, entry.first, "duplicate key '" + key + "' in " + where);
    }
    seen.push_back(key);
  }
  for (const char* r : required) {
    if (std::find(seen.begin(), seen.end(), r) == seen.end()) {
      fail(path, node, "missing key '" + std::string(r) + "' in " + where);
    }
  }
}

YAML::Node child(const std::string& path, const YAML::Node& map, const std::string& key,
                 const std::string& where) {
  const YAML::Node c = map[key];
  if (!c.IsDefined() || c.IsNull()) fail(path, map, "missing key '" + key + "' in " + where);
  return c;
}

double readFinite(const std::string& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(path, node, what + " must be a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, node, what + " must be a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(path, node, what + " must be finite, got '" + node.Scalar() + "'");
  return v;
}

long long readInteger(const std::string& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(path, node, what + " must be an integer");
  try {
    return node.as<long long>();
  } catch (const YAML::Exception&) {
    fail(path, node, what + " must be an integer, got '" + node.Scalar() + "'");
  }
}

std::string readString(const std::string& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(path, node, what + " must be a string");
  return node.Scalar();
}

std::vector<double> readFiniteSequence(const std::string& path, const YAML::Node& node,
                                       const std::string& what, long long expected_size) {
  if (!node.IsSequence()) fail(path, node, what + " must be a sequence");
  if (expected_size >= 0 && static_cast<long long>(node.size()) != expected_size) {
    fail(path, node, what + " has " + std::to_string(node.size()) + " values, expected " +
                         std::to_string(expected_size));
  }
  std::vector<double> values;
  values.reserve(node.size());
  std::size_t i = 0;
  for (const auto& element : node) {
    if (element.IsScalar()) {  // fast path; the message is built only on failure
      char* end = nullptr;
      const std::string& text = element.Scalar();
      const double v = std::strtod(text.c_str(), &end);
      if (end != text.c_str() && *end == '\0' && std::isfinite(v)) {
        values.push_back(v);
        ++i;
        continue;
      }
    }
    values.push_back(readFinite(path, element, what + "[" + std::to_string(i) + "]"));
    ++i;
  }
  return values;
}

}  // namespace yaml_checks
}  // namespace rfid_sensor_model
