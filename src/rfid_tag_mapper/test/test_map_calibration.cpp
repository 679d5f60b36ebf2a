#include <gtest/gtest.h>

#include <cmath>

#include "rfid_tag_mapper/MapCalibration.h"

using namespace rfid_tag_mapper;

TEST(MapCalibration, MahalanobisByHand) {
  const Eigen::Matrix3d c = Eigen::Vector3d(1.0, 4.0, 9.0).asDiagonal();
  // (1/1)^2 + (2/2)^2 = 2 in x/y; + (3/3)^2 = 3 with z.
  EXPECT_NEAR(squaredMahalanobis(Eigen::Vector3d(1, 2, 3), c, 2), 2.0, 1e-9);
  EXPECT_NEAR(squaredMahalanobis(Eigen::Vector3d(1, 2, 3), c, 3), 3.0, 1e-9);
  // Correlated x/y: C = [[2, 1], [1, 2]], C^-1 = [[2, -1], [-1, 2]] / 3; e = (1, 1): (2 - 1 - 1 + 2) / 3.
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k.topLeftCorner<2, 2>() << 2.0, 1.0, 1.0, 2.0;
  EXPECT_NEAR(squaredMahalanobis(Eigen::Vector3d(1, 1, 0), k, 2), 2.0 / 3.0, 1e-9);
}

TEST(MapCalibration, CollapsedCloudIsOutsideEveryEllipse) {
  const double d2 = squaredMahalanobis(Eigen::Vector3d(0.1, 0, 0), Eigen::Matrix3d::Zero(), 2);
  EXPECT_TRUE(std::isfinite(d2));
  EXPECT_GT(d2, 1e9);  // 0.01 m^2 / 1e-12 m^2
}

TEST(MapCalibration, CoverageAndMeanNormalisedError) {
  const Eigen::Matrix3d c = Eigen::Vector3d(1.0, 4.0, 9.0).asDiagonal();
  MapCalibration cal(2);
  cal.add(Eigen::Vector3d(1, 2, 0), c);  // d^2 = 2: inside 68 % (2.28) and 95 % (5.99)
  cal.add(Eigen::Vector3d(2, 0, 0), c);  // d^2 = 4: inside 95 % only
  cal.add(Eigen::Vector3d(3, 0, 0), c);  // d^2 = 9: outside both
  EXPECT_EQ(cal.count(), 3u);
  EXPECT_NEAR(cal.coverage68(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(cal.coverage95(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(cal.meanNormalisedError(), (std::sqrt(2.0) + 2.0 + 3.0) / 3.0, 1e-9);
  EXPECT_NEAR(cal.medianNormalisedError(), 2.0, 1e-9);
  // Means of the chi distribution: sqrt(pi / 2) in 2D, 2 sqrt(2 / pi) in 3D.
  EXPECT_NEAR(cal.calibratedMeanNormalisedError(), std::sqrt(M_PI / 2.0), 1e-9);
  EXPECT_NEAR(MapCalibration(3).calibratedMeanNormalisedError(), 2.0 * std::sqrt(2.0 / M_PI), 1e-9);
}

TEST(MapCalibration, ThreeDimensionalUsesHeight) {
  const Eigen::Matrix3d c = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
  MapCalibration c2(2), c3(3);
  c2.add(Eigen::Vector3d(0, 0, 1), c);  // no x/y error: inside
  c3.add(Eigen::Vector3d(0, 0, 1), c);  // 1 m in z with 0.1 m sd: d^2 = 100, outside
  EXPECT_EQ(c2.coverage95(), 1.0);
  EXPECT_EQ(c3.coverage95(), 0.0);
}
