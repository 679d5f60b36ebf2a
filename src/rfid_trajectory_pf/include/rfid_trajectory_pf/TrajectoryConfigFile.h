// The node's parameter file (config/trajectory_pf.yaml) read without ROS, so that the offline twin
// estimate_trajectory starts from exactly the defaults the node loads (`--config`), and command-line
// options override single values on top. Node-only keys (frames, publishing, time checks) are
// type-checked and otherwise ignored; an unknown key is an error, so a typo cannot silently fall back to a
// default.
#pragma once

#include <string>

#include "rfid_trajectory_pf/TrajectoryEstimator.h"

namespace rfid_trajectory_pf {

struct TrajectoryConfig {
  TrajectoryEstimatorParams estimator;
  std::string model;  // the `model` key if present (else empty)
};

// Values absent from the file keep those of `base`. Throws std::invalid_argument whose message names the
// file, the key and the problem (wrong type, out of range, unknown key), or std::runtime_error if the file
// cannot be read or is not YAML.
TrajectoryConfig loadTrajectoryConfig(const std::string& path, const TrajectoryEstimatorParams& base = {});

}  // namespace rfid_trajectory_pf
