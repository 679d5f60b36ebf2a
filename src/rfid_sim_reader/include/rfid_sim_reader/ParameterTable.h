// One table per parameter struct: name, address, allowed range, unit and source. The same table reads the
// struct from YAML (scenario files), from the ROS parameter server (nodes), validates it (a bad value ->
// message naming the parameter and its range) and documents it, so the four can never disagree.
#pragma once

#include <string>
#include <vector>

namespace rfid_sim_reader {

class YamlMap;

struct ParameterEntry {
  std::string name;
  double* value;
  double min;
  double max;
  std::string doc;  // unit and source (paper or physics)
};

class ParameterTable {
 public:
  explicit ParameterTable(std::string owner) : owner_(std::move(owner)) {}
  void add(const std::string& name, double& value, double min, double max, const std::string& doc);
  // Reads every key of `map` that names a parameter; keys in `ignore` are left to the caller.
  // Unknown keys are refused by the caller's YamlMap::finish().
  void read(YamlMap& map) const;
  // Throws ConfigError naming the parameter and its allowed range.
  void validate() const;
  const std::vector<ParameterEntry>& entries() const { return entries_; }
  ParameterEntry* find(const std::string& name);

 private:
  std::string owner_;
  std::vector<ParameterEntry> entries_;
};

}  // namespace rfid_sim_reader
