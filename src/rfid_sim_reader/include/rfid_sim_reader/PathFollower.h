// Ground-truth motion along a waypoint path. Differential drive: turn on the spot when the heading error
// is large, otherwise drive at the speed limit and steer proportionally (what a cautious manual driver
// or a simple planner does). Holonomic (Mecanum): translate straight towards the waypoint at a held
// heading. Speeds and accelerations are limited.
#pragma once

#include "rfid_core/ParameterTable.h"
#include "rfid_sim_reader/BodyIncrement.h"

#include <Eigen/Core>
#include <vector>

namespace rfid_sim_reader {

struct PathFollowerParams {
  double max_speed = 0.2;          // m/s (Liu: <= 0.2 m/s)
  double max_yaw_rate = 0.5;       // rad/s
  double max_accel = 0.5;          // m/s^2
  double max_yaw_accel = 1.0;      // rad/s^2
  double waypoint_tolerance = 0.05; // m
  double turn_in_place_above = 0.4; // rad heading error
  double yaw_gain = 1.5;           // 1/s
  double holonomic = 0.0;          // 1: Mecanum (translate, hold heading)
  double heading = 0.0;            // rad, held heading of a holonomic robot
  double repeat = 0.0;             // 1: start the waypoint list again at the end

  rfid_core::ParameterTable table();
};

struct Twist2 {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

class PathFollower {
 public:
  PathFollower(PathFollowerParams params, std::vector<Eigen::Vector2d> waypoints);
  // Body-frame velocity for the next dt given the true pose; updates the internal velocity state.
  Twist2 command(const Pose2& pose, double dt);
  bool finished() const { return finished_; }
  std::size_t laps() const { return laps_; }
  std::size_t target() const { return target_; }

 private:
  PathFollowerParams params_;
  std::vector<Eigen::Vector2d> waypoints_;
  std::size_t target_ = 0;
  std::size_t laps_ = 0;
  bool finished_ = false;
  Twist2 velocity_;
};

// The exact body increment of a constant body twist over dt.
BodyIncrement incrementOf(const Twist2& twist, double dt);

}  // namespace rfid_sim_reader
