// The planar pose (x, y, θ) of every package: the simulator's robot, the trajectory filter's particles and
// the floor localizer's state. One angle wrap for all of them, (−π, π]: std::remainder is exact for angles
// already in range, so wrapping never moves a heading that needs no wrap (atan2(sin, cos) moves it by an ulp).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rfid_core {

inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

inline Eigen::Matrix2d rotation2(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// The heading of the unit quaternion (w, x, y, z): the yaw of its z-y-x (yaw-pitch-roll) decomposition.
inline double yawOfQuaternion(double w, double x, double y, double z) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

struct Pose2 {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, in (−π, π]

  // The pose as the state vector (x, y, θ) of a filter, and back.
  Eigen::Vector3d vector() const { return {x, y, theta}; }
  static Pose2 fromVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

  // The pose in 3D (z = 0, rotation about z).
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() << x, y, 0.0;
    t.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  }
};

// a ⊕ b: b expressed in the frame of a.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.theta + b.theta)};
}

// a⁻¹: a ⊕ a⁻¹ is the identity.
inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrapAngle(-a.theta)};
}

// from⁻¹ ⊕ to: the increment that takes `from` to `to`, in the frame of `from`.
inline Pose2 between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(to.theta - from.theta)};
}

inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The same operations on filter state vectors (x, y, θ), for the estimators whose algebra is written in
// Eigen (the floor localizer's EKF, EFIR and particle filter). They are the Pose2 operations above.
using PoseVector = Eigen::Vector3d;
inline PoseVector compose(const PoseVector& a, const PoseVector& b) {
  return compose(Pose2::fromVector(a), Pose2::fromVector(b)).vector();
}
inline PoseVector inverse(const PoseVector& a) { return inverse(Pose2::fromVector(a)).vector(); }

}  // namespace rfid_core
