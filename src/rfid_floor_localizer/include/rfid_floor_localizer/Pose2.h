// Planar poses (x, y, θ) as Eigen::Vector3d, the state of every estimator in this package (Heß & Röhrig,
// Sect. 2: C = R² × S¹). Headings are kept in (−π, π] so that differences and means stay meaningful.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rfid_floor_localizer {

using Pose2 = Eigen::Vector3d;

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

// a ⊕ b: b expressed in the frame of a.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const Eigen::Vector2d p = a.head<2>() + rotation2(a.z()) * b.head<2>();
  return Pose2(p.x(), p.y(), wrapAngle(a.z() + b.z()));
}

inline Pose2 inverse(const Pose2& a) {
  const Eigen::Vector2d p = -(rotation2(a.z()).transpose() * a.head<2>());
  return Pose2(p.x(), p.y(), wrapAngle(-a.z()));
}

}  // namespace rfid_floor_localizer
