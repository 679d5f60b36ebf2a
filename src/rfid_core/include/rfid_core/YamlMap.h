// Strict access to one YAML mapping: every key must be read (unknown keys are refused by finish()),
// required keys must exist, numbers must be finite, duplicate keys are refused. Errors name file:line.
#pragma once

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace rfid_core {

class YamlMap {
 public:
  // `where` names this mapping inside the document (e.g. "robot.odometry") for messages.
  YamlMap(const YAML::Node& node, std::string file, std::string where);

  // Loads a file and returns its top-level mapping; refuses unreadable or malformed files.
  static YamlMap loadFile(const std::string& path);

  bool has(const std::string& key) const;
  // The value of a key that must exist, marked as read (for readers that parse it themselves).
  YAML::Node take(const std::string& key) { return get(key); }
  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback);
  // A required integer in [min, max] (decimal digits only: "5.0" and "1e3" are refused).
  long long integer(const std::string& key, long long min, long long max);
  // An integer in [0, 2^64) (decimal digits only, no sign), or `fallback` if the key is absent.
  std::uint64_t unsignedInteger(const std::string& key, std::uint64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  // A sequence of exactly `size` finite numbers (size < 0: any length).
  std::vector<double> numbers(const std::string& key, int size);
  Eigen::Vector3d vector3(const std::string& key);
  YamlMap map(const std::string& key);
  // A sequence node (each element usually read with element()).
  YAML::Node sequence(const std::string& key);
  YamlMap element(const YAML::Node& item, std::size_t index, const std::string& sequence_key) const;
  std::vector<double> numbersOf(const YAML::Node& item, int size, const std::string& what) const;

  // Refuses every key that was never read, naming the keys this reader asked for (has() or a read): those
  // are the allowed keys, whatever the reader's order of reading.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& problem) const;
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node get(const std::string& key);
  double finiteNumber(const YAML::Node& value, const std::string& what) const;
  void ask(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string where_;
  std::set<std::string> used_;
  mutable std::vector<std::string> asked_;  // in the order asked, each once
};

}  // namespace rfid_core
