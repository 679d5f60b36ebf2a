#include "rfid_sim_reader/AmclStandIn.h"
#include "rfid_sim_reader/DiffDriveOdometry.h"
#include "rfid_sim_reader/MecanumOdometry.h"
#include "rfid_sim_reader/PathFollower.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {
DiffDriveNoise only(double DiffDriveNoise::*field, double value) {
  DiffDriveNoise n{0, 0, 0, 0, 0, 0};
  n.*field = value;
  return n;
}

// Dead-reckoned pose after driving `distance` straight ahead in 1 cm steps.
Pose2 driveStraight(const DiffDriveNoise& noise, double distance, std::uint64_t seed) {
  DiffDriveOdometry odo(noise, seed);
  Pose2 p;
  const int steps = static_cast<int>(std::round(distance / 0.01));
  for (int i = 0; i < steps; ++i) p = integrate(p, odo.measure({0.01, 0.0, 0.0}));
  return p;
}

double stdOf(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}
}  // namespace

TEST(DiffDriveOdometry, RandomDistanceErrorGrowsWithTheSquareRootOfDistance) {
  const DiffDriveNoise n = only(&DiffDriveNoise::distance_sigma, 0.01);  // 1 cm / sqrt(m)
  std::vector<double> e5, e20;
  for (int s = 0; s < 600; ++s) {
    e5.push_back(driveStraight(n, 5.0, s).x - 5.0);
    e20.push_back(driveStraight(n, 20.0, s).x - 20.0);
  }
  EXPECT_NEAR(stdOf(e5), 0.01 * std::sqrt(5.0), 0.1 * 0.01 * std::sqrt(5.0));
  EXPECT_NEAR(stdOf(e20), 0.01 * std::sqrt(20.0), 0.1 * 0.01 * std::sqrt(20.0));
}

TEST(DiffDriveOdometry, HeadingErrorPerDistanceAndPerTurn) {
  const DiffDriveNoise n = only(&DiffDriveNoise::heading_per_distance, 0.02);
  std::vector<double> yaw;
  for (int s = 0; s < 600; ++s) yaw.push_back(driveStraight(n, 9.0, s).theta);
  EXPECT_NEAR(stdOf(yaw), 0.02 * 3.0, 0.006);  // 0.02 rad/sqrt(m) * sqrt(9 m)
  const DiffDriveNoise t = only(&DiffDriveNoise::heading_per_turn, 0.05);
  std::vector<double> turned;
  for (int s = 0; s < 600; ++s) {
    DiffDriveOdometry odo(t, s);
    double yaw_sum = 0.0;
    for (int i = 0; i < 400; ++i) yaw_sum += odo.measure({0, 0, M_PI / 400}).dyaw;  // half a turn
    turned.push_back(yaw_sum - M_PI);
  }
  EXPECT_NEAR(stdOf(turned), 0.05 * std::sqrt(M_PI), 0.009);
}

TEST(DiffDriveOdometry, SystematicErrorsGrowLinearlyAndAreFixedPerRun) {
  const DiffDriveNoise n = only(&DiffDriveNoise::distance_scale_sigma, 0.01);
  std::vector<double> e10;
  for (int s = 0; s < 600; ++s) {
    const double e = driveStraight(n, 10.0, s).x - 10.0;
    EXPECT_NEAR(driveStraight(n, 20.0, s).x - 20.0, 2.0 * e, 1e-9);  // linear in distance, same run
    e10.push_back(e);
  }
  EXPECT_NEAR(stdOf(e10), 0.1, 0.01);
}

TEST(MecanumOdometry, NoiseFollowsTheAlphaMatrixOfEq5) {
  MecanumNoise n;
  n.alpha.setZero();
  n.alpha(0, 0) = 0.05;  // sigma_x = 0.05 |dx|
  n.alpha(1, 0) = 0.02;  // sigma_y = 0.02 |dx|
  n.alpha(1, 1) = 0.10;  // sigma_y = 0.10 |dy|
  n.coupling_per_distance = 0.0;
  MecanumOdometry odo(n, 3);
  std::vector<double> ex, ey, ey_side;
  for (int i = 0; i < 20000; ++i) {
    const MecanumMeasurement m = odo.measure({0.01, 0.0, 0.0});
    ex.push_back(m.odometry.dx - 0.01);
    ey.push_back(m.odometry.dy);
    ey_side.push_back(odo.measure({0.0, 0.01, 0.0}).odometry.dy - 0.01);
  }
  EXPECT_NEAR(stdOf(ex), 0.05 * 0.01, 0.05 * 0.01 * 0.03);
  EXPECT_NEAR(stdOf(ey), 0.02 * 0.01, 0.02 * 0.01 * 0.03);
  EXPECT_NEAR(stdOf(ey_side), 0.10 * 0.01, 0.10 * 0.01 * 0.03);
}

TEST(MecanumOdometry, CouplingErrorIsAccumulatedAndFeedsTheNoise) {
  MecanumNoise n;
  n.alpha.setZero();
  n.alpha(2, 3) = 0.5;  // sigma_theta = 0.5 |dphi_e|
  n.coupling_per_distance = 0.2;
  MecanumOdometry odo(n, 4);
  double sum = 0.0;
  std::vector<double> dphi;
  for (int i = 0; i < 10000; ++i) {
    const MecanumMeasurement m = odo.measure({0.01, 0.0, 0.0});
    sum += m.coupling_delta;
    dphi.push_back(m.coupling_delta);
    EXPECT_EQ(m.odometry.dyaw == 0.0, m.coupling_delta == 0.0);
  }
  EXPECT_DOUBLE_EQ(odo.couplingError(), sum);
  EXPECT_NEAR(stdOf(dphi), 0.2 * 0.01, 0.0001);
}

TEST(PathFollower, DifferentialDriveReachesEveryWaypointWithinLimits) {
  PathFollowerParams p;
  p.max_speed = 0.2;
  PathFollower f(p, {{2, 0}, {2, 2}, {0, 0}});
  Pose2 pose;
  double max_v = 0.0;
  for (int i = 0; i < 20000 && !f.finished(); ++i) {
    const Twist2 v = f.command(pose, 0.02);
    EXPECT_EQ(v.vy, 0.0);
    max_v = std::max(max_v, v.vx);
    pose = integrate(pose, incrementOf(v, 0.02));
  }
  EXPECT_TRUE(f.finished());
  EXPECT_LE(max_v, 0.2 + 1e-12);
  EXPECT_LT(std::hypot(pose.x, pose.y), p.waypoint_tolerance + 0.01);
}

TEST(PathFollower, HolonomicHoldsItsHeading) {
  PathFollowerParams p;
  p.holonomic = 1.0;
  p.heading = 0.3;
  PathFollower f(p, {{1, 0}, {1, 1}});
  Pose2 pose{0, 0, 0.3};
  for (int i = 0; i < 5000 && !f.finished(); ++i) {
    pose = integrate(pose, incrementOf(f.command(pose, 0.01), 0.01));
    EXPECT_NEAR(pose.theta, 0.3, 1e-6);
  }
  EXPECT_TRUE(f.finished());
  EXPECT_NEAR(pose.x, 1.0, 0.06);
  EXPECT_NEAR(pose.y, 1.0, 0.06);
}

TEST(AmclStandIn, UpdatesOnlyAfterMovingAndHasTheConfiguredError) {
  AmclParams p;
  AmclStandIn amcl(p, 9);
  EXPECT_TRUE(amcl.update({0, 0, 0}));  // initial estimate
  EXPECT_FALSE(amcl.update({0.19, 0, 0}));
  EXPECT_TRUE(amcl.update({0.21, 0, 0}));
  EXPECT_FALSE(amcl.update({0.21, 0, 0.5}));
  EXPECT_TRUE(amcl.update({0.21, 0, 0.53}));
  std::vector<double> ex, ey, eyaw;
  double x = 0.21;
  for (int i = 0; i < 20000; ++i) {
    x += 0.25;
    ASSERT_TRUE(amcl.update({x, 0, 0.53}));
    ex.push_back(amcl.estimate().x - x);
    eyaw.push_back(amcl.estimate().theta - 0.53);
  }
  EXPECT_NEAR(stdOf(ex), p.sigma_xy, 0.1 * p.sigma_xy);
  EXPECT_NEAR(stdOf(eyaw), p.sigma_yaw, 0.1 * p.sigma_yaw);
  // Correlated along the path: successive updates 0.25 m apart correlate by exp(-0.25 / 2) = 0.88.
  double c = 0, v = 0;
  for (std::size_t i = 1; i < ex.size(); ++i) c += ex[i] * ex[i - 1], v += ex[i] * ex[i];
  EXPECT_NEAR(c / v, std::exp(-0.25 / p.correlation_distance), 0.03);
}
