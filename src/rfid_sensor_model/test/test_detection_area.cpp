#include <gtest/gtest.h>

#include <cmath>

#include "rfid_sensor_model/DetectionArea.h"

using rfid_sensor_model::DetectionArea;

TEST(DetectionArea, CircleMomentsMatchClosedForm) {
  // Heß & Röhrig's KTS antenna: R = 100 mm. A uniform disc has mean 0 and covariance R^2/4 I.
  const double r = 0.1;
  const DetectionArea a = DetectionArea::circle(r);
  EXPECT_NEAR(a.mean().norm(), 0.0, 1e-9);
  EXPECT_NEAR(a.covariance()(0, 0), r * r / 4.0, 1e-6);
  EXPECT_NEAR(a.covariance()(1, 1), r * r / 4.0, 1e-6);
  EXPECT_NEAR(a.covariance()(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(a.area(), M_PI * r * r, 1e-5);
}

TEST(DetectionArea, OffsetSquareMoments) {
  // Square [1,3] x [0,1]: mean (2, 0.5), variances (2^2/12, 1/12).
  const DetectionArea a = DetectionArea::polygon({{1, 0}, {3, 0}, {3, 1}, {1, 1}});
  EXPECT_NEAR(a.mean().x(), 2.0, 1e-3);
  EXPECT_NEAR(a.mean().y(), 0.5, 1e-3);
  EXPECT_NEAR(a.covariance()(0, 0), 4.0 / 12.0, 2e-3);
  EXPECT_NEAR(a.covariance()(1, 1), 1.0 / 12.0, 2e-3);
  EXPECT_NEAR(a.area(), 2.0, 1e-2);
  EXPECT_TRUE(a.contains({2.0, 0.5}));
  EXPECT_FALSE(a.contains({0.5, 0.5}));
  EXPECT_NEAR(a.signedDistance({2.0, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(a.signedDistance({4.0, 0.5}), 1.0, 1e-12);
}

TEST(DetectionArea, CircleContainsExactlyInsideRadius) {
  const DetectionArea a = DetectionArea::circle(0.1);
  EXPECT_TRUE(a.contains({0.0999, 0.0}));
  EXPECT_FALSE(a.contains({0.1001, 0.0}));
  EXPECT_NEAR(a.signedDistance({0.0, 0.25}), 0.15, 1e-12);
}

TEST(DetectionArea, RejectsBadInput) {
  EXPECT_THROW(DetectionArea::circle(0.0), std::invalid_argument);
  EXPECT_THROW(DetectionArea::circle(NAN), std::invalid_argument);
  EXPECT_THROW(DetectionArea::polygon({{0, 0}, {1, 0}}), std::invalid_argument);
}
