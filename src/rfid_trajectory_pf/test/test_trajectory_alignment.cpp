#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rfid_trajectory_pf/TrajectoryAlignment.h"

using namespace rfid_trajectory_pf;

TEST(TrajectoryAlignment, RecoversKnownTransform) {
  std::vector<Eigen::Vector2d> est, ref;
  const RigidTransform2D truth{0.7, {3.0, -2.0}};
  for (int i = 0; i < 50; ++i) {
    est.emplace_back(std::cos(0.2 * i) * 4.0, std::sin(0.3 * i) * 2.0 + 0.1 * i);
    ref.push_back(truth.apply(est.back()));
  }
  const auto r = TrajectoryAlignment::align(est, ref);
  EXPECT_NEAR(r.transform.rotation, 0.7, 1e-12);
  EXPECT_NEAR(r.transform.translation.x(), 3.0, 1e-12);
  EXPECT_NEAR(r.transform.translation.y(), -2.0, 1e-12);
  EXPECT_NEAR(r.mean_error, 0.0, 1e-12);
  EXPECT_NEAR(r.max_error, 0.0, 1e-12);
}

TEST(TrajectoryAlignment, HandCheckedResidual) {
  // Square of side 2 vs. the same square with one corner pushed out by 1 m along x.
  const std::vector<Eigen::Vector2d> ref = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  std::vector<Eigen::Vector2d> est = ref;
  est[1].x() += 1.0;
  const auto r = TrajectoryAlignment::align(est, ref);
  // Optimal rotation: Σ a×b / Σ a·b over centred points; the residuals must have zero mean (translation
  // optimal) and be smaller than the unaligned error of 0.25 m mean.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < 4; ++i) sum += r.transform.apply(est[i]) - ref[i];
  EXPECT_NEAR(sum.norm(), 0.0, 1e-12);
  EXPECT_LT(r.mean_error, 0.5);
  EXPECT_GT(r.max_error, 0.5);  // the moved corner keeps most of its metre
  EXPECT_NEAR(r.final_deviation, 2.0, 1e-12);
}

TEST(TrajectoryAlignment, NoisyPointsGiveNoiseSizedResidual) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<Eigen::Vector2d> est, ref;
  const RigidTransform2D truth{-2.0, {10.0, 5.0}};
  for (int i = 0; i < 2000; ++i) {
    est.emplace_back(0.01 * i, std::sin(0.01 * i));
    ref.push_back(truth.apply(est.back()) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  const auto r = TrajectoryAlignment::align(est, ref);
  EXPECT_NEAR(r.transform.rotation, -2.0, 0.01);
  // Mean of a 2D Rayleigh with σ = 0.1: σ·sqrt(π/2) = 0.1253.
  EXPECT_NEAR(r.mean_error, 0.1253, 0.005);
}

TEST(TrajectoryAlignment, RejectsMismatchedInput) {
  EXPECT_THROW(TrajectoryAlignment::fit({{0, 0}}, {{0, 0}}), std::invalid_argument);
  EXPECT_THROW(TrajectoryAlignment::fit({{0, 0}, {1, 1}}, {{0, 0}}), std::invalid_argument);
}

TEST(TrajectoryAlignment, ByStampInterpolatesTheReference) {
  // Reference: straight line x = t at 1 Hz; estimate at half-seconds, rotated by 90°, one outside the span.
  std::vector<rfid_core::StampedPose> ref, est;
  for (int i = 0; i <= 10; ++i) {
    rfid_core::StampedPose p;
    p.stamp = i;
    p.position = {double(i), 0, 0};
    ref.push_back(p);
  }
  for (double t : {0.5, 2.5, 4.5, 9.5, 11.5}) {
    rfid_core::StampedPose p;
    p.stamp = t;
    p.position = {0, t, 0};
    est.push_back(p);
  }
  const auto r = TrajectoryAlignment::alignByStamp(est, ref);
  EXPECT_EQ(r.points, 4u);
  EXPECT_NEAR(r.mean_error, 0.0, 1e-9);
  EXPECT_NEAR(r.transform.rotation, -M_PI / 2, 1e-9);
  EXPECT_NEAR(r.final_deviation, 9.0, 1e-9);  // 0.5 → 9.5 (11.5 lies outside the reference)
}
