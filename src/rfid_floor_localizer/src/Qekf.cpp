#include "rfid_floor_localizer/Qekf.h"

#include <Eigen/LU>

namespace rfid_floor_localizer {

Qekf::Qekf(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement)
    : motion_(motion), measurement_(measurement) {}

void Qekf::initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) {
  x_ = pose;
  x_.z() = wrapAngle(x_.z());
  p_ = covariance;
  predicted_detections_ = 0;
}

void Qekf::step(const FloorStep& step) {
  Eigen::Matrix3d phi, w;
  MecanumMotionModel::jacobians(x_, step.u, phi, w);
  x_ = MecanumMotionModel::apply(x_, step.u);
  p_ = phi * p_ * phi.transpose() + w * motion_.processCovariance(step.u) * w.transpose();
  if (step.observation != ReaderObservation::kTag) return;

  Eigen::Vector2d z_hat;
  FloorMeasurementModel::Jacobian h;
  measurement_.predictWithJacobian(x_, step.tag_position, z_hat, h);
  Eigen::Vector2d dy = Eigen::Vector2d::Zero();
  if (measurement_.inArea(z_hat)) {
    ++predicted_detections_;
  } else {
    dy = measurement_.areaMean() - z_hat;
  }
  const double speed = step.dt > 0.0 ? step.u.head<2>().norm() / step.dt : 0.0;
  const Eigen::Matrix2d s =
      h * p_ * h.transpose() + measurement_.noiseCovariance(speed) + measurement_.areaCovariance();
  const Eigen::Matrix<double, 3, 2> k = p_ * h.transpose() * s.inverse();
  x_ += k * dy;
  x_.z() = wrapAngle(x_.z());
  p_ = (Eigen::Matrix3d::Identity() - k * h) * p_;
  // Symmetrize: the short form of the update drifts from symmetry by rounding.
  p_ = 0.5 * (p_ + p_.transpose()).eval();
}

}  // namespace rfid_floor_localizer
