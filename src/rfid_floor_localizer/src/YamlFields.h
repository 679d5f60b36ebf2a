// Internal to the rfid_floor_localizer library: strict reading of its two YAML files (floor map, localizer
// config). Every refusal is std::runtime_error "<file>: <place> (line n): <problem>" (the file first, as every
// loader of the project), so that a user can find and fix the value. (rfid_sensor_model has the same kind of
// helpers, but private to its library.)
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace rfid_floor_localizer {

class YamlFields {
 public:
  explicit YamlFields(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& place, const YAML::Node& node, const std::string& problem) const;
  [[noreturn]] void fail(const std::string& problem) const;

  // The file's root; unreadable files and YAML syntax errors (a truncated file, mostly) are refused.
  YAML::Node load() const;

  // `map` must be a mapping with unique keys, all in `allowed`, and every key of `required`.
  void checkKeys(const YAML::Node& map, const std::string& place, const std::vector<std::string>& allowed,
                 const std::vector<std::string>& required = {}) const;

  double finite(const YAML::Node& node, const std::string& place) const;
  // Integers in [min, max] (no fraction, no exponent).
  long long integer(const YAML::Node& node, const std::string& place, long long min, long long max) const;
  std::uint64_t unsignedInteger(const YAML::Node& node, const std::string& place) const;
  bool boolean(const YAML::Node& node, const std::string& place) const;
  std::string string(const YAML::Node& node, const std::string& place) const;
  // A sequence of finite numbers with a size in [min_size, max_size].
  std::vector<double> finiteSequence(const YAML::Node& node, const std::string& place, std::size_t min_size,
                                     std::size_t max_size) const;

 private:
  std::string path_;
};

}  // namespace rfid_floor_localizer
