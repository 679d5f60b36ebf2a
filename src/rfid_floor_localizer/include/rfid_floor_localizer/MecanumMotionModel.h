// Probabilistic motion model of a Mecanum-wheeled robot (Heß & Röhrig, Sect. 5.3): the odometry increment
// u = (Δx_R, Δy_R, Δθ_R, Δφ_e) in the robot frame is corrupted by independent Gaussian noise
// w = (ε_x, ε_y, ε_θ) with σ = α·|u| (Eq. 5); the pose follows Eq. 7 (midpoint heading).
#pragma once

#include <Eigen/Core>
#include <random>

#include "rfid_core/ParameterTable.h"
#include "rfid_core/Pose2.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;

struct MecanumMotionParams {
  // Rows σ_x, σ_y, σ_θ; columns |Δx_R| (m), |Δy_R| (m), |Δθ_R| (rad), |Δφ_e| (rad); units follow the
  // rows (α(0, 2) is metres of σ_x per radian turned). Eq. 5 applies per odometry sample, so α depends on
  // the odometry rate: σ after a distance d in steps of δ grows as α √(d δ). The defaults are for 100 Hz
  // odometry at walking speed (δ ≈ 3 mm): α = 0.3 spreads ≈ 1.6 cm per metre, the size of a 1–2 % scale
  // error; lateral (roller) slip and rotation as large as forward, the coupling error as in Eq. 5.
  Eigen::Matrix<double, 3, 4> alpha = (Eigen::Matrix<double, 3, 4>() <<
      0.3, 0.1, 0.05, 0.01,
      0.1, 0.3, 0.05, 0.01,
      0.3, 0.3, 0.1, 0.05).finished();
  // Floor on each σ (m, m, rad) so that a standing robot's covariance stays positive definite.
  Eigen::Vector3d sigma_min = Eigen::Vector3d(1e-5, 1e-5, 1e-5);
  void addParameters(rfid_core::ParameterTable& table);
  // Throws std::invalid_argument naming the bad entry (alpha finite and >= 0, sigma_min > 0).
  void validate() const;
};

class MecanumMotionModel {
 public:
  using Matrix3 = Eigen::Matrix3d;
  using Increment = Eigen::Vector4d;
  using Noise = Eigen::Vector3d;

  explicit MecanumMotionModel(const MecanumMotionParams& params = {});

  // Eq. 7: f(x, u, w); the heading of the result is wrapped to (−π, π].
  static PoseVector apply(const PoseVector& x, const Increment& u, const Noise& w = Noise::Zero());
  // Eq. 10: Φ = ∂f/∂x and W = ∂f/∂w at (x, u, w = 0).
  static Matrix3 jacobianState(const PoseVector& x, const Increment& u);
  static Matrix3 jacobianNoise(const PoseVector& x, const Increment& u);
  // Both Jacobians with one evaluation of the trigonometry (the filters' hot path).
  static void jacobians(const PoseVector& x, const Increment& u, Matrix3& phi, Matrix3& w);

  // Eq. 5 (with the floor sigma_min).
  Eigen::Vector3d sigma(const Increment& u) const;
  // Eq. 11: Q = diag(σ²).
  Matrix3 processCovariance(const Increment& u) const;
  // One draw of w ~ N(0, Q(u)).
  template <class Rng>
  Noise sampleNoise(const Increment& u, Rng& rng) const {
    const Eigen::Vector3d s = sigma(u);
    std::normal_distribution<double> n(0.0, 1.0);
    return Noise(s.x() * n(rng), s.y() * n(rng), s.z() * n(rng));
  }

  const MecanumMotionParams& params() const { return params_; }

 private:
  MecanumMotionParams params_;
};

}  // namespace rfid_floor_localizer
