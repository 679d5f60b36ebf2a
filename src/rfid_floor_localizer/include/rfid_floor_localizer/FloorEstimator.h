// What the node and the offline twin need from each of the three estimators (MCPF, QEKF, QEFIR): start
// from the global localization, take one step per odometry increment, report pose and covariance.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rfid_floor_localizer/FloorStep.h"
#include "rfid_core/Pose2.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;

class FloorEstimator {
 public:
  virtual ~FloorEstimator() = default;
  virtual const char* name() const = 0;
  virtual void initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) = 0;
  virtual void step(const FloorStep& step) = 0;
  virtual PoseVector pose() const = 0;
  // m², m²·rad, rad² over (x, y, θ).
  virtual Eigen::Matrix3d covariance() const = 0;
};

}  // namespace rfid_floor_localizer
