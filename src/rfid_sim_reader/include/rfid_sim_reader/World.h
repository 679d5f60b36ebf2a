// A simulated environment: tags with their true positions (the fixed world schema `frame: map`,
// `tags: [{epc, position}]`) plus simulator-only keys: per-tag mounting (normal of the surface, dipole
// axis, extra loss), attenuating boxes (walls, shelves) and the traversable bounds.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace rfid_sim_reader {

struct Tag {
  std::string epc;                 // upper-case hex
  Eigen::Vector3d position;        // map frame, m
  // Outward normal of the surface the tag is stuck to (zero: free-standing, no backside loss).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  // Dipole axis (unit). Zero in the file: drawn per tag from the seed, perpendicular to `normal`.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  // Extra loss of the tag as mounted (detuning by the material, tag-to-tag spread), dB. NaN: drawn.
  double mounting_loss_db = std::numeric_limits<double>::quiet_NaN();
};

// Axis-aligned box that attenuates every ray passing through it (walls, shelves with goods).
struct Obstacle {
  std::string name;
  Eigen::Vector3d min;
  Eigen::Vector3d max;
  double attenuation_db = 0.0;  // one-way loss of a ray crossing the box
};

struct World {
  std::string name;
  std::string file;
  Eigen::Vector2d bounds_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d bounds_max = Eigen::Vector2d::Zero();
  std::vector<Tag> tags;
  std::vector<Obstacle> obstacles;
  std::unordered_map<std::string, std::size_t> index_of_epc;

  const Tag* find(const std::string& epc) const;
};

// Reads a world file; refuses unknown keys, missing fields, duplicate EPCs, non-hex EPCs and
// non-finite numbers with file:line: problem (rfid_core::ConfigError).
World loadWorld(const std::string& path);

}  // namespace rfid_sim_reader
