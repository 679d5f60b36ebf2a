// The robot of a scenario, one odometry step at a time: true motion (path follower or a velocity
// command), noisy odometry (differential drive or Mecanum), the AMCL stand-in and map->odom. Used by the
// offline Simulation and by the live sim_robot node, so both produce the same motion for a seed.
#pragma once

#include "rfid_sim_reader/AmclStandIn.h"
#include "rfid_sim_reader/DiffDriveOdometry.h"
#include "rfid_sim_reader/MecanumOdometry.h"
#include "rfid_sim_reader/PathFollower.h"
#include "rfid_sim_reader/Scenario.h"

#include <Eigen/Core>

namespace rfid_sim_reader {

struct OdometrySample {
  double stamp = 0.0;
  Pose2 odom;         // odom -> base_link as integrated from the noisy increments
  Pose2 truth;        // map -> base_link
  Twist2 odom_twist;  // body frame, as measured
  Twist2 true_twist;  // body frame
  double coupling_error = 0.0;  // cumulative φ_e (Mecanum only)
};

struct AmclSample {
  double stamp = 0.0;
  Pose2 estimate;
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();  // x, y, yaw std
};

struct RobotStep {
  OdometrySample odometry;
  bool amcl_updated = false;
  AmclSample amcl;
  bool has_map_to_odom = false;
  Pose2 map_to_odom;  // such that map->odom->base_link is the latest AMCL estimate
  double distance = 0.0;  // true distance of this step
};

class SimulatedRobot {
 public:
  SimulatedRobot(const Scenario& scenario, std::uint64_t seed);
  // The state at the start (no motion).
  RobotStep start(double t0);
  // Advances by dt; with `command` the robot follows it (limited like the path follower) instead of the path.
  RobotStep step(double t, double dt, const Twist2* command = nullptr);
  bool pathFinished() const { return scenario_.pose_log.empty() ? follower_.finished() : log_finished_; }
  const Pose2& truth() const { return truth_; }

 private:
  void updateAmcl(double t, RobotStep& s);

  const Scenario& scenario_;
  PathFollower follower_;
  DiffDriveOdometry diff_;
  MecanumOdometry mecanum_;
  AmclStandIn amcl_;
  Pose2 truth_;
  Pose2 odom_;
  Pose2 map_to_odom_;
  bool has_map_to_odom_ = false;
  bool log_finished_ = false;
};

}  // namespace rfid_sim_reader
