// Quantized extended finite impulse response filter (Heß & Röhrig, Algorithm 3; recursion as confirmed in
// shared/papers/README.md after Shmaliy & Simon 2013). At every step k the filter re-runs the last N steps
// from its own estimate at s = k − N with G_s = I:
//   x⁻_l = f(x_{l−1}, u_l, 0),  P̄ = Φ_l G_{l−1} Φ_lᵀ,
//   on a detection: G_l = P̄ − P̄Hᵀ(I + H P̄ Hᵀ)⁻¹ H P̄,  x_l = x⁻_l + G_l H_lᵀ Δy_l  (Δy as in the QEKF),
//   otherwise G_l = P̄ (H = 0 in the information form), x_l = x⁻_l.
// No Q and no R: the horizon N is the only design parameter. Until N steps exist it is bootstrapped by a
// QEKF. Steps and estimates live in fixed-capacity ring buffers: a step allocates nothing.
#pragma once

#include <vector>

#include "rfid_core/ParameterTable.h"
#include "rfid_floor_localizer/FloorEstimator.h"
#include "rfid_floor_localizer/Qekf.h"

namespace rfid_floor_localizer {

struct QefirParams {
  int horizon = 200;  // N, steps
  // The length unit (m) in which G_s = I and R = I hold. The EFIR ignores noise statistics, but G = I
  // still weighs position against heading by the units: in metres 1 m against 1 rad, in millimetres (the
  // paper's figures) 1 mm against 1 rad. In SI: G_s = diag(u², u², 1), R = u² I.
  double length_unit = 1.0;
  void addParameters(rfid_core::ParameterTable& table, const std::string& prefix);
  void validate() const;
};

class Qefir : public FloorEstimator {
 public:
  Qefir(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement, const QefirParams& params = {});

  const char* name() const override { return "qefir"; }
  void initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) override;
  void step(const FloorStep& step) override;
  PoseVector pose() const override { return x_; }
  // G of the last run scaled by the measurement variance (Σ of 𝒜): G is the covariance for R = I, Q = 0.
  // While bootstrapping, the QEKF's covariance.
  Eigen::Matrix3d covariance() const override;

  bool bootstrapping() const { return steps_seen_ < static_cast<std::size_t>(params_.horizon); }
  const Eigen::Matrix3d& noisePowerGain() const { return g_; }
  const QefirParams& params() const { return params_; }

 private:
  FloorMeasurementModel measurement_;
  QefirParams params_;
  Qekf bootstrap_;
  // steps_[i % N] is step i (1-based count of steps since initialize); estimates_[i % (N + 1)] the
  // estimate after step i, estimates_[0] the initial pose.
  std::vector<FloorStep> steps_;
  std::vector<PoseVector> estimates_;
  std::size_t steps_seen_ = 0;
  PoseVector x_ = PoseVector::Zero();
  Eigen::Matrix3d g_ = Eigen::Matrix3d::Identity();
  double gain_scale_ = 1.0;
  Eigen::Matrix3d g_start_ = Eigen::Matrix3d::Identity();
  double unit_variance_ = 1.0;
};

}  // namespace rfid_floor_localizer
