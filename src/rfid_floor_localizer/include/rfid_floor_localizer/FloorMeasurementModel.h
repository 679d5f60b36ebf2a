// The floor reader as a quantized position sensor (Heß & Röhrig, Sect. 2 and 4): a detection of tag T_i
// says that z_i = h(x, t_i) (the tag in the antenna frame, Eq. 1) lies in the detection area 𝒜. The
// Kalman-type filters use the area's moments μ, Σ plus measurement noise R for reader latency × speed and
// tag placement; the particle filter uses a smooth coverage probability built from the same noise.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rfid_core/ParameterTable.h"
#include "rfid_core/Pose2.h"
#include "rfid_sensor_model/DetectionArea.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;

struct FloorMeasurementParams {
  // Antenna pose in the robot frame (x, y, yaw; m, m, rad): tf base_link -> rfid_antenna_floor.
  PoseVector antenna_offset = PoseVector::Zero();
  // Time between the tag entering the field and the read being stamped (s); its product with the speed
  // is how far the robot has moved on.
  double latency = 0.02;
  // Standard deviation of the tags' placement about their nominal map positions (m).
  double tag_placement_sigma = 0.005;
  // Probability that a poll detects a tag that lies inside 𝒜 (particle filter only).
  double detection_probability = 0.95;
  // Lower bound of the width of the coverage edge (m): keeps the particle likelihood smooth even when R
  // is tiny.
  double edge_sigma_min = 0.005;
  void addParameters(rfid_core::ParameterTable& table);
  void validate() const;
};

class FloorMeasurementModel {
 public:
  using Jacobian = Eigen::Matrix<double, 2, 3>;

  FloorMeasurementModel(const rfid_sensor_model::DetectionArea& area, const FloorMeasurementParams& params = {});

  // antenna_offset from the tf base_link -> antenna. The floor antenna frame looks down (x = boresight,
  // doc/CONTRACTS.md) or lies flat; its y axis is horizontal either way, so the detection area's floor frame
  // is (y turned by −90°, y) at the antenna's projection on the floor.
  static PoseVector antennaOffsetOnFloor(const Eigen::Isometry3d& base_from_antenna);

  // Antenna pose in the map frame for robot pose x.
  PoseVector antennaPose(const PoseVector& x) const { return compose(x, params_.antenna_offset); }
  // Eq. 1: the tag at map position t in the antenna frame.
  Eigen::Vector2d predict(const PoseVector& x, const Eigen::Vector2d& t) const;
  // H = ∂h/∂x at (x, t). V = ∂h/∂v = I: v is additive in the antenna frame.
  Jacobian jacobian(const PoseVector& x, const Eigen::Vector2d& t) const;
  // Prediction and Jacobian together (one evaluation of the trigonometry).
  void predictWithJacobian(const PoseVector& x, const Eigen::Vector2d& t, Eigen::Vector2d& z, Jacobian& h) const;

  // R = (σ_placement² + (latency · speed)²) I (m²).
  Eigen::Matrix2d noiseCovariance(double speed) const;
  bool inArea(const Eigen::Vector2d& z) const { return area_.contains(z); }
  const Eigen::Vector2d& areaMean() const { return area_.mean(); }
  const Eigen::Matrix2d& areaCovariance() const { return area_.covariance(); }

  // Width (m) of the smooth edge of the coverage probability at this speed: the standard deviation of v.
  double edgeSigma(double speed) const;
  // Probability that a poll detects the tag at antenna-frame position z when the tag's true position is
  // z + v, v ~ N(0, edge² I): p_d · Φ(−signedDistance(z) / edge). Smooth across the boundary of 𝒜.
  double detectionProbability(const Eigen::Vector2d& z, double edge) const;
  // Farthest distance from the antenna at which detectionProbability is not negligible (m).
  double reach(double edge) const { return area_.boundingRadius() + 4.0 * edge; }

  const rfid_sensor_model::DetectionArea& area() const { return area_; }
  const FloorMeasurementParams& params() const { return params_; }

 private:
  rfid_sensor_model::DetectionArea area_;
  FloorMeasurementParams params_;
};

}  // namespace rfid_floor_localizer
