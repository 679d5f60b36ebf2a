#include <gtest/gtest.h>

#include <random>

#include "rfid_floor_localizer/FloorMeasurementModel.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

TEST(FloorMeasurementModel, TagInAntennaFrameHandCases) {
  FloorMeasurementParams p;
  const FloorMeasurementModel centred(DetectionArea::circle(0.1), p);
  // Robot at (1, 1) facing +y; the tag 1 m ahead in the world is 1 m ahead (antenna x) in the antenna frame.
  Eigen::Vector2d z = centred.predict(PoseVector(1, 1, M_PI / 2), Eigen::Vector2d(1, 2));
  EXPECT_NEAR(z.x(), 1.0, 1e-12);
  EXPECT_NEAR(z.y(), 0.0, 1e-12);
  // Antenna 0.2 m ahead of the base, turned by 90°: at pose (0, 0, 0) it sits at (0.2, 0) looking +y.
  p.antenna_offset = PoseVector(0.2, 0.0, M_PI / 2);
  const FloorMeasurementModel offset(DetectionArea::circle(0.1), p);
  z = offset.predict(PoseVector(0, 0, 0), Eigen::Vector2d(0.3, 0.0));
  EXPECT_NEAR(z.x(), 0.0, 1e-12);
  EXPECT_NEAR(z.y(), -0.1, 1e-12);
  EXPECT_TRUE(offset.inArea(z));
  EXPECT_FALSE(offset.inArea(offset.predict(PoseVector(0, 0, 0), Eigen::Vector2d(0.0, 0.0))));
}

TEST(FloorMeasurementModel, JacobianMatchesNumericalDifferentiation) {
  FloorMeasurementParams p;
  p.antenna_offset = PoseVector(0.15, -0.05, 0.4);
  const FloorMeasurementModel m(DetectionArea::circle(0.1), p);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-3, 3), ang(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    const PoseVector x(pos(rng), pos(rng), ang(rng));
    const Eigen::Vector2d t(pos(rng), pos(rng));
    const FloorMeasurementModel::Jacobian h = m.jacobian(x, t);
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d(c) = 1e-6;
      const Eigen::Vector2d numeric = (m.predict(x + d, t) - m.predict(x - d, t)) / 2e-6;
      EXPECT_LT((h.col(c) - numeric).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial << " column " << c;
    }
  }
}

TEST(FloorMeasurementModel, NoiseForLatencyTimesSpeedAndPlacement) {
  FloorMeasurementParams p;
  p.latency = 0.02;
  p.tag_placement_sigma = 0.005;
  const FloorMeasurementModel m(DetectionArea::circle(0.1), p);
  // 0.5 m/s × 20 ms = 1 cm: 0.005² + 0.01² = 1.25e-4 m².
  EXPECT_NEAR(m.noiseCovariance(0.5)(0, 0), 1.25e-4, 1e-15);
  EXPECT_NEAR(m.noiseCovariance(0.5)(1, 1), 1.25e-4, 1e-15);
  EXPECT_EQ(m.noiseCovariance(0.5)(0, 1), 0.0);
  EXPECT_NEAR(m.edgeSigma(0.5), std::sqrt(1.25e-4), 1e-12);
  EXPECT_NEAR(m.areaCovariance()(0, 0), 0.1 * 0.1 / 4.0, 1e-5);
}

TEST(FloorMeasurementModel, CoverageProbabilityIsSmoothAcrossTheBorder) {
  FloorMeasurementParams p;
  p.detection_probability = 0.9;
  const FloorMeasurementModel m(DetectionArea::circle(0.1), p);
  const double edge = 0.01;
  EXPECT_NEAR(m.detectionProbability({0.1, 0.0}, edge), 0.45, 1e-12);   // on the border: half
  EXPECT_NEAR(m.detectionProbability({0.0, 0.0}, edge), 0.9, 1e-12);    // 10 σ inside
  EXPECT_NEAR(m.detectionProbability({0.11, 0.0}, edge), 0.9 * 0.158655, 1e-5);  // 1 σ outside
  EXPECT_LT(m.detectionProbability({0.15, 0.0}, edge), 1e-6);
  double previous = 1.0;
  for (double r = 0.0; r < 0.2; r += 0.001) {
    const double q = m.detectionProbability({0.0, r}, edge);
    EXPECT_LE(q, previous + 1e-15);
    previous = q;
  }
  EXPECT_NEAR(m.reach(edge), 0.14, 1e-12);
}

TEST(FloorMeasurementModel, RejectsBadParametersByName) {
  FloorMeasurementParams p;
  p.latency = -1.0;
  try {
    FloorMeasurementModel m(DetectionArea::circle(0.1), p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("latency"), std::string::npos);
  }
  p = FloorMeasurementParams();
  p.detection_probability = 0.0;
  EXPECT_THROW(FloorMeasurementModel(DetectionArea::circle(0.1), p), std::invalid_argument);
}

TEST(FloorMeasurementModel, AntennaOffsetFromDownwardOrFlatFrames) {
  // The simulator's mount: 0.2 m ahead, 15 mm up, pitched by +90° so that x looks down.
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.translation() = Eigen::Vector3d(0.2, -0.1, 0.015);
  down.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  PoseVector o = FloorMeasurementModel::antennaOffsetOnFloor(down);
  EXPECT_NEAR(o.x(), 0.2, 1e-12);
  EXPECT_NEAR(o.y(), -0.1, 1e-12);
  EXPECT_NEAR(o.z(), 0.0, 1e-12);
  // Looking down and turned by 30° about the robot's z axis.
  down.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())).toRotationMatrix();
  EXPECT_NEAR(FloorMeasurementModel::antennaOffsetOnFloor(down).z(), 0.5, 1e-12);
  // Flat (z up), yawed by −1 rad.
  Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
  flat.linear() = Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(FloorMeasurementModel::antennaOffsetOnFloor(flat).z(), -1.0, 1e-12);
}
