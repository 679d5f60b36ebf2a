#include "rfid_trajectory_pf/OdometryTracker.h"

#include "rfid_core/ParameterTable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_trajectory_pf {

using rfid_core::inverse;

void OdometryTrackerParams::addParameters(rfid_core::ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "max_gap", max_gap, 1e-3, 1e6, "s between consecutive odometry messages before it counts as a gap");
  t.add(prefix + "max_speed", max_speed, 1e-3, 1e3, "m/s; faster apparent motion between two messages is a jump");
  t.add(prefix + "max_turn_rate", max_turn_rate, 1e-3, 1e3, "rad/s; faster apparent turning is a jump");
  t.add(prefix + "horizon", horizon, 1.0, 1e9, "s of odometry history kept for interpolation");
}

void OdometryTrackerParams::validate() const {
  OdometryTrackerParams copy = *this;
  rfid_core::ParameterTable t("odometry tracker");
  copy.addParameters(t);
  t.validate();
}

OdometryTracker::OdometryTracker(const OdometryTrackerParams& params) : params_(params) {
  params_.validate();
}

bool OdometryTracker::add(double stamp, const Pose2& raw) {
  ++counters_.messages;
  if (!std::isfinite(stamp) || !std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.theta)) {
    ++counters_.non_finite;
    return false;
  }
  if (poses_.empty()) {
    poses_.push_back({stamp, raw});
    last_raw_ = raw;
    return true;
  }
  const Stamped& last = poses_.back();
  if (!(stamp > last.stamp)) {
    ++counters_.out_of_order;
    return false;
  }
  const double dt = stamp - last.stamp;
  if (dt > params_.max_gap) ++counters_.gaps;
  const Pose2 step = between(last_raw_, raw);
  // A gap allows as much motion as max_gap would (the robot may have moved while odometry was silent).
  const double allowed_dt = std::max(dt, 0.05);
  if (std::hypot(step.x, step.y) > params_.max_speed * allowed_dt ||
      std::abs(step.theta) > params_.max_turn_rate * allowed_dt) {
    ++counters_.jumps;
    // Re-anchor: across the jump the robot is assumed to have kept its previous velocity (or to have stood
    // still if there is no previous step), and the odometry frame is shifted so that the jump adds nothing.
    Pose2 bridged = last.pose;
    if (poses_.size() >= 2) {
      const Stamped& before = poses_[poses_.size() - 2];
      const Pose2 v = between(before.pose, last.pose);
      const double f = std::min(dt / (last.stamp - before.stamp), 10.0);
      bridged = compose(last.pose, Pose2{f * v.x, f * v.y, f * v.theta});
    }
    offset_ = compose(bridged, inverse(raw));
  }
  last_raw_ = raw;
  poses_.push_back({stamp, compose(offset_, raw)});
  while (poses_.size() > 2 && poses_.front().stamp < stamp - params_.horizon) poses_.pop_front();
  return true;
}

bool OdometryTracker::poseAt(double stamp, Pose2& out) const {
  if (poses_.empty() || stamp < poses_.front().stamp || stamp > poses_.back().stamp) return false;
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                                      [](const Stamped& s, double t) { return s.stamp < t; });
  if (after->stamp == stamp || after == poses_.begin()) {
    out = after->pose;
    return true;
  }
  const Stamped& a = *(after - 1);
  const Stamped& b = *after;
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  const Pose2 d = between(a.pose, b.pose);
  out = compose(a.pose, Pose2{f * d.x, f * d.y, f * d.theta});
  return true;
}

}  // namespace rfid_trajectory_pf
