#include <gtest/gtest.h>

#include <cmath>

#include "rfid_trajectory_pf/OdometryMotionModel.h"

using namespace rfid_trajectory_pf;

TEST(OdometryMotionModel, NoNoiseIsExactComposition) {
  OdometryMotionParams p;
  p.rot_per_rot = p.rot_per_trans = p.trans_per_trans = p.trans_per_rot = 0.0;
  OdometryMotionModel m(p);
  std::mt19937_64 rng(1);
  const Pose2 out = m.sample({1.0, 2.0, M_PI / 2}, {1.0, 0.0, 0.5}, rng);
  EXPECT_NEAR(out.x, 1.0, 1e-12);
  EXPECT_NEAR(out.y, 3.0, 1e-12);
  EXPECT_NEAR(out.theta, M_PI / 2 + 0.5, 1e-12);
}

TEST(OdometryMotionModel, RotationalStdIsFivePercentOfTurn) {
  OdometryMotionParams p;  // paper: 0.05·|Δθ|
  p.rot_per_trans = p.trans_per_trans = 0.0;
  OdometryMotionModel m(p);
  EXPECT_DOUBLE_EQ(m.rotationStd({0, 0, -1.0}), 0.05);
  std::mt19937_64 rng(2);
  const int n = 20000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double e = m.sample({}, {0, 0, 1.0}, rng).theta - 1.0;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sd, 0.05, 0.0015);
}

TEST(OdometryMotionModel, TranslationNoiseScalesWithDistance) {
  OdometryMotionParams p;
  p.rot_per_rot = p.rot_per_trans = 0.0;
  p.trans_per_trans = 0.1;
  OdometryMotionModel m(p);
  std::mt19937_64 rng(3);
  const int n = 20000;
  double sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2 out = m.sample({}, {2.0, 0, 0}, rng);
    sum_sq += (out.x - 2.0) * (out.x - 2.0);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.2, 0.006);  // 0.1 m per m × 2 m
}

TEST(OdometryMotionModel, RejectsNegativeNoise) {
  OdometryMotionParams p;
  p.rot_per_rot = -0.1;
  try {
    OdometryMotionModel m(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rot_per_rot"), std::string::npos);
  }
}
