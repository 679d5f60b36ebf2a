// Every parameter of the tag mapper, node and offline twin alike, as one table: name, type, allowed range,
// unit and meaning. The defaults are the member initializers of the structs the table points into
// (TagMapperParams and its parts, TagMapperPipelineParams, TagMapperOutputParams); validate() checks every
// value against the table's range and is the one place a range is written. The node reads its ROS
// parameters by walking the table, map_tags reads the same keys from --config and as --flags, and a test
// compares config/tag_mapper.yaml with the table's defaults (test_tag_mapper_parameters.cpp).
//
// The table is plain data (ParameterEntry, with accessors into TagMapperParameters) so that it can later be
// pointed at a generic parameter table without changing its rows.
#pragma once

#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "rfid_tag_mapper/TagMapper.h"
#include "rfid_tag_mapper/TagMapperPipeline.h"

namespace rfid_tag_mapper {

// What only the node uses (the offline twin checks these but ignores them).
struct TagMapperOutputParams {
  std::string model_file;                        // antenna model YAML (required)
  std::string map_file;                          // autosave / resume file; "" = off
  double publish_rate = 1.0;                     // Hz
  std::vector<std::string> particle_tags{"*"};   // ["*"] = all, [] = none
  int particles_max_points = 50000;
  double marker_sigma = 2.0;                     // standard deviations spanned by a covariance ellipsoid
  double autosave_period = 30.0;                 // s of wall time; 0 = off
  bool resume = true;
  double diagnostics_period = 1.0;               // s of wall time
};

struct TagMapperParameters {
  TagMapperParams mapper;
  TagMapperPipelineParams pipeline;
  TagMapperOutputParams outputs;
  // Throws ParameterError naming the first parameter out of its range (the table's) or inconsistent with
  // another one (z_max < z_min, shard_index >= shard_count, ...).
  void validate() const;
};

enum class ParameterType { kDouble, kInt, kBool, kChoice, kString, kStringList };

using ParameterValue = std::variant<bool, long long, double, std::string, std::vector<std::string>>;

struct ParameterEntry {
  std::string name;  // YAML key path, nested maps joined by '.' ("kld.delta"); ROS: '/' ("kld/delta")
  ParameterType type = ParameterType::kDouble;
  double min = 0.0, max = 0.0;       // kDouble and kInt: closed range [min, max]
  std::vector<std::string> choices;  // kChoice
  std::string unit;                  // "m", "s", "Hz", ... ("" for none)
  std::string doc;
  std::function<ParameterValue(const TagMapperParameters&)> get;
  std::function<void(TagMapperParameters&, const ParameterValue&)> set;

  ParameterValue defaultValue() const { return get(TagMapperParameters{}); }
  std::string rosName() const;              // '.' -> '/'
  std::string rangeText() const;            // "[1e-09, 0.5]", "one of: tf, amcl", "" (no range)
  static std::string format(const ParameterValue& v);  // as the YAML file would write it
};

// A parameter out of range or of the wrong form; name() is the table name of the parameter.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string name, std::string detail)
      : std::invalid_argument(name + ": " + detail), name_(std::move(name)), detail_(std::move(detail)) {}
  const std::string& name() const { return name_; }
  const std::string& detail() const { return detail_; }  // the message without the name

 private:
  std::string name_, detail_;
};

// The table, in the order of config/tag_mapper.yaml.
const std::vector<ParameterEntry>& tagMapperParameterTable();
const ParameterEntry* findTagMapperParameter(const std::string& name);

// Sets a parameter from text (a command-line flag): numbers, true/false/on/off, a choice, a comma-separated
// list. Throws ParameterError on a malformed value or one outside the range.
void setTagMapperParameter(TagMapperParameters& p, const ParameterEntry& entry, const std::string& text);
// Checks one value against the entry's range (ParameterError naming it).
void checkTagMapperParameter(const ParameterEntry& entry, const ParameterValue& value);

// Overrides the values of `p` with the keys present in the YAML file; an unknown key, a value of the wrong
// type or out of range is refused with file:line (std::runtime_error). The keys found go into `given`.
void loadTagMapperParameters(const std::string& path, TagMapperParameters& p, std::set<std::string>* given = nullptr);

// Defaults that depend on another parameter: `particles` is 1000 instead of 13000 for dims "2" unless it
// was given. Call after reading every source, with the names given.
void applyDependentDefaults(TagMapperParameters& p, const std::set<std::string>& given);

}  // namespace rfid_tag_mapper
