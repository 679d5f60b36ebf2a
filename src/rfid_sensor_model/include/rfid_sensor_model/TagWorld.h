// The reference tags of a world file (doc/CONTRACTS.md): `frame`, `tags: [{epc, position: [x, y, z]}, ...]`.
// World files are shared with the simulator, which adds keys of its own (`name`, `description`, `source`,
// `bounds`, `obstacles`; per tag `normal`, `axis`, `mounting_loss_db`): those are accepted and listed in
// ignoredKeys(), never interpreted here. Everything else is checked strictly: an unknown or duplicate key,
// a missing frame or field, a duplicate EPC, a non-hex EPC or a non-finite position is refused with
// "<file>:<line>: <problem>".
#pragma once

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

namespace rfid_sensor_model {

struct WorldTag {
  std::string epc;  // upper-case hex
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, in the world's frame
  int line = 0;     // line in the file (1-based), for messages; 0 if not from a file
};

class TagWorld {
 public:
  TagWorld() = default;
  // Throws std::invalid_argument on a duplicate or malformed EPC or a non-finite position.
  TagWorld(std::string frame, std::vector<WorldTag> tags);

  // Reads a world file; throws std::runtime_error naming the file and line.
  static TagWorld read(const std::string& path);

  const std::string& frame() const { return frame_; }
  const std::vector<WorldTag>& tags() const { return tags_; }
  // nullptr if the EPC (any case) is not in the world.
  const WorldTag* find(const std::string& epc) const;
  // Keys present in the file that this reader does not interpret (sorted, unique; "tags[].x" for per-tag).
  const std::vector<std::string>& ignoredKeys() const { return ignored_keys_; }

 private:
  std::string frame_;
  std::vector<WorldTag> tags_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> ignored_keys_;
};

// Upper-cases `epc`; returns false (and leaves `out` unspecified) if it is empty or not hexadecimal.
bool normalizeEpc(const std::string& epc, std::string& out);

}  // namespace rfid_sensor_model
