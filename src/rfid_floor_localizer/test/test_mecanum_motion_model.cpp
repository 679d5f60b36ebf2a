#include <gtest/gtest.h>

#include <random>

#include "rfid_floor_localizer/MecanumMotionModel.h"

using namespace rfid_floor_localizer;

namespace {

// Central differences of f in x (what = 0) or w (what = 1), with the heading difference wrapped.
Eigen::Matrix3d numericJacobian(const PoseVector& x, const Eigen::Vector4d& u, int what) {
  const double h = 1e-6;
  Eigen::Matrix3d j;
  for (int c = 0; c < 3; ++c) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(c) = h;
    const PoseVector plus = what == 0 ? MecanumMotionModel::apply(x + d, u) : MecanumMotionModel::apply(x, u, d);
    const PoseVector minus = what == 0 ? MecanumMotionModel::apply(x - d, u) : MecanumMotionModel::apply(x, u, -d);
    Eigen::Vector3d diff = plus - minus;
    diff.z() = wrapAngle(diff.z());
    j.col(c) = diff / (2.0 * h);
  }
  return j;
}

}  // namespace

TEST(MecanumMotionModel, PoseUpdateEq7HandCases) {
  using M = MecanumMotionModel;
  PoseVector x = M::apply(PoseVector(0, 0, 0), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_NEAR(x.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.y(), 0.0, 1e-12);
  x = M::apply(PoseVector(0, 0, M_PI / 2), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_NEAR(x.x(), 0.0, 1e-12);
  EXPECT_NEAR(x.y(), 1.0, 1e-12);
  // Sideways: +y in the robot frame at heading 0 is +y in the world.
  x = M::apply(PoseVector(2, 3, 0), Eigen::Vector4d(0, 1, 0, 0));
  EXPECT_NEAR(x.x(), 2.0, 1e-12);
  EXPECT_NEAR(x.y(), 4.0, 1e-12);
  // Midpoint heading: 1 m forward while turning 90° moves along 45°.
  x = M::apply(PoseVector(0, 0, 0), Eigen::Vector4d(1, 0, M_PI / 2, 0));
  EXPECT_NEAR(x.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(x.y(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(x.z(), M_PI / 2, 1e-12);
  // Noise enters like the increment: ε_x = 0.1 adds 10 cm forward; heading wraps.
  x = M::apply(PoseVector(0, 0, 3.0), Eigen::Vector4d(0, 0, 0.5, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_NEAR(x.z(), 3.5 - 2 * M_PI, 1e-12);
  x = M::apply(PoseVector(0, 0, 0), Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NEAR(x.x(), 1.1, 1e-12);
}

TEST(MecanumMotionModel, JacobiansMatchNumericalDifferentiation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-M_PI, M_PI), inc(-0.3, 0.3), rot(-0.5, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    const PoseVector x(pos(rng), pos(rng), ang(rng));
    const Eigen::Vector4d u(inc(rng), inc(rng), rot(rng), rot(rng));
    const Eigen::Matrix3d phi = MecanumMotionModel::jacobianState(x, u);
    const Eigen::Matrix3d w = MecanumMotionModel::jacobianNoise(x, u);
    EXPECT_LT((phi - numericJacobian(x, u, 0)).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
    EXPECT_LT((w - numericJacobian(x, u, 1)).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
  }
}

TEST(MecanumMotionModel, SigmaIsAlphaTimesAbsoluteIncrement) {
  MecanumMotionParams p;
  p.alpha << 0.02, 0.01, 0.002, 0.0,
             0.01, 0.04, 0.002, 0.0,
             0.01, 0.02, 0.01, 0.05;
  const MecanumMotionModel m(p);
  const Eigen::Vector3d s = m.sigma(Eigen::Vector4d(0.1, -0.2, 0.05, -0.02));
  EXPECT_NEAR(s.x(), 0.02 * 0.1 + 0.01 * 0.2 + 0.002 * 0.05, 1e-15);
  EXPECT_NEAR(s.y(), 0.01 * 0.1 + 0.04 * 0.2 + 0.002 * 0.05, 1e-15);
  EXPECT_NEAR(s.z(), 0.01 * 0.1 + 0.02 * 0.2 + 0.01 * 0.05 + 0.05 * 0.02, 1e-15);
  const Eigen::Matrix3d q = m.processCovariance(Eigen::Vector4d(0.1, -0.2, 0.05, -0.02));
  EXPECT_NEAR(q(0, 0), s.x() * s.x(), 1e-18);
  EXPECT_EQ(q(0, 1), 0.0);
  // Standing still: the floor sigma_min.
  EXPECT_DOUBLE_EQ(m.sigma(Eigen::Vector4d::Zero()).x(), p.sigma_min.x());
}

TEST(MecanumMotionModel, SampledNoiseHasTheModelSpread) {
  const MecanumMotionModel m;
  const Eigen::Vector4d u(0.5, 0.2, 0.1, 0.0);
  const Eigen::Vector3d s = m.sigma(u);
  std::mt19937_64 rng(3);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d w = m.sampleNoise(u, rng);
    sum += w;
    sq += w.cwiseProduct(w);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sum(i) / n, 0.0, 4.0 * s(i) / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq(i) / n), s(i), 0.02 * s(i));
  }
}

TEST(MecanumMotionModel, RejectsNegativeAlphaByName) {
  MecanumMotionParams p;
  p.alpha(1, 3) = -0.1;
  try {
    MecanumMotionModel m(p);
    FAIL() << "accepted a negative alpha";
  } catch (const std::invalid_argument& e) {
    // Row y (2), column |dphi_e| (4).
    EXPECT_NE(std::string(e.what()).find("'motion_alpha' entry (row 2, column 4) has -0.1, outside"), std::string::npos)
        << e.what();
  }
}
