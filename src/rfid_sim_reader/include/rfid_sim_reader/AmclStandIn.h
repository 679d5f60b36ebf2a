// Stand-in for AMCL: the true pose plus an error that is correlated along the path (a Gauss-Markov
// process in the distance travelled, as a particle filter's error wanders rather than jumps), updated
// only when the robot has moved update_min_d or turned update_min_a since the last update (AMCL's
// defaults 0.2 m / π/6), published with the covariance AMCL would report.
#pragma once

#include "rfid_core/ParameterTable.h"
#include "rfid_sim_reader/BodyIncrement.h"
#include "rfid_sim_reader/Random.h"

#include <Eigen/Core>

namespace rfid_sim_reader {

struct AmclParams {
  double sigma_xy = 0.05;              // m, stationary std of the position error (laser MCL indoors)
  double sigma_yaw = 0.02;             // rad
  double correlation_distance = 2.0;   // m travelled for the error to decorrelate by 1/e
  double radians_to_metres = 0.5;      // m per rad when counting rotation as travel
  double update_min_d = 0.2;           // m (amcl default)
  double update_min_a = 0.5236;        // rad (amcl default π/6)
  double tf_rate = 10.0;               // Hz, map->odom re-published at the laser rate

  rfid_core::ParameterTable table();
};

class AmclStandIn {
 public:
  AmclStandIn(const AmclParams& params, std::uint64_t seed);
  // True if AMCL would publish a new estimate at this true pose (the first call always does).
  bool update(const Pose2& truth);
  const Pose2& estimate() const { return estimate_; }
  const Eigen::Vector3d& error() const { return error_; }  // (dx, dy, dyaw) in the map frame
  const AmclParams& params() const { return params_; }

 private:
  AmclParams params_;
  Random rng_;
  bool started_ = false;
  Pose2 last_truth_;
  Pose2 estimate_;
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

}  // namespace rfid_sim_reader
