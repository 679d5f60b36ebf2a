#include "rfid_sim_reader/SimulatedRobot.h"

#include <algorithm>
#include <cmath>

namespace rfid_sim_reader {

SimulatedRobot::SimulatedRobot(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario),
      follower_(scenario.follower, scenario.waypoints),
      diff_(scenario.diff_noise, seed),
      mecanum_(scenario.mecanum_noise, seed),
      amcl_(scenario.amcl, seed),
      truth_(scenario.start) {}

void SimulatedRobot::updateAmcl(double t, RobotStep& s) {
  if (!scenario_.amcl_enabled || !amcl_.update(truth_)) return;
  s.amcl_updated = true;
  s.amcl = {t, amcl_.estimate(), {scenario_.amcl.sigma_xy, scenario_.amcl.sigma_xy, scenario_.amcl.sigma_yaw}};
  map_to_odom_ = rfid_core::compose(amcl_.estimate(), rfid_core::inverse(odom_));
  has_map_to_odom_ = true;
}

RobotStep SimulatedRobot::start(double t0) {
  RobotStep s;
  s.odometry = {t0, odom_, truth_, {}, {}, 0.0};
  updateAmcl(t0, s);
  s.has_map_to_odom = has_map_to_odom_;
  s.map_to_odom = map_to_odom_;
  return s;
}

RobotStep SimulatedRobot::step(double t, double dt, const Twist2* command) {
  Twist2 v;
  if (command) {
    const auto& f = scenario_.follower;
    v.vx = std::clamp(command->vx, -f.max_speed, f.max_speed);
    v.vy = scenario_.mecanum ? std::clamp(command->vy, -f.max_speed, f.max_speed) : 0.0;
    v.wz = std::clamp(command->wz, -f.max_yaw_rate, f.max_yaw_rate);
  } else if (scenario_.pose_log.empty()) {
    v = follower_.command(truth_, dt);
  }
  BodyIncrement inc = incrementOf(v, dt);
  if (!command && !scenario_.pose_log.empty()) {
    // Recorded route: the increment that takes the current true pose to the logged one (in the body
    // frame at the middle heading, as integrate() applies it).
    const double log_t = t + scenario_.pose_log_offset;
    log_finished_ = log_t >= scenario_.pose_log.endTime();
    const Pose2 next = scenario_.pose_log.at(log_t);
    inc.dyaw = wrapAngle(next.theta - truth_.theta);
    const double mid = truth_.theta + 0.5 * inc.dyaw, c = std::cos(mid), sn = std::sin(mid);
    const double wx = next.x - truth_.x, wy = next.y - truth_.y;
    inc.dx = c * wx + sn * wy;
    inc.dy = -sn * wx + c * wy;
    v = {inc.dx / dt, inc.dy / dt, inc.dyaw / dt};
  }
  RobotStep s;
  s.distance = std::hypot(inc.dx, inc.dy);
  truth_ = integrate(truth_, inc);
  OdometrySample& o = s.odometry;
  o.stamp = t;
  o.truth = truth_;
  o.true_twist = v;
  BodyIncrement measured;
  if (scenario_.mecanum) {
    measured = mecanum_.measure(inc).odometry;
    o.coupling_error = mecanum_.couplingError();
  } else {
    measured = diff_.measure(inc);
  }
  odom_ = integrate(odom_, measured);
  o.odom = odom_;
  o.odom_twist = {measured.dx / dt, measured.dy / dt, measured.dyaw / dt};
  updateAmcl(t, s);
  s.has_map_to_odom = has_map_to_odom_;
  s.map_to_odom = map_to_odom_;
  return s;
}

}  // namespace rfid_sim_reader
