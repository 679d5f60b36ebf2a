#include "rfid_floor_localizer/MecanumMotionModel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_floor_localizer {

void MecanumMotionParams::addParameters(rfid_core::ParameterTable& t) {
  t.addMatrix("motion_alpha", alpha, 0.0, 1e6,
              "rows sigma_x, sigma_y, sigma_theta; columns |dx_R| (m), |dy_R| (m), |dtheta_R| (rad), |dphi_e| (rad)");
  t.addMatrix("motion_sigma_min", sigma_min, 1e-12, 1e6, "smallest std per step of x (m), y (m), theta (rad)");
}

void MecanumMotionParams::validate() const {
  MecanumMotionParams copy = *this;
  rfid_core::ParameterTable t("mecanum motion");
  copy.addParameters(t);
  t.validate();
}

MecanumMotionModel::MecanumMotionModel(const MecanumMotionParams& params) : params_(params) {
  params_.validate();
}

PoseVector MecanumMotionModel::apply(const PoseVector& x, const Increment& u, const Noise& w) {
  const double dx = u(0) + w(0), dy = u(1) + w(1), dth = u(2) + w(2);
  const double mid = x(2) + 0.5 * dth;
  const double c = std::cos(mid), s = std::sin(mid);
  return PoseVector(x(0) + dx * c - dy * s, x(1) + dx * s + dy * c, wrapAngle(x(2) + dth));
}

void MecanumMotionModel::jacobians(const PoseVector& x, const Increment& u, Matrix3& phi, Matrix3& w) {
  const double mid = x(2) + 0.5 * u(2);
  const double c = std::cos(mid), s = std::sin(mid);
  // ∂(x', y')/∂θ: the increment rotated by a further 90°.
  const double dxdth = -u(0) * s - u(1) * c;
  const double dydth = u(0) * c - u(1) * s;
  phi << 1.0, 0.0, dxdth,
         0.0, 1.0, dydth,
         0.0, 0.0, 1.0;
  // ε_θ enters both the heading and, halved, the midpoint angle.
  w << c, -s, 0.5 * dxdth,
       s, c, 0.5 * dydth,
       0.0, 0.0, 1.0;
}

MecanumMotionModel::Matrix3 MecanumMotionModel::jacobianState(const PoseVector& x, const Increment& u) {
  Matrix3 phi, w;
  jacobians(x, u, phi, w);
  return phi;
}

MecanumMotionModel::Matrix3 MecanumMotionModel::jacobianNoise(const PoseVector& x, const Increment& u) {
  Matrix3 phi, w;
  jacobians(x, u, phi, w);
  return w;
}

Eigen::Vector3d MecanumMotionModel::sigma(const Increment& u) const {
  return (params_.alpha * u.cwiseAbs()).cwiseMax(params_.sigma_min);
}

MecanumMotionModel::Matrix3 MecanumMotionModel::processCovariance(const Increment& u) const {
  return sigma(u).array().square().matrix().asDiagonal();
}

}  // namespace rfid_floor_localizer
