// Planar robot pose (x, y, heading) and the two operations odometry needs: composing a pose with a
// robot-frame increment, and the increment between two poses.
#pragma once

#include <cmath>

namespace rfid_trajectory_pf {

struct Pose2D {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, in (-pi, pi]
};

inline double normalizeAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// pose ⊕ delta: delta is expressed in the frame of `pose`.
inline Pose2D compose(const Pose2D& pose, const Pose2D& delta) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * delta.x - s * delta.y, pose.y + s * delta.x + c * delta.y,
          normalizeAngle(pose.theta + delta.theta)};
}

// from⁻¹ ⊕ to: the increment that takes `from` to `to`, in the frame of `from`.
inline Pose2D between(const Pose2D& from, const Pose2D& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, normalizeAngle(to.theta - from.theta)};
}

inline double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace rfid_trajectory_pf
