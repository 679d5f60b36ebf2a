#include "rfid_floor_localizer/Qefir.h"

#include <Eigen/LU>
#include <stdexcept>
#include <string>

namespace rfid_floor_localizer {

void QefirParams::addParameters(rfid_core::ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "horizon", horizon, 2, 100000, "N, steps of the EFIR horizon");
  t.add(prefix + "length_unit", length_unit, 1e-6, 1000.0, "m in which G_s = I and R = I hold (the paper: 1 mm)");
}

void QefirParams::validate() const {
  QefirParams copy = *this;
  rfid_core::ParameterTable t("qefir");
  copy.addParameters(t, "");
  t.validate();
}

Qefir::Qefir(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement, const QefirParams& params)
    : measurement_(measurement), params_(params), bootstrap_(motion, measurement) {
  params_.validate();
  steps_.resize(static_cast<std::size_t>(params_.horizon));
  estimates_.resize(static_cast<std::size_t>(params_.horizon) + 1);
  unit_variance_ = params_.length_unit * params_.length_unit;
  g_start_ = Eigen::Vector3d(unit_variance_, unit_variance_, 1.0).asDiagonal();
  // G is the error covariance for measurement noise u² I: rescale to the area's Σ.
  gain_scale_ = 0.5 * measurement_.areaCovariance().trace() / unit_variance_;
}

void Qefir::initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) {
  bootstrap_.initialize(pose, covariance);
  x_ = bootstrap_.pose();
  g_ = g_start_;
  steps_seen_ = 0;
  estimates_[0] = x_;
}

void Qefir::step(const FloorStep& step) {
  const std::size_t n = static_cast<std::size_t>(params_.horizon);
  ++steps_seen_;
  steps_[steps_seen_ % n] = step;
  if (steps_seen_ < n) {
    bootstrap_.step(step);
    x_ = bootstrap_.pose();
    estimates_[steps_seen_ % (n + 1)] = x_;
    return;
  }
  // Horizon l = s+1 … k with s = k − N, started from this filter's own estimate at s.
  const std::size_t s = steps_seen_ - n;
  PoseVector x = estimates_[s % (n + 1)];
  Eigen::Matrix3d g = g_start_;
  Eigen::Matrix3d phi, w;
  Eigen::Vector2d z_hat;
  FloorMeasurementModel::Jacobian h;
  for (std::size_t l = s + 1; l <= steps_seen_; ++l) {
    const FloorStep& st = steps_[l % n];
    MecanumMotionModel::jacobians(x, st.u, phi, w);
    x = MecanumMotionModel::apply(x, st.u);
    const Eigen::Matrix3d p_bar = phi * g * phi.transpose();
    if (st.observation != ReaderObservation::kTag) {
      g = p_bar;
      continue;
    }
    measurement_.predictWithJacobian(x, st.tag_position, z_hat, h);
    const Eigen::Matrix<double, 3, 2> ph = p_bar * h.transpose();
    const Eigen::Matrix2d innovation_gain = unit_variance_ * Eigen::Matrix2d::Identity() + h * ph;
    const Eigen::Matrix<double, 3, 2> k = ph * innovation_gain.inverse();
    g = p_bar - k * ph.transpose();
    g = 0.5 * (g + g.transpose()).eval();
    if (!measurement_.inArea(z_hat)) {
      // G Hᵀ R⁻¹ = P̄Hᵀ(R + HP̄Hᵀ)⁻¹ = k, so x += G Hᵀ Δy (in units where R = I) needs no second product.
      x += k * (measurement_.areaMean() - z_hat);
      x.z() = wrapAngle(x.z());
    }
  }
  x_ = x;
  g_ = g;
  estimates_[steps_seen_ % (n + 1)] = x_;
}

Eigen::Matrix3d Qefir::covariance() const {
  if (bootstrapping()) return bootstrap_.covariance();
  return gain_scale_ * g_;
}

}  // namespace rfid_floor_localizer
