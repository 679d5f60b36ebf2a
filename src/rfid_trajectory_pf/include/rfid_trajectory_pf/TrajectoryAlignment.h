// How Vorst & Zell score a trajectory (Sect. VI): the estimate lives in its own frame (x_0 = 0), so it is
// first aligned to the reference by the least-squares rigid transform (Umeyama / Horn in 2D, no scale),
// then the residual Cartesian error is averaged along the path. For loops that end where they started,
// the final deviation is the distance between the first and the last estimated position.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rfid_core/TumTrajectory.h"

namespace rfid_trajectory_pf {

struct RigidTransform2D {
  double rotation = 0.0;  // rad
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

struct AlignmentResult {
  RigidTransform2D transform;     // maps estimate positions onto the reference
  double mean_error = 0.0;        // m, mean of ‖T(estimate_i) − reference_i‖
  double rms_error = 0.0;         // m
  double max_error = 0.0;         // m
  double final_deviation = 0.0;   // m, ‖estimate_last − estimate_first‖
  std::size_t points = 0;
};

class TrajectoryAlignment {
 public:
  // The rigid transform T minimising Σ ‖T(estimate_i) − reference_i‖² over corresponding points.
  // Throws std::invalid_argument if the sizes differ or fewer than 2 points are given.
  static RigidTransform2D fit(const std::vector<Eigen::Vector2d>& estimate,
                              const std::vector<Eigen::Vector2d>& reference);
  // fit() and the errors it leaves.
  static AlignmentResult align(const std::vector<Eigen::Vector2d>& estimate,
                               const std::vector<Eigen::Vector2d>& reference);
  // Matches every estimate pose to the reference at its stamp (interpolated; estimate poses outside the
  // reference's time span are skipped) and aligns. Throws std::invalid_argument if < 2 poses match.
  static AlignmentResult alignByStamp(const std::vector<rfid_core::StampedPose>& estimate,
                                      const std::vector<rfid_core::StampedPose>& reference);
};

}  // namespace rfid_trajectory_pf
