#include <gtest/gtest.h>

#include <cmath>

#include "rfid_floor_localizer/Mcpf.h"
#include "rfid_floor_localizer/Qefir.h"
#include "rfid_floor_localizer/Qekf.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

namespace {

FloorMeasurementParams quietReader() {
  FloorMeasurementParams p;
  p.latency = 0.0;
  p.tag_placement_sigma = 0.005;
  return p;
}

FloorStep standStill(ReaderObservation obs = ReaderObservation::kNotPolled, Eigen::Vector2d tag = {0, 0}) {
  FloorStep s;
  s.dt = 0.01;
  s.observation = obs;
  s.tag_position = tag;
  return s;
}

}  // namespace

TEST(Qekf, PredictedDetectionShrinksCovarianceWithoutMoving) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  Qekf f(motion, meas);
  f.initialize(PoseVector(1.0, 2.0, 0.3), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  f.step(standStill(ReaderObservation::kTag, {1.05, 2.0}));
  EXPECT_EQ(f.predictedDetections(), 1u);
  EXPECT_NEAR((f.pose() - PoseVector(1.0, 2.0, 0.3)).norm(), 0.0, 1e-12);
  // S = 0.01 + Σ (≈ 0.0025) + R (0.005² = 2.5e-5) per axis at this geometry's x; P_xx' = P (1 − P / S).
  const double s = 0.01 + meas.areaCovariance()(0, 0) + 2.5e-5;
  EXPECT_LT(f.covariance()(0, 0), 0.01 * (1.0 - 0.01 / (s + 0.001)));
  EXPECT_GT(f.covariance()(0, 0), 0.0);
}

TEST(Qekf, UnpredictedDetectionPullsTowardTheTag) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  Qekf f(motion, meas);
  f.initialize(PoseVector(0, 0, 0), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  // ẑ = (0.2, 0) lies outside R = 0.1: Δy = (−0.2, 0). H = [[-1, 0, 0], [0, -1, -0.2]] at θ = 0, so the
  // x row decouples: K_xx = 0.01 / (0.01 + Σ_xx + R_xx) and x moves by 0.2 K_xx; y and θ do not move.
  f.step(standStill(ReaderObservation::kTag, {0.2, 0.0}));
  const double k = 0.01 / (0.01 + meas.areaCovariance()(0, 0) + 2.5e-5);
  EXPECT_NEAR(f.pose().x(), 0.2 * k, 1e-6);
  EXPECT_NEAR(f.pose().y(), 0.0, 1e-9);
  EXPECT_NEAR(f.pose().z(), 0.0, 1e-9);
  EXPECT_EQ(f.predictedDetections(), 0u);
}

TEST(Qekf, PredictionFollowsOdometryAndGrowsCovariance) {
  MecanumMotionParams mp;
  mp.alpha << 0.02, 0.01, 0.002, 0.01,
              0.01, 0.04, 0.002, 0.01,
              0.01, 0.02, 0.01, 0.05;
  const MecanumMotionModel motion(mp);
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  Qekf f(motion, meas);
  f.initialize(PoseVector(0, 0, M_PI / 2), Eigen::Matrix3d::Zero());
  FloorStep s = standStill();
  s.u << 0.1, 0.0, 0.0, 0.0;
  for (int i = 0; i < 10; ++i) f.step(s);
  EXPECT_NEAR(f.pose().x(), 0.0, 1e-12);
  EXPECT_NEAR(f.pose().y(), 1.0, 1e-12);
  // σ_x = 0.02 · 0.1 per step along the robot's x, which is the world's y: variance 10 · (0.002)².
  EXPECT_NEAR(f.covariance()(1, 1), 10 * 0.002 * 0.002, 1e-9);
  EXPECT_GT(f.covariance()(0, 0), 10 * 0.001 * 0.001 * 0.99);
}

TEST(Qefir, HorizonRerunFromUnitGainHandCase) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  QefirParams params;
  params.horizon = 3;
  Qefir f(motion, meas, params);
  f.initialize(PoseVector(0, 0, 0), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  f.step(standStill());
  f.step(standStill());
  EXPECT_TRUE(f.bootstrapping());
  // Step 3 completes the horizon: re-run from the initial pose with G = I; with u = 0, Φ = I and
  // G = I − Hᵀ(I + HHᵀ)⁻¹H. H = [[-1, 0, 0], [0, -1, -0.2]]: the x row gives G Hᵀ Δy = (0.5 · 0.2, 0, 0).
  f.step(standStill(ReaderObservation::kTag, {0.2, 0.0}));
  EXPECT_FALSE(f.bootstrapping());
  EXPECT_NEAR(f.pose().x(), 0.1, 1e-9);
  EXPECT_NEAR(f.pose().y(), 0.0, 1e-12);
  EXPECT_NEAR(f.pose().z(), 0.0, 1e-12);
  EXPECT_NEAR(f.noisePowerGain()(0, 0), 0.5, 1e-12);
  // Steps 4, 5 re-run horizons that still contain the detection (from the stored estimates 0 and 0).
  f.step(standStill());
  EXPECT_NEAR(f.pose().x(), 0.1, 1e-9);
  f.step(standStill());
  EXPECT_NEAR(f.pose().x(), 0.1, 1e-9);
  // Step 6: the horizon starts at the estimate after step 3 (0.1) and holds no detection.
  f.step(standStill());
  EXPECT_NEAR(f.pose().x(), 0.1, 1e-9);
  EXPECT_NEAR(f.noisePowerGain()(0, 0), 1.0, 1e-12);
}

TEST(Qefir, LengthUnitWeighsHeadingAgainstPosition) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  // One step with the tag 0.2 m to the left (ẑ = (0, 0.2) at θ = 0): H = [[-1, 0, 0], [0, -1, 0]] has no
  // heading column there (the antenna is at the centre), so the y row alone: gain u² / (u² + u²) = 1/2
  // whatever the unit, y moves by 0.1. Then a step of 1 m forward makes the heading observable.
  for (double unit : {1.0, 0.01}) {
    QefirParams params;
    params.horizon = 2;
    params.length_unit = unit;
    Qefir f(motion, meas, params);
    f.initialize(PoseVector(0, 0, 0), Eigen::Matrix3d::Identity() * 1e-4);
    f.step(standStill());
    f.step(standStill(ReaderObservation::kTag, {0.0, 0.2}));
    EXPECT_NEAR(f.pose().y(), 0.1, 1e-9) << unit;
  }
  // 1 m forward, then the tag 0.2 m to the left: Δy = (0, −0.2). The motion couples heading into y:
  // P̄ = Φ diag(u², u², 1) Φᵀ has P̄_yy = u² + 1, P̄_yθ = 1. In metres heading and y share the correction;
  // in centimetres (u = 0.01) the heading, uncertain by 1 rad against 1 cm, takes almost all of it.
  double heading[2];
  int i = 0;
  for (double unit : {1.0, 0.01}) {
    QefirParams params;
    params.horizon = 2;
    params.length_unit = unit;
    Qefir f(motion, meas, params);
    f.initialize(PoseVector(0, 0, 0), Eigen::Matrix3d::Identity() * 1e-4);
    FloorStep forward = standStill();
    forward.u << 1.0, 0.0, 0.0, 0.0;
    f.step(forward);
    f.step(standStill(ReaderObservation::kTag, {1.0, 0.2}));
    heading[i++] = f.pose().z();
  }
  // u = 1: P̄ = [[1,0,0],[0,2,1],[0,1,1]], H = [[-1,0,0.2],[0,-1,0]], S = I + HP̄Hᵀ = [[2.04,-0.2],[-0.2,3]];
  // the θ row of P̄Hᵀ is (0.2, −1), S⁻¹ Δy = (−0.04, −0.408) / det S with det S = 6.08:
  // θ += (0.2 · −0.04 + 0.408) / 6.08 = 0.4 / 6.08 = 0.0657895.
  EXPECT_NEAR(heading[0], 0.4 / 6.08, 1e-6);
  EXPECT_GT(heading[1], 0.19);
}

TEST(Qefir, RejectsTooShortHorizon) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  QefirParams params;
  params.horizon = 1;
  EXPECT_THROW(Qefir(motion, meas, params), std::invalid_argument);
}

namespace {

FloorMap oneTag() { return FloorMap::fromTags({{"A1", {0.0, 0.0}}}); }

double weightNear(const Mcpf& f, const Eigen::Vector2d& p, double r) {
  double w = 0.0;
  for (std::size_t i = 0; i < f.particles().size(); ++i) {
    if ((f.particles()[i].head<2>() - p).norm() < r) w += f.weights()[i];
  }
  return w;
}

}  // namespace

TEST(Mcpf, DetectionConcentratesParticlesOnTheTag) {
  const FloorMap map = oneTag();
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  McpfParams params;
  params.particles = 4000;
  Mcpf f(motion, meas, map, params);
  f.initialize(PoseVector(0.05, 0.0, 0.0), Eigen::Vector3d(0.01, 0.01, 0.0001).asDiagonal());
  EXPECT_NEAR(f.pose().x(), 0.05, 0.01);
  f.step(standStill(ReaderObservation::kTag, {0.0, 0.0}));
  // The posterior is the prior N((0.05, 0), 0.1² I) cut to the disc of radius 0.1 about the tag (softened by
  // 5 mm): mean pulled from 0.05 toward the tag, variance below the uniform disc's R²/4 = 0.0025.
  EXPECT_LT(f.pose().x(), 0.04);
  EXPECT_GT(f.pose().x(), 0.0);
  EXPECT_NEAR(f.pose().y(), 0.0, 0.01);
  EXPECT_LT(f.covariance()(0, 0), 0.0028);
  EXPECT_GT(f.covariance()(0, 0), 0.0010);
  EXPECT_GT(weightNear(f, {0, 0}, 0.11), 0.95);
  EXPECT_GE(f.resamplings(), 1u);
}

TEST(Mcpf, NoTagPollPushesParticlesOffTheTag) {
  const FloorMap map = oneTag();
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  McpfParams params;
  params.particles = 4000;
  Mcpf f(motion, meas, map, params);
  f.initialize(PoseVector(0.0, 0.0, 0.0), Eigen::Vector3d(0.01, 0.01, 0.0001).asDiagonal());
  const double before = weightNear(f, {0, 0}, 0.08);
  f.step(standStill(ReaderObservation::kNoTag));
  // p(no tag) inside is 1 − 0.95 (+ floor): the weight there drops about twentyfold.
  EXPECT_GT(before, 0.2);
  EXPECT_LT(weightNear(f, {0, 0}, 0.08), 0.15 * before);
}

TEST(Mcpf, SameSeedSameParticlesOtherSeedOthers) {
  const FloorMap map = oneTag();
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  McpfParams params;
  params.particles = 100;
  Mcpf a(motion, meas, map, params), b(motion, meas, map, params);
  params.seed = 2;
  Mcpf c(motion, meas, map, params);
  for (Mcpf* f : {&a, &b, &c}) {
    f->initialize(PoseVector(0, 0, 0), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    FloorStep s = standStill(ReaderObservation::kTag, {0.0, 0.0});
    s.u << 0.01, 0.0, 0.0, 0.0;
    f->step(s);
  }
  EXPECT_EQ(a.particles(), b.particles());
  EXPECT_NE(a.particles(), c.particles());
}

TEST(Mcpf, AllParticlesImpossibleLeavesWeightsAlone) {
  const FloorMap map = oneTag();
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  McpfParams params;
  params.particles = 100;
  params.likelihood_floor = 0.0;
  Mcpf f(motion, meas, map, params);
  f.initialize(PoseVector(5, 5, 0), Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal());
  f.step(standStill(ReaderObservation::kTag, {0.0, 0.0}));
  EXPECT_EQ(f.degenerateUpdates(), 1u);
  EXPECT_NEAR(f.pose().x(), 5.0, 0.01);
  EXPECT_NEAR(f.effectiveSampleSize(), 100.0, 1e-9);
}

TEST(Mcpf, RegularizedResamplingWidensTheCloudByTheKernel) {
  // A detection at the robot's centre says nothing about the heading, so resampling leaves the heading
  // spread as it was; the regularization kernel adds (h · h_opt)² of it, with h_opt = (4 / (N · 5))^(1/7)
  // = 0.296 for N = 4000: h = 3 makes the heading variance 1 + 0.789 times that of the plain filter.
  const FloorMap map = oneTag();
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1), quietReader());
  McpfParams params;
  params.particles = 4000;
  params.regularization = 0.0;
  Mcpf plain(motion, meas, map, params);
  params.regularization = 3.0;
  Mcpf regularized(motion, meas, map, params);
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.01, 0.01, 0.02 * 0.02).asDiagonal();
  for (Mcpf* f : {&plain, &regularized}) {
    f->initialize(PoseVector(0.05, 0.0, 0.0), prior);
    f->step(standStill(ReaderObservation::kTag, {0.0, 0.0}));
    ASSERT_EQ(f->resamplings(), 1u);
  }
  const double h = 3.0 * std::pow(4.0 / (4000.0 * 5.0), 1.0 / 7.0);
  EXPECT_NEAR(h, 0.888, 0.001);
  EXPECT_NEAR(regularized.covariance()(2, 2) / plain.covariance()(2, 2), 1.0 + h * h, 0.12);
  // The plain filter kept the prior's heading spread (resampling only duplicates particles).
  EXPECT_NEAR(plain.covariance()(2, 2), 0.02 * 0.02, 0.1 * 0.02 * 0.02);
}
