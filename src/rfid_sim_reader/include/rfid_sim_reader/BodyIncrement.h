// A motion increment in the robot frame over one odometry step (Heß & Röhrig's u_k without φ_e), and how
// the simulator's odometry integrates it. The simulator's own copy of the kinematics on purpose: its physics
// may not use the estimators' motion models (rfid_floor_localizer's MecanumMotionModel).
#pragma once

#include <cmath>

#include "rfid_core/Pose2.h"

namespace rfid_sim_reader {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

struct BodyIncrement {
  double dx = 0.0;
  double dy = 0.0;
  double dyaw = 0.0;
};

// Integrates a body increment the way Heß & Röhrig Eq. 7 does (heading at the middle of the step).
inline Pose2 integrate(const Pose2& p, const BodyIncrement& u) {
  const double mid = p.theta + 0.5 * u.dyaw;
  const double c = std::cos(mid), s = std::sin(mid);
  return {p.x + u.dx * c - u.dy * s, p.y + u.dx * s + u.dy * c, wrapAngle(p.theta + u.dyaw)};
}

}  // namespace rfid_sim_reader
