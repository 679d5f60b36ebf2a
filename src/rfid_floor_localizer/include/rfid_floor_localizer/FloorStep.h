// One time step k of the estimators (Heß & Röhrig, Algorithms 1–3): the odometry increment u_k and what
// the floor reader said during the step. The reader is polled more slowly than odometry arrives, so a
// step may carry no poll at all; only the particle filter distinguishes "polled, no tag" from "not polled".
#pragma once

#include <Eigen/Core>

namespace rfid_floor_localizer {

enum class ReaderObservation {
  kNotPolled,  // no reader poll ended in this step
  kNoTag,      // polled, nothing detected
  kTag,        // polled, one known tag detected at `tag_position`
};

struct FloorStep {
  // u = (Δx_R, Δy_R, Δθ_R, Δφ_e): displacement in the robot frame of the previous pose (m, m, rad) and the
  // change of the Mecanum coupling error (rad), Heß & Röhrig Eq. 6.
  Eigen::Vector4d u = Eigen::Vector4d::Zero();
  // Step duration (s); with u it gives the speed that scales the latency part of R.
  double dt = 0.0;
  ReaderObservation observation = ReaderObservation::kNotPolled;
  Eigen::Vector2d tag_position = Eigen::Vector2d::Zero();  // map frame, m; valid for kTag
};

}  // namespace rfid_floor_localizer
