// Quantized extended Kalman filter (Heß & Röhrig, Algorithm 2): EKF prediction with the Mecanum model
// (Eqs. 8–11); a detection is a quantized position measurement with mean μ and covariance Σ of the
// detection area, plus R. When the predicted tag position already lies in 𝒜 the innovation is zero
// (the detection was predicted) but the covariance still shrinks.
#pragma once

#include "rfid_floor_localizer/FloorEstimator.h"
#include "rfid_floor_localizer/FloorMeasurementModel.h"
#include "rfid_floor_localizer/MecanumMotionModel.h"

namespace rfid_floor_localizer {

class Qekf : public FloorEstimator {
 public:
  Qekf(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement);

  const char* name() const override { return "qekf"; }
  void initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) override;
  void step(const FloorStep& step) override;
  PoseVector pose() const override { return x_; }
  Eigen::Matrix3d covariance() const override { return p_; }

  // Detections whose predicted tag position was already inside 𝒜 (Algorithm 2, line 9).
  std::size_t predictedDetections() const { return predicted_detections_; }

 private:
  MecanumMotionModel motion_;
  FloorMeasurementModel measurement_;
  PoseVector x_ = PoseVector::Zero();
  Eigen::Matrix3d p_ = Eigen::Matrix3d::Identity();
  std::size_t predicted_detections_ = 0;
};

}  // namespace rfid_floor_localizer
