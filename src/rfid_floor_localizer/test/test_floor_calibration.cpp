// FloorCalibration recovers a drive's detection radius, detection probability, latency and odometry noise
// from odometry and polls alone. The drives here are made by a small generator of their own (straight
// lines forwards and back at four angles to the grid, odometry with Gaussian noise per step of a known
// size), not by the estimators' models.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "rfid_floor_localizer/FloorCalibration.h"

using namespace rfid_floor_localizer;

namespace {

FloorMap grid() {
  FloorGridDefinition g;
  g.origin = Eigen::Vector2d(0.125, 0.125);
  g.pitch = 0.25;
  g.rows = 25;
  g.columns = 40;
  g.uid_prefix = "E0040150";
  return FloorMap::fromGrid(g);
}

struct Drive {
  double radius = 0.1;
  double speed = 0.3;           // m/s
  double rate = 100.0;          // odometry Hz
  int poll_every = 2;           // odometry steps per poll
  double latency = 0.0;         // s: polls stamped this much after the read
  int drop_every = 0;           // every n-th poll that sees a tag misses it (0: none)
  double sigma_per_step = 0.0;  // odometry noise: σ = sigma_per_step · |Δ| on x and y (Eq. 5's α_xx = α_yy)
  double odom_scale = 1.0;      // odometry reports this times the distance driven
  double heading = 0.3;         // rad, held (Mecanum)
  unsigned seed = 1;
};

// Lines of 3 m through the floor centre at 20°, 110°, 65° and 155° (off the grid lines), each forwards and back, twice.
void drive(const FloorMap& map, const Drive& d, FloorCalibration& cal) {
  std::mt19937 rng(d.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector2d centre(5.0, 3.1);
  std::vector<Eigen::Vector2d> points;
  for (int rep = 0; rep < 2; ++rep) {
    for (double deg : {20.0, 110.0, 65.0, 155.0}) {
      const double a = deg * M_PI / 180.0 + 0.01 * rep;
      const Eigen::Vector2d u(std::cos(a), std::sin(a));
      points.push_back(centre - 1.5 * u);
      points.push_back(centre + 1.5 * u);
      points.push_back(centre - 1.5 * u);
    }
  }
  Eigen::Vector2d truth = points.front();
  PoseVector odom(0.0, 0.0, d.heading);
  double t = 100.0;
  int k = 0, seen = 0;
  cal.addOdometry(t, odom);
  const double ds = d.speed / d.rate;
  for (std::size_t w = 1; w < points.size(); ++w) {
    const Eigen::Vector2d seg = points[w] - points[w - 1];
    const int steps = static_cast<int>(std::round(seg.norm() / ds));
    for (int i = 0; i < steps; ++i, ++k) {
      const Eigen::Vector2d step = seg / steps;
      truth += step;
      t += 1.0 / d.rate;
      Eigen::Vector2d local = d.odom_scale * rotation2(d.heading).transpose() * step;
      local.x() += d.sigma_per_step * std::abs(local.x()) * n01(rng);
      local.y() += d.sigma_per_step * std::abs(local.y()) * n01(rng);
      odom.head<2>() += rotation2(odom.z()) * local;
      cal.addOdometry(t, odom);
      if (k % d.poll_every) continue;
      std::vector<std::string> uids;
      map.forEachTagNear(truth, d.radius, [&](const FloorTag& tag) {
        if ((tag.position - truth).norm() <= d.radius) uids.push_back(tag.uid);
      });
      if (!uids.empty() && d.drop_every && ++seen % d.drop_every == 0) uids.clear();
      cal.addPoll(t + d.latency, uids);
    }
  }
}

FloorCalibrationResult calibrate(const Drive& d, FloorLocalizerConfig base = {}) {
  const FloorMap map = grid();
  FloorCalibration cal(map, base);
  drive(map, d, cal);
  return cal.fit();
}

}  // namespace

TEST(FloorCalibration, NonNegativeLeastSquaresHoldsNegativeUnknownsAtZero) {
  // Unconstrained, x = (2, -1); with x >= 0 the second unknown sits at 0 and the first stays 2.
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd b(2);
  b << 2.0, -1.0;
  const Eigen::VectorXd x = nonNegativeLeastSquares(a, b);
  EXPECT_NEAR(x(0), 2.0, 1e-12);
  EXPECT_NEAR(x(1), 0.0, 1e-12);
  // b = 1 + 1·t with columns (1, t): exact, both positive.
  Eigen::MatrixXd c(3, 2);
  c << 1, 1, 1, 2, 1, 3;
  Eigen::VectorXd e(3);
  e << 2, 3, 4;
  const Eigen::VectorXd y = nonNegativeLeastSquares(c, e);
  EXPECT_NEAR(y(0), 1.0, 1e-9);
  EXPECT_NEAR(y(1), 1.0, 1e-9);
}

TEST(FloorCalibration, RadiusAndDetectionProbabilityFromThePasses) {
  Drive d;
  d.radius = 0.08;
  d.drop_every = 5;  // one in five polls that should see a tag misses it
  const FloorCalibrationResult r = calibrate(d);
  EXPECT_TRUE(r.radius.fitted) << r.summary();
  EXPECT_NEAR(r.config.detection_radius, 0.08, 0.006) << r.summary();
  EXPECT_TRUE(r.detection_probability.fitted);
  // Interior polls only (a pass starts and ends on a read): close to 4 in 5.
  EXPECT_NEAR(r.config.localizer.measurement.detection_probability, 0.8, 0.04) << r.summary();
  EXPECT_NEAR(r.poll_period, 0.02, 1e-9);
}

TEST(FloorCalibration, LatencyFromOppositePassesOverOneTag) {
  Drive d;
  d.latency = 0.05;
  const FloorCalibrationResult r = calibrate(d);
  EXPECT_TRUE(r.latency.fitted) << r.summary();
  EXPECT_GT(r.opposite_pairs, 20u);
  EXPECT_NEAR(r.config.localizer.measurement.latency, 0.05, 0.005) << r.summary();
  // Without latency the estimate is about zero (clamped at 0 when it comes out a little negative).
  d.latency = 0.0;
  EXPECT_LT(calibrate(d).config.localizer.measurement.latency, 0.005);
}

TEST(FloorCalibration, OdometryRowsScaledToTheDrivesError) {
  // The drive's odometry: σ = 0.1·|Δ| per 3 mm step on x and y. The base α says 0.3 on the diagonal,
  // so the fit must scale rows x and y by about 1/3 (the cross terms 0.1 of the base add a little).
  Drive d;
  d.sigma_per_step = 0.1;
  FloorLocalizerConfig base;
  base.localizer.motion.alpha.setZero();
  base.localizer.motion.alpha(0, 0) = 0.3;
  base.localizer.motion.alpha(1, 1) = 0.3;
  base.localizer.motion.alpha(2, 0) = 0.05;
  double sx = 0.0, sy = 0.0;
  const int seeds = 4;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    d.seed = seed;
    const FloorCalibrationResult r = calibrate(d, base);
    ASSERT_TRUE(r.alpha_x.fitted && r.alpha_y.fitted) << r.summary();
    EXPECT_GT(r.distance_pairs, 200u);
    sx += r.config.localizer.motion.alpha(0, 0) / seeds;
    sy += r.config.localizer.motion.alpha(1, 1) / seeds;
  }
  EXPECT_NEAR(sx, 0.1, 0.03);
  EXPECT_NEAR(sy, 0.1, 0.03);
}

TEST(FloorCalibration, SystematicScaleIsReportedAndAHeadingWithoutDriftGetsLittleHeadingNoise) {
  Drive d;
  const FloorCalibrationResult exact = calibrate(d);
  EXPECT_NEAR(exact.odometry_scale_x, 0.0, 0.002) << exact.summary();
  EXPECT_NEAR(exact.odometry_scale_y, 0.0, 0.002);
  // The heading never drifts: the angles between stretches carry only the line fits' noise, and the row
  // sigma_theta comes out (fitted or bounded) far below the base configuration's 0.3 per |dx|.
  EXPECT_LT(exact.config.localizer.motion.alpha(2, 0), 0.3 / 4) << exact.alpha_theta.source;
  // Odometry reporting 2 % more than driven: the map distance falls short by 0.02 / 1.02 per odometry metre.
  d.odom_scale = 1.02;
  const FloorCalibrationResult scaled = calibrate(d);
  EXPECT_NEAR(scaled.odometry_scale_x, -0.0196, 0.002) << scaled.summary();
  EXPECT_NEAR(scaled.odometry_scale_y, -0.0196, 0.002);
}

TEST(FloorCalibration, RefusesADriveWithoutTagsAndKeepsWhatItCannotFit) {
  const FloorMap map = grid();
  FloorCalibration empty(map, FloorLocalizerConfig{});
  EXPECT_THROW(empty.fit(), std::runtime_error);
  empty.addOdometry(0.0, PoseVector::Zero());
  empty.addOdometry(1.0, PoseVector(0.1, 0.0, 0.0));
  empty.addPoll(0.5, {"FFFF"});
  EXPECT_THROW(empty.fit(), std::runtime_error);
  EXPECT_EQ(empty.unknownUids(), 1u);
  EXPECT_THROW(empty.addOdometry(std::nan(""), PoseVector::Zero()), std::invalid_argument);

  // A polygon area: the radius is not the calibration's to set.
  FloorLocalizerConfig polygon;
  polygon.detection_polygon = {{0.1, 0.0}, {0.0, 0.1}, {-0.1, 0.0}, {0.0, -0.1}};
  Drive d;
  const FloorCalibrationResult r = calibrate(d, polygon);
  EXPECT_FALSE(r.radius.fitted);
  EXPECT_DOUBLE_EQ(r.config.detection_radius, polygon.detection_radius);
}

TEST(FloorCalibration, ItsFileLoadsOnTopOfTheConfiguration) {
  Drive d;
  d.latency = 0.03;
  const FloorCalibrationResult r = calibrate(d);
  const std::string path = ::testing::TempDir() + "/floor_calibration.yaml";
  std::ofstream(path) << r.yaml("synthetic drive");
  const FloorLocalizerConfig loaded = loadFloorLocalizerConfig(path);
  EXPECT_NEAR(loaded.detection_radius, r.config.detection_radius, 1e-5);
  EXPECT_NEAR(loaded.localizer.measurement.latency, r.config.localizer.measurement.latency, 1e-5);
  EXPECT_NEAR(loaded.localizer.measurement.detection_probability, r.config.localizer.measurement.detection_probability, 1e-5);
  EXPECT_TRUE(loaded.localizer.motion.alpha.isApprox(r.config.localizer.motion.alpha, 1e-5));
}
