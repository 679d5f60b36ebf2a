// Internal to the rfid_sensor_model library: strict reading of the package's YAML files. Every failure
// throws std::runtime_error "<file>:<line>: <what>", so that a bad file is refused with a message a user
// can act on instead of a half-initialised model.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace rfid_sensor_model {
namespace yaml_checks {

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& what);

// Loads a file; a YAML syntax error becomes "<file>:<line>: ...".
YAML::Node loadFile(const std::string& path);

// `node` must be a map whose keys are all in `allowed` and which contains every key of `required`.
void checkKeys(const std::string& path, const YAML::Node& node, const std::string& where,
               std::initializer_list<const char*> allowed, std::initializer_list<const char*> required);

// The child `key` of a map (must exist).
YAML::Node child(const std::string& path, const YAML::Node& map, const std::string& key,
                 const std::string& where);

double readFinite(const std::string& path, const YAML::Node& node, const std::string& what);
long long readInteger(const std::string& path, const YAML::Node& node, const std::string& what);
std::string readString(const std::string& path, const YAML::Node& node, const std::string& what);
// A sequence of finite numbers; `expected_size` < 0 accepts any length.
std::vector<double> readFiniteSequence(const std::string& path, const YAML::Node& node,
                                       const std::string& what, long long expected_size);

}  // namespace yaml_checks
}  // namespace rfid_sensor_model
