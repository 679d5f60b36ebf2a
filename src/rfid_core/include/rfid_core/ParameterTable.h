// One table per parameter struct: name, address, type, allowed range and documentation of every parameter.
// The same table reads the struct from YAML (config and scenario files, `--config`), from the ROS parameter
// server (rfid_core/ros/ParameterReading.h), from command-line flags (declareFlags/applyFlags), validates it
// (a bad value -> a message naming the parameter and its range) and documents it (print()), so these can
// never disagree: the range of a parameter is written once, in its add() call.
//
// Names with '/' are nested: "motion/rot_per_rot" is the key rot_per_rot of the mapping motion in YAML and
// the private parameter ~motion/rot_per_rot in ROS. The default of an entry is the value its field holds
// when the table is built (the struct's initializer), which is what print() reports.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rfid_core {

class CommandLine;
class YamlMap;

// The one range check of the ROS-free cores' validate() for values outside a table: a value outside
// [lo, hi] (or NaN) is refused with std::invalid_argument naming the parameter, its value and the range.
void requireRange(const std::string& name, double value, double lo, double hi);

// A parameter refused by validate(): what() is "<owner> parameter '<name>' <problem>"; name() and problem()
// let a node report it as "parameter /node/<name>: <problem>".
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(const std::string& owner, const std::string& name, const std::string& problem)
      : std::invalid_argument(owner + " parameter '" + name + "' " + problem), name_(name), problem_(problem) {}
  const std::string& name() const { return name_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string name_, problem_;
};

struct ParameterEntry {
  // Stores a value read from YAML (a file, a ROS parameter, a flag); calls `fail` with the problem
  // ("must be a number, got 'x'", "value 5 is outside the allowed range [0, 1]") if it cannot.
  using Fail = std::function<void(const std::string& problem)>;

  std::string name;
  std::string type;   // "real", "integer", "bool", "text", "one of", "list of text", "list of 3 reals", ...
  std::string range;  // "[0, 1]", "mcpf, qekf, qefir", "" (any)
  std::string doc;    // unit first, then meaning and source
  std::string default_value;  // YAML text of the value when the table was built
  std::function<void(const YAML::Node& value, const Fail& fail)> set;
  std::function<YAML::Node()> get;
  std::function<std::string()> check;  // "" or the problem with the current value
};

class ParameterTable {
 public:
  explicit ParameterTable(std::string owner) : owner_(std::move(owner)) {}

  // A finite real in [min, max].
  ParameterTable& add(const std::string& name, double& value, double min, double max, const std::string& doc);
  // A finite real that is 0 (the feature is off) or in [min, max].
  ParameterTable& addRealOrOff(const std::string& name, double& value, double min, double max,
                               const std::string& doc);
  // An integer in [min, max] ("5" and "5.0" accepted, "5.5" refused).
  ParameterTable& add(const std::string& name, int& value, int min, int max, const std::string& doc);
  ParameterTable& add(const std::string& name, std::uint64_t& value, std::uint64_t max, const std::string& doc);
  ParameterTable& add(const std::string& name, bool& value, const std::string& doc);
  // Text; an empty value is refused unless `allow_empty`.
  ParameterTable& addText(const std::string& name, std::string& value, bool allow_empty, const std::string& doc);
  // Text that must be one of `choices`.
  ParameterTable& addChoice(const std::string& name, std::string& value, std::vector<std::string> choices,
                            const std::string& doc);
  // An enumeration kept as an enum by its struct, named in YAML by `choices`.
  template <class E>
  ParameterTable& addChoice(const std::string& name, E& value, std::vector<std::pair<std::string, E>> choices,
                            const std::string& doc);
  // A list of non-empty texts; a single text "a, b" is split at commas (a ROS launch <param> is a string).
  ParameterTable& addTexts(const std::string& name, std::vector<std::string>& value, const std::string& doc);
  // A list of `size` finite reals in [min, max] (size < 0: any length).
  ParameterTable& addReals(const std::string& name, std::vector<double>& value, int size, double min, double max,
                           const std::string& doc);
  // An Eigen matrix or vector of finite reals in [min, max], as a list of its entries row by row.
  template <class Matrix>
  ParameterTable& addMatrix(const std::string& name, Matrix& value, double min, double max, const std::string& doc);
  // A list of integers in [min, max] (any length).
  ParameterTable& addIntegers(const std::string& name, std::vector<int>& value, int min, int max,
                              const std::string& doc);
  // Anything else (a polygon, a matrix): the entry as the caller builds it (name, doc and default filled in).
  ParameterTable& addEntry(ParameterEntry entry);

  // Reads every entry whose key is present in `map` (nested names from its sub-mappings, whose unknown keys
  // are refused); the caller's finish() refuses unknown keys of `map` itself. Range errors name file:line.
  void read(YamlMap& map) const;
  // read() and finish(): every key of `map` must be a parameter of this table.
  void readAll(YamlMap& map) const;
  // Throws ParameterError (a std::invalid_argument) naming the owner, the parameter, its value and what is allowed.
  void validate() const;

  // Command-line flags of the offline twins: --<name> with '/' and '_' written as '-' ("--motion-rot-per-rot").
  static std::string flagName(const std::string& name);
  void declareFlags(CommandLine& command_line) const;
  // Stores every declared flag that was given; a bad value throws std::invalid_argument naming the flag.
  void applyFlags(const CommandLine& command_line) const;

  // The table as YAML (one mapping per entry: name, type, default, range, doc), for generated docs.
  void print(YAML::Emitter& out) const;

  const std::string& owner() const { return owner_; }
  const std::vector<ParameterEntry>& entries() const { return entries_; }
  const ParameterEntry* find(const std::string& name) const;

 private:
  void readLevel(YamlMap& map, const std::string& prefix) const;

  std::string owner_;
  std::vector<ParameterEntry> entries_;
};

// YAML text of a scalar node or of a flow sequence (for defaults and messages).
std::string yamlText(const YAML::Node& node);

// The list parsing and checking of addReals, for entries that store the numbers elsewhere (addMatrix).
std::vector<double> parseReals(const YAML::Node& n, int size, double min, double max, const ParameterEntry::Fail& fail);
std::string checkReals(const std::vector<double>& values, int size, double min, double max);
YAML::Node realsNode(const std::vector<double>& values);
std::string rangeOf(double min, double max);

template <class Matrix>
ParameterTable& ParameterTable::addMatrix(const std::string& name, Matrix& value, double min, double max,
                                          const std::string& doc) {
  const int rows = static_cast<int>(value.rows()), cols = static_cast<int>(value.cols()), size = rows * cols;
  auto flat = [&value, rows, cols]() {
    std::vector<double> v;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) v.push_back(value(r, c));
    }
    return v;
  };
  ParameterEntry e;
  e.name = name;
  e.type = "list of " + std::to_string(size) + " reals" +
           (rows > 1 && cols > 1 ? " (" + std::to_string(rows) + " x " + std::to_string(cols) + ", row by row)" : "");
  e.range = rangeOf(min, max);
  e.doc = doc;
  e.set = [&value, rows, cols, size, min, max](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    const std::vector<double> v = parseReals(n, size, min, max, fail);
    for (int i = 0; i < size; ++i) value(i / cols, i % cols) = v[static_cast<std::size_t>(i)];
    (void)rows;
  };
  e.get = [flat]() { return realsNode(flat()); };
  e.check = [flat, cols, min, max]() -> std::string {
    const std::vector<double> v = flat();
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!checkReals({v[i]}, 1, min, max).empty()) {
        return "entry (row " + std::to_string(i / static_cast<std::size_t>(cols) + 1) + ", column " +
               std::to_string(i % static_cast<std::size_t>(cols) + 1) + ") " + checkReals({v[i]}, 1, min, max);
      }
    }
    return "";
  };
  return addEntry(std::move(e));
}

template <class E>
ParameterTable& ParameterTable::addChoice(const std::string& name, E& value,
                                          std::vector<std::pair<std::string, E>> choices, const std::string& doc) {
  ParameterEntry e;
  e.name = name;
  e.type = "one of";
  for (const auto& c : choices) e.range += (e.range.empty() ? "" : ", ") + c.first;
  e.doc = doc;
  e.set = [&value, choices, range = e.range](const YAML::Node& n, const ParameterEntry::Fail& fail) {
    if (!n.IsScalar()) fail("must be one of: " + range);
    for (const auto& c : choices) {
      if (c.first == n.Scalar()) {
        value = c.second;
        return;
      }
    }
    fail("value '" + n.Scalar() + "' is not one of: " + range);
  };
  e.get = [&value, choices]() {
    for (const auto& c : choices) {
      if (c.second == value) return YAML::Node(c.first);
    }
    return YAML::Node("?");
  };
  e.check = [&value, choices, range = e.range]() -> std::string {
    for (const auto& c : choices) {
      if (c.second == value) return "";
    }
    return "is not one of: " + range;
  };
  return addEntry(std::move(e));
}

}  // namespace rfid_core
