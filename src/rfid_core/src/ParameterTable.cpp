#include "rfid_core/ParameterTable.h"

#include "rfid_core/CommandLine.h"
#include "rfid_core/YamlMap.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rfid_core {

void requireRange(const std::string& name, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw std::invalid_argument("parameter " + name + " = " + std::to_string(value) + " out of range [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

namespace {

// Shortest text that reads back as the same double (17 significant digits at most).
std::string realText(double v) {
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    if (std::stod(s.str()) == v) return s.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string rangeText(double lo, double hi) { return "[" + realText(lo) + ", " + realText(hi) + "]"; }

// A finite number from a scalar node, or fail.
double realOf(const YAML::Node& n, const ParameterEntry::Fail& fail) {
  if (!n.IsScalar()) fail("must be a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail("must be a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("must be a finite number, got '" + n.Scalar() + "'");
  return v;
}

double integerOf(const YAML::Node& n, const ParameterEntry::Fail& fail) {
  const double v = realOf(n, fail);
  if (v != std::floor(v)) fail("must be an integer, got '" + n.Scalar() + "'");
  return v;
}

std::string outside(const std::string& value, const std::string& range) {
  return "value " + value + " is outside the allowed range " + range;
}

}  // namespace

std::string yamlText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

ParameterTable& ParameterTable::addEntry(ParameterEntry entry) {
  entry.default_value = yamlText(entry.get());
  entries_.push_back(std::move(entry));
  return *this;
}

ParameterTable& ParameterTable::add(const std::string& name, double& value, double min, double max,
                                    const std::string& doc) {
  ParameterEntry e{name, "real", rangeText(min, max), doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, min, max](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    const double v = realOf(n, fail);
    if (!(v >= min && v <= max)) fail(outside(n.Scalar(), rangeText(min, max)));
    value = v;
  };
  e.get = [&value]() { return YAML::Node(realText(value)); };
  e.check = [&value, min, max]() -> std::string {
    return std::isfinite(value) && value >= min && value <= max ? "" : outside(realText(value), rangeText(min, max));
  };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::addRealOrOff(const std::string& name, double& value, double min, double max,
                                             const std::string& doc) {
  const std::string range = "0 (off) or " + rangeText(min, max);
  ParameterEntry e{name, "real", range, doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, min, max, range](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    const double v = realOf(n, fail);
    if (!(v == 0.0 || (v >= min && v <= max))) fail("value " + n.Scalar() + " is outside the allowed range: " + range);
    value = v;
  };
  e.get = [&value]() { return YAML::Node(realText(value)); };
  e.check = [&value, min, max, range]() -> std::string {
    return value == 0.0 || (value >= min && value <= max) ? "" : "value " + realText(value) + " is outside the allowed range: " + range;
  };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::add(const std::string& name, int& value, int min, int max, const std::string& doc) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  ParameterEntry e{name, "integer", range, doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, min, max, range](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    const double v = integerOf(n, fail);
    if (!(v >= min && v <= max)) fail(outside(n.Scalar(), range));
    value = static_cast<int>(v);
  };
  e.get = [&value]() { return YAML::Node(std::to_string(value)); };
  e.check = [&value, min, max, range]() -> std::string {
    return value >= min && value <= max ? "" : outside(std::to_string(value), range);
  };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::add(const std::string& name, std::uint64_t& value, std::uint64_t max,
                                    const std::string& doc) {
  const std::string range = "[0, " + std::to_string(max) + "]";
  ParameterEntry e{name, "integer", range, doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, max, range](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    const double v = integerOf(n, fail);
    if (!(v >= 0.0 && v <= static_cast<double>(max))) fail(outside(n.Scalar(), range));
    value = static_cast<std::uint64_t>(v);
  };
  e.get = [&value]() { return YAML::Node(std::to_string(value)); };
  e.check = [&value, max, range]() -> std::string { return value <= max ? "" : outside(std::to_string(value), range); };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::add(const std::string& name, bool& value, const std::string& doc) {
  ParameterEntry e{name, "bool", "true, false", doc, "", nullptr, nullptr, nullptr};
  e.set = [&value](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail("must be true or false");
    value = v;
  };
  e.get = [&value]() { return YAML::Node(value ? "true" : "false"); };
  e.check = []() { return std::string(); };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::addText(const std::string& name, std::string& value, bool allow_empty,
                                        const std::string& doc) {
  ParameterEntry e{name, "text", allow_empty ? "" : "not empty", doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, allow_empty](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    if (!n.IsScalar()) fail("must be a text");
    if (!allow_empty && n.Scalar().empty()) fail("must not be empty");
    value = n.Scalar();
  };
  e.get = [&value]() { return YAML::Node(value); };
  e.check = [&value, allow_empty]() -> std::string { return allow_empty || !value.empty() ? "" : "must not be empty"; };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::addChoice(const std::string& name, std::string& value,
                                          std::vector<std::string> choices, const std::string& doc) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& c : choices) pairs.emplace_back(c, c);
  return addChoice<std::string>(name, value, pairs, doc);
}

ParameterTable& ParameterTable::addTexts(const std::string& name, std::vector<std::string>& value,
                                         const std::string& doc) {
  ParameterEntry e{name, "list of text", "", doc, "", nullptr, nullptr, nullptr};
  e.set = [&value](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    std::vector<std::string> out;
    auto take = [&out, &fail](const std::string& item) {
      const auto b = item.find_first_not_of(" \t"), l = item.find_last_not_of(" \t");
      if (b == std::string::npos) fail("must not contain empty items");
      out.push_back(item.substr(b, l - b + 1));
    };
    if (n.IsScalar()) {
      std::istringstream s(n.Scalar());
      std::string item;
      while (std::getline(s, item, ',')) take(item);
    } else if (n.IsSequence()) {
      for (const auto& item : n) {
        if (!item.IsScalar()) fail("must be a list of texts");
        take(item.Scalar());
      }
    } else if (!n.IsNull()) {
      fail("must be a list of texts");
    }
    value = out;
  };
  e.get = [&value]() {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& v : value) n.push_back(v);
    return n;
  };
  e.check = []() { return std::string(); };
  return addEntry(std::move(e));
}

std::vector<double> parseReals(const YAML::Node& n, int size, double min, double max, const ParameterEntry::Fail& fail) {
  if (!n.IsSequence()) fail("must be a list of numbers");
  if (size >= 0 && static_cast<int>(n.size()) != size) {
    fail("must have " + std::to_string(size) + " numbers, has " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (const auto& item : n) {
    const double v = realOf(item, fail);
    if (!(v >= min && v <= max)) fail("has " + item.Scalar() + ", outside the allowed range " + rangeText(min, max));
    out.push_back(v);
  }
  return out;
}

std::string checkReals(const std::vector<double>& values, int size, double min, double max) {
  if (size >= 0 && static_cast<int>(values.size()) != size) return "must have " + std::to_string(size) + " numbers";
  for (const double v : values) {
    if (!(std::isfinite(v) && v >= min && v <= max)) return "has " + realText(v) + ", outside the allowed range " + rangeText(min, max);
  }
  return "";
}

YAML::Node realsNode(const std::vector<double>& values) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const double v : values) n.push_back(realText(v));
  return n;
}

std::string rangeOf(double min, double max) { return rangeText(min, max); }

ParameterTable& ParameterTable::addReals(const std::string& name, std::vector<double>& value, int size, double min,
                                         double max, const std::string& doc) {
  const std::string type = size < 0 ? "list of reals" : "list of " + std::to_string(size) + " reals";
  ParameterEntry e{name, type, rangeText(min, max), doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, size, min, max](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    value = parseReals(n, size, min, max, fail);
  };
  e.get = [&value]() { return realsNode(value); };
  e.check = [&value, size, min, max]() { return checkReals(value, size, min, max); };
  return addEntry(std::move(e));
}

ParameterTable& ParameterTable::addIntegers(const std::string& name, std::vector<int>& value, int min, int max,
                                            const std::string& doc) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  ParameterEntry e{name, "list of integers", range, doc, "", nullptr, nullptr, nullptr};
  e.set = [&value, min, max, range](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    if (!n.IsSequence()) fail("must be a list of integers");
    std::vector<int> out;
    for (const auto& item : n) {
      const double v = integerOf(item, fail);
      if (!(v >= min && v <= max)) fail("has " + item.Scalar() + ", outside the allowed range " + range);
      out.push_back(static_cast<int>(v));
    }
    value = out;
  };
  e.get = [&value]() {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const int v : value) n.push_back(std::to_string(v));
    return n;
  };
  e.check = [&value, min, max, range]() -> std::string {
    for (const int v : value) {
      if (v < min || v > max) return "has " + std::to_string(v) + ", outside " + range;
    }
    return "";
  };
  return addEntry(std::move(e));
}

const ParameterEntry* ParameterTable::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void ParameterTable::readLevel(YamlMap& map, const std::string& prefix) const {
  std::set<std::string> sub_maps;
  for (const auto& e : entries_) {
    if (e.name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = e.name.substr(prefix.size());
    const auto slash = key.find('/');
    if (slash != std::string::npos) {
      sub_maps.insert(key.substr(0, slash));
      continue;
    }
    if (!map.has(key)) continue;
    const YAML::Node value = map.take(key);
    e.set(value, [&map, &value, &e, this](const std::string& problem) {
      map.fail(value, owner_ + " parameter '" + e.name + "' " + problem);
    });
  }
  for (const auto& sub : sub_maps) {
    if (!map.has(sub)) continue;
    YamlMap m = map.map(sub);
    readLevel(m, prefix + sub + "/");
    m.finish();
  }
}

void ParameterTable::read(YamlMap& map) const { readLevel(map, ""); }

void ParameterTable::readAll(YamlMap& map) const {
  read(map);
  map.finish();
}

void ParameterTable::validate() const {
  for (const auto& e : entries_) {
    const std::string problem = e.check();
    if (!problem.empty()) {
      throw ParameterError(owner_, e.name, problem + (e.doc.empty() ? "" : " (" + e.doc + ")"));
    }
  }
}

std::string ParameterTable::flagName(const std::string& name) {
  std::string flag = name;
  for (char& c : flag) {
    if (c == '/' || c == '_') c = '-';
  }
  return flag;
}

void ParameterTable::declareFlags(CommandLine& command_line) const {
  for (const auto& e : entries_) {
    std::string help = e.doc + " (" + e.type + (e.range.empty() ? "" : " " + e.range) + ")";
    command_line.option(flagName(e.name), help, e.default_value);
  }
}

void ParameterTable::applyFlags(const CommandLine& command_line) const {
  for (const auto& e : entries_) {
    const std::string flag = flagName(e.name);
    if (!command_line.given(flag)) continue;
    YAML::Node value;
    try {
      // `--frame ""` is the empty text, not YAML's null (which an empty document is).
      value = command_line.get(flag).empty() ? YAML::Node(std::string()) : YAML::Load(command_line.get(flag));
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("--" + flag + " '" + command_line.get(flag) + "' is not a value");
    }
    e.set(value, [&flag](const std::string& problem) { throw std::invalid_argument("--" + flag + " " + problem); });
  }
}

void ParameterTable::print(YAML::Emitter& out) const {
  out << YAML::BeginSeq;
  for (const auto& e : entries_) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << e.name << YAML::Key << "type" << YAML::Value
        << e.type << YAML::Key << "default" << YAML::Value << e.default_value << YAML::Key << "range" << YAML::Value
        << e.range << YAML::Key << "doc" << YAML::Value << e.doc << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace rfid_core
