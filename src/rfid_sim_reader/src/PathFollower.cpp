#include "rfid_sim_reader/PathFollower.h"

#include <algorithm>
#include <cmath>

namespace rfid_sim_reader {

rfid_core::ParameterTable PathFollowerParams::table() {
  rfid_core::ParameterTable t("path follower");
  t.add("max_speed", max_speed, 0.01, 5.0, "m/s");
  t.add("max_yaw_rate", max_yaw_rate, 0.01, 10.0, "rad/s");
  t.add("max_accel", max_accel, 0.01, 10.0, "m/s^2");
  t.add("max_yaw_accel", max_yaw_accel, 0.01, 20.0, "rad/s^2");
  t.add("waypoint_tolerance", waypoint_tolerance, 0.001, 2.0, "m");
  t.add("turn_in_place_above", turn_in_place_above, 0.01, 3.2, "rad");
  t.add("yaw_gain", yaw_gain, 0.01, 20.0, "1/s");
  t.add("holonomic", holonomic, 0.0, 1.0, "1: Mecanum");
  t.add("heading", heading, -7.0, 7.0, "rad, heading held by a holonomic robot");
  t.add("repeat", repeat, 0.0, 1.0, "1: repeat the path");
  return t;
}

PathFollower::PathFollower(PathFollowerParams params, std::vector<Eigen::Vector2d> waypoints)
    : params_(params), waypoints_(std::move(waypoints)) {
  finished_ = waypoints_.empty();
}

namespace {
double approach(double current, double goal, double max_step) {
  return current + std::clamp(goal - current, -max_step, max_step);
}
}  // namespace

Twist2 PathFollower::command(const Pose2& pose, double dt) {
  Twist2 goal;
  while (!finished_) {
    const Eigen::Vector2d d = waypoints_[target_] - Eigen::Vector2d(pose.x, pose.y);
    if (d.norm() > params_.waypoint_tolerance) break;
    if (++target_ == waypoints_.size()) {
      ++laps_;
      if (params_.repeat > 0.5)
        target_ = 0;
      else
        finished_ = true;
    }
  }
  if (!finished_) {
    const Eigen::Vector2d d = waypoints_[target_] - Eigen::Vector2d(pose.x, pose.y);
    const double dist = d.norm();
    // Slow down so the robot can stop at the waypoint: v <= sqrt(2 a d).
    const double speed = std::min(params_.max_speed, std::sqrt(2.0 * params_.max_accel * dist));
    if (params_.holonomic > 0.5) {
      const double c = std::cos(pose.theta), s = std::sin(pose.theta);
      const Eigen::Vector2d v = d / std::max(dist, 1e-9) * speed;
      goal.vx = c * v.x() + s * v.y();
      goal.vy = -s * v.x() + c * v.y();
      goal.wz = std::clamp(params_.yaw_gain * wrapAngle(params_.heading - pose.theta), -params_.max_yaw_rate,
                           params_.max_yaw_rate);
    } else {
      const double err = wrapAngle(std::atan2(d.y(), d.x()) - pose.theta);
      goal.wz = std::clamp(params_.yaw_gain * err * 2.0, -params_.max_yaw_rate, params_.max_yaw_rate);
      goal.vx = std::fabs(err) > params_.turn_in_place_above ? 0.0 : speed * std::cos(err);
    }
  }
  velocity_.vx = approach(velocity_.vx, goal.vx, params_.max_accel * dt);
  velocity_.vy = approach(velocity_.vy, goal.vy, params_.max_accel * dt);
  velocity_.wz = approach(velocity_.wz, goal.wz, params_.max_yaw_accel * dt);
  return velocity_;
}

BodyIncrement incrementOf(const Twist2& v, double dt) {
  // Exact integration of a constant twist, expressed in the start frame and converted to the
  // midpoint-heading form of Pose2 integrate(): (dx, dy) are rotated by -dyaw/2.
  const double th = v.wz * dt;
  double fx, fy;
  if (std::fabs(th) < 1e-9) {
    fx = v.vx * dt;
    fy = v.vy * dt;
  } else {
    const double s = std::sin(th) / v.wz, c = (1.0 - std::cos(th)) / v.wz;
    fx = s * v.vx - c * v.vy;
    fy = c * v.vx + s * v.vy;
  }
  const double h = -0.5 * th;
  return {std::cos(h) * fx - std::sin(h) * fy, std::sin(h) * fx + std::cos(h) * fy, th};
}

}  // namespace rfid_sim_reader
