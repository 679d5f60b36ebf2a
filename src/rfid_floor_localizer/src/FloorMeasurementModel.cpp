#include "rfid_floor_localizer/FloorMeasurementModel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_floor_localizer {
void FloorMeasurementParams::addParameters(rfid_core::ParameterTable& t) {
  t.add("latency", latency, 0.0, 1.0, "s from the tag entering the field to the read's stamp");
  t.add("tag_placement_sigma", tag_placement_sigma, 0.0, 0.1, "m; std of the tags' placement in the floor");
  t.add("detection_probability", detection_probability, 1e-6, 1.0, "probability that a tag inside the area is read in a poll");
  t.add("edge_sigma_min", edge_sigma_min, 1e-6, 0.1, "m; smallest std of the quantized position along an area edge");
}

void FloorMeasurementParams::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(antenna_offset(i))) throw std::invalid_argument("antenna_offset must be finite");
  }
  FloorMeasurementParams copy = *this;
  rfid_core::ParameterTable t("floor measurement");
  copy.addParameters(t);
  t.validate();
}

FloorMeasurementModel::FloorMeasurementModel(const rfid_sensor_model::DetectionArea& area,
                                             const FloorMeasurementParams& params)
    : area_(area), params_(params) {
  params_.validate();
}

PoseVector FloorMeasurementModel::antennaOffsetOnFloor(const Eigen::Isometry3d& base_from_antenna) {
  const Eigen::Vector3d y = base_from_antenna.linear().col(1);
  return PoseVector(base_from_antenna.translation().x(), base_from_antenna.translation().y(),
               wrapAngle(std::atan2(y.y(), y.x()) - M_PI / 2));
}

Eigen::Vector2d FloorMeasurementModel::predict(const PoseVector& x, const Eigen::Vector2d& t) const {
  const PoseVector a = antennaPose(x);
  return rotation2(a.z()).transpose() * (t - a.head<2>());
}

void FloorMeasurementModel::predictWithJacobian(const PoseVector& x, const Eigen::Vector2d& t, Eigen::Vector2d& z,
                                                Jacobian& h) const {
  const double th = x.z(), ca = std::cos(th + params_.antenna_offset.z()), sa = std::sin(th + params_.antenna_offset.z());
  const double c = std::cos(th), s = std::sin(th);
  const Eigen::Vector2d o = params_.antenna_offset.head<2>();
  const Eigen::Vector2d ro(c * o.x() - s * o.y(), s * o.x() + c * o.y());  // R(θ) o
  const Eigen::Vector2d d = t - x.head<2>() - ro;                          // antenna -> tag, map frame
  z << ca * d.x() + sa * d.y(), -sa * d.x() + ca * d.y();                  // R(θ+φ)ᵀ d
  // ∂z/∂θ = (∂R(θ+φ)ᵀ/∂θ) d − R(θ+φ)ᵀ (∂R(θ)/∂θ) o, and (∂R(θ)/∂θ) o = (−ro.y, ro.x).
  const Eigen::Vector2d dro(-ro.y(), ro.x());
  const double dz0 = -sa * d.x() + ca * d.y() - (ca * dro.x() + sa * dro.y());
  const double dz1 = -ca * d.x() - sa * d.y() - (-sa * dro.x() + ca * dro.y());
  h << -ca, -sa, dz0,
        sa, -ca, dz1;
}

FloorMeasurementModel::Jacobian FloorMeasurementModel::jacobian(const PoseVector& x, const Eigen::Vector2d& t) const {
  Eigen::Vector2d z;
  Jacobian h;
  predictWithJacobian(x, t, z, h);
  return h;
}

Eigen::Matrix2d FloorMeasurementModel::noiseCovariance(double speed) const {
  const double moved = params_.latency * std::abs(speed);
  return (params_.tag_placement_sigma * params_.tag_placement_sigma + moved * moved) * Eigen::Matrix2d::Identity();
}

double FloorMeasurementModel::edgeSigma(double speed) const {
  return std::max(std::sqrt(noiseCovariance(speed)(0, 0)), params_.edge_sigma_min);
}

double FloorMeasurementModel::detectionProbability(const Eigen::Vector2d& z, double edge) const {
  const double d = area_.signedDistance(z);
  return params_.detection_probability * 0.5 * std::erfc(d / (edge * std::sqrt(2.0)));
}

}  // namespace rfid_floor_localizer
