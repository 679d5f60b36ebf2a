// Planar pose (x, y, yaw) of the robot base and the composition rules used by odometry and AMCL.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rfid_sim_reader {

inline double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  // this ⊕ other: `other` expressed in this pose's frame.
  Pose2 compose(const Pose2& o) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, wrapAngle(yaw + o.yaw)};
  }
  Pose2 inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {-c * x - s * y, s * x - c * y, wrapAngle(-yaw)};
  }
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() << x, y, 0.0;
    t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  }
};

// A motion increment in the robot frame over one odometry step (Heß & Röhrig's u_k without φ_e).
struct BodyIncrement {
  double dx = 0.0;
  double dy = 0.0;
  double dyaw = 0.0;
};

// Integrates a body increment the way Heß & Röhrig Eq. 7 does (heading at the middle of the step).
inline Pose2 integrate(const Pose2& p, const BodyIncrement& u) {
  const double mid = p.yaw + 0.5 * u.dyaw;
  const double c = std::cos(mid), s = std::sin(mid);
  return {p.x + u.dx * c - u.dy * s, p.y + u.dx * s + u.dy * c, wrapAngle(p.yaw + u.dyaw)};
}

}  // namespace rfid_sim_reader
