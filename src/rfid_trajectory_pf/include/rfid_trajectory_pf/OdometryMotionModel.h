// Prediction step of the trajectory filter (Vorst & Zell, Eq. 2): x_t ~ p(x_t | x_t-1, u_t) for an
// odometry increment u_t = (dx, dy, dθ) measured in the robot frame between two inventory rounds.
// The paper assumes rotational noise with standard deviation 0.05·|Δθ| and tests multiples λ of it;
// translation noise and the heading drift that driving straight causes are added here as separate terms.
#pragma once

#include <random>
#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

struct OdometryMotionParams {
  double rot_per_rot = 0.05;      // rad of heading std per rad turned (paper: 0.05)
  double rot_per_trans = 0.02;    // rad of heading std per m driven
  double trans_per_trans = 0.02;  // m of position std (each axis) per m driven
  double trans_per_rot = 0.0;     // m of position std per rad turned
  double min_rot_std = 0.0;       // rad per step, added always (models a robot that slips while standing)
  double min_trans_std = 0.0;     // m per step
  // Adds these parameters (names prefixed) to `table`: their one range and documentation.
  void addParameters(rfid_core::ParameterTable& table, const std::string& prefix = "");
  // Throws std::invalid_argument naming the offending parameter and the allowed range.
  void validate() const;
};

class OdometryMotionModel {
 public:
  explicit OdometryMotionModel(const OdometryMotionParams& params = {});
  const OdometryMotionParams& params() const { return params_; }

  double rotationStd(const Pose2& increment) const;
  double translationStd(const Pose2& increment) const;
  // One draw of the pose after `increment` from `pose`.
  Pose2 sample(const Pose2& pose, const Pose2& increment, std::mt19937_64& rng) const;

 private:
  OdometryMotionParams params_;
};

}  // namespace rfid_trajectory_pf
