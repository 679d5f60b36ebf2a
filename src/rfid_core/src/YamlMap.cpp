#include "rfid_core/YamlMap.h"

#include "rfid_core/ConfigError.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

namespace rfid_core {

namespace {
int lineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 1; }  // 1: a node built here (an empty file)
}  // namespace

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (!node_.IsMap()) fail(node_, "expected a mapping (key: value)");
  std::map<std::string, int> seen;
  for (const auto& kv : node_) {
    // A key that is itself a list or mapping ({[a]: 1}) has no name to look up or report.
    if (!kv.first.IsScalar()) fail(kv.first, "a key must be a plain name, not a list or mapping");
    const std::string key = kv.first.Scalar();
    if (seen.count(key)) fail(kv.first, "duplicate key '" + key + "' (first at line " + std::to_string(seen[key]) + ")");
    seen[key] = lineOf(kv.first);
  }
}

YamlMap YamlMap::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // empty, or only comments: no key set
  if (!root.IsMap()) throw ConfigError(path + ":1: expected a mapping at the top level");
  return YamlMap(root, path, "");
}

void YamlMap::fail(const YAML::Node& at, const std::string& problem) const {
  std::string place = file_ + ":" + std::to_string(lineOf(at)) + ": ";
  if (!where_.empty()) place += where_ + ": ";
  throw ConfigError(place + problem);
}

void YamlMap::ask(const std::string& key) const {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
}

bool YamlMap::has(const std::string& key) const {
  ask(key);
  return static_cast<bool>(node_[key]);
}

YAML::Node YamlMap::get(const std::string& key) {
  ask(key);
  YAML::Node value = node_[key];
  if (!value) fail(node_, "missing required field '" + key + "'");
  used_.insert(key);
  return value;
}

double YamlMap::finiteNumber(const YAML::Node& value, const std::string& what) const {
  if (!value.IsScalar()) fail(value, "'" + what + "' must be a number");
  double x = 0.0;
  try {
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(value, "'" + what + "' must be a number, got '" + value.Scalar() + "'");
  }
  if (!std::isfinite(x)) fail(value, "'" + what + "' must be finite, got '" + value.Scalar() + "'");
  return x;
}

double YamlMap::number(const std::string& key) { return finiteNumber(get(key), key); }

double YamlMap::number(const std::string& key, double fallback) {
  return has(key) ? number(key) : fallback;
}

int YamlMap::integer(const std::string& key, int fallback) {
  if (!has(key)) return fallback;
  YAML::Node value = get(key);
  const double x = finiteNumber(value, key);
  if (std::floor(x) != x || std::fabs(x) > 2e9) fail(value, "'" + key + "' must be an integer");
  return static_cast<int>(x);
}

long long YamlMap::integer(const std::string& key, long long min, long long max) {
  YAML::Node value = get(key);
  const std::string text = value.IsScalar() ? value.Scalar() : "";
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
    fail(value, "'" + key + "' must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]" +
                    (value.IsScalar() ? ", got '" + text + "'" : ""));
  }
  return v;
}

std::uint64_t YamlMap::unsignedInteger(const std::string& key, std::uint64_t fallback) {
  if (!has(key)) return fallback;
  YAML::Node value = get(key);
  const std::string text = value.IsScalar() ? value.Scalar() : "";
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  // strtoull accepts "-1" (and wraps it): refuse any sign.
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE) {
    fail(value, "'" + key + "' must be an integer in [0, 2^64)" + (value.IsScalar() ? ", got '" + text + "'" : ""));
  }
  return static_cast<std::uint64_t>(v);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  YAML::Node value = get(key);
  try {
    return value.as<bool>();
  } catch (const YAML::Exception&) {
    fail(value, "'" + key + "' must be true or false");
  }
}

std::string YamlMap::text(const std::string& key) {
  YAML::Node value = get(key);
  if (!value.IsScalar()) fail(value, "'" + key + "' must be a string");
  return value.Scalar();
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) {
  return has(key) ? text(key) : fallback;
}

std::vector<double> YamlMap::numbersOf(const YAML::Node& item, int size, const std::string& what) const {
  if (!item.IsSequence()) fail(item, "'" + what + "' must be a list of numbers");
  if (size >= 0 && static_cast<int>(item.size()) != size)
    fail(item, "'" + what + "' must have " + std::to_string(size) + " numbers, has " + std::to_string(item.size()));
  std::vector<double> out;
  out.reserve(item.size());
  std::size_t index = 0;
  for (const auto& v : item) {
    // Model files hold lists of 10^5..10^6 numbers: strtod first (as<double> goes through a stringstream),
    // the checked conversion and its message only for what strtod does not take.
    if (v.IsScalar()) {
      const std::string& text = v.Scalar();
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      if (end != text.c_str() && *end == '\0' && std::isfinite(x)) {
        out.push_back(x);
        ++index;
        continue;
      }
    }
    try {
      out.push_back(finiteNumber(v, what));
    } catch (const ConfigError& e) {
      throw ConfigError(std::string(e.what()) + " (element " + std::to_string(index) + ")");
    }
    ++index;
  }
  return out;
}

std::vector<double> YamlMap::numbers(const std::string& key, int size) { return numbersOf(get(key), size, key); }

Eigen::Vector3d YamlMap::vector3(const std::string& key) {
  const auto v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

YamlMap YamlMap::map(const std::string& key) {
  YAML::Node value = get(key);
  return YamlMap(value, file_, where_.empty() ? key : where_ + "." + key);
}

YAML::Node YamlMap::sequence(const std::string& key) {
  YAML::Node value = get(key);
  if (!value.IsSequence()) fail(value, "'" + key + "' must be a list");
  return value;
}

YamlMap YamlMap::element(const YAML::Node& item, std::size_t index, const std::string& sequence_key) const {
  const std::string prefix = where_.empty() ? sequence_key : where_ + "." + sequence_key;
  return YamlMap(item, file_, prefix + "[" + std::to_string(index) + "]");
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (used_.count(key)) continue;
    std::string allowed;
    for (const auto& a : asked_) allowed += (allowed.empty() ? "" : ", ") + a;
    // A table of 70 parameters is better read in its documentation (--print-parameters) than in one line.
    if (asked_.size() > 16) allowed.clear();
    fail(kv.first, "unknown key '" + key + "'" + (allowed.empty() ? "" : " (allowed: " + allowed + ")"));
  }
}

}  // namespace rfid_core
