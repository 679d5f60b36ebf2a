// The trajectory_pf component's one parameter table: the estimator's parameters plus the node's own
// (frames, publishing, time checks). The node reads it from the ROS parameter server, the offline twin
// estimate_trajectory from config/trajectory_pf.yaml (`--config`) and from flags of the same names, and
// scripts/param_tables.py renders the README from it: one default and one range per parameter.
#pragma once

#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"

namespace rfid_trajectory_pf {

// What only the node uses; the twin reads and checks these keys too, so one file serves both.
struct TrajectoryNodeSettings {
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  bool publish_tf = false;
  bool publish_particles = true;
  int path_every = 1;
  double time_jump_tolerance = 1.0;
  double future_tolerance = 5.0;
  double max_message_age = 0.0;
};

struct TrajectoryConfig {
  TrajectoryEstimatorParams estimator;
  std::string model;  // fingerprint model file (required by the node and the twin)
  TrajectoryNodeSettings node;

  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // Throws std::invalid_argument naming the parameter and what is allowed.
  void validate() const;
};

// Values absent from the file keep those of `base`. Throws rfid_core::ConfigError naming the file, the line,
// the key and the problem (wrong type, out of range, unknown key, unreadable file, not YAML).
TrajectoryConfig loadTrajectoryConfig(const std::string& path, const TrajectoryConfig& base = {});

}  // namespace rfid_trajectory_pf
