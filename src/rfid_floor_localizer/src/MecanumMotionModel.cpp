#include "rfid_floor_localizer/MecanumMotionModel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_floor_localizer {

void MecanumMotionParams::validate() const {
  static const char* rows[] = {"x", "y", "theta"};
  static const char* cols[] = {"dx", "dy", "dtheta", "dphi_e"};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(alpha(r, c)) || alpha(r, c) < 0.0) {
        throw std::invalid_argument(std::string("motion alpha[") + rows[r] + "][" + cols[c] +
                                    "] must be finite and >= 0, got " + std::to_string(alpha(r, c)));
      }
    }
    if (!std::isfinite(sigma_min(r)) || !(sigma_min(r) > 0.0)) {
      throw std::invalid_argument(std::string("motion sigma_min[") + rows[r] + "] must be finite and > 0, got " +
                                  std::to_string(sigma_min(r)));
    }
  }
}

MecanumMotionModel::MecanumMotionModel(const MecanumMotionParams& params) : params_(params) {
  params_.validate();
}

Pose2 MecanumMotionModel::apply(const Pose2& x, const Increment& u, const Noise& w) {
  const double dx = u(0) + w(0), dy = u(1) + w(1), dth = u(2) + w(2);
  const double mid = x(2) + 0.5 * dth;
  const double c = std::cos(mid), s = std::sin(mid);
  return Pose2(x(0) + dx * c - dy * s, x(1) + dx * s + dy * c, wrapAngle(x(2) + dth));
}

void MecanumMotionModel::jacobians(const Pose2& x, const Increment& u, Matrix3& phi, Matrix3& w) {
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

MecanumMotionModel::Matrix3 MecanumMotionModel::jacobianState(const Pose2& x, const Increment& u) {
  Matrix3 phi, w;
  jacobians(x, u, phi, w);
  return phi;
}

MecanumMotionModel::Matrix3 MecanumMotionModel::jacobianNoise(const Pose2& x, const Increment& u) {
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
