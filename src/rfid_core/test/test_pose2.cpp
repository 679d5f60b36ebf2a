#include <gtest/gtest.h>

#include <cmath>

#include "rfid_core/Pose2.h"

using rfid_core::Pose2;

TEST(Pose2, WrapAngleIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(rfid_core::wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(rfid_core::wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(rfid_core::wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-15);
  EXPECT_NEAR(rfid_core::wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-15);
  // In range: returned unchanged to the bit (remainder is exact).
  EXPECT_EQ(rfid_core::wrapAngle(0.3), 0.3);
  EXPECT_EQ(rfid_core::wrapAngle(-3.1), -3.1);
}

TEST(Pose2, ComposeByHand) {
  // A robot at (1, 2) facing +y; a step 1 m forward and 0.5 m to the left ends at (0.5, 3), facing -x.
  const Pose2 a{1.0, 2.0, M_PI / 2.0};
  const Pose2 c = rfid_core::compose(a, Pose2{1.0, 0.5, M_PI / 2.0});
  EXPECT_NEAR(c.x, 0.5, 1e-15);
  EXPECT_NEAR(c.y, 3.0, 1e-15);
  EXPECT_NEAR(c.theta, M_PI, 1e-15);
}

TEST(Pose2, InverseAndBetweenUndoCompose) {
  const Pose2 a{1.0, -2.0, 2.5}, b{0.3, 0.7, -1.0};
  const Pose2 id = rfid_core::compose(a, rfid_core::inverse(a));
  EXPECT_NEAR(id.x, 0.0, 1e-15);
  EXPECT_NEAR(id.y, 0.0, 1e-15);
  EXPECT_NEAR(id.theta, 0.0, 1e-15);
  const Pose2 d = rfid_core::between(a, rfid_core::compose(a, b));
  EXPECT_NEAR(d.x, b.x, 1e-15);
  EXPECT_NEAR(d.y, b.y, 1e-15);
  EXPECT_NEAR(d.theta, b.theta, 1e-15);
  EXPECT_DOUBLE_EQ(rfid_core::distance(Pose2{0, 0, 1}, Pose2{3, 4, -1}), 5.0);
}

TEST(Pose2, VectorFormIsThePoseForm) {
  const Pose2 a{1.0, -2.0, 2.5}, b{0.3, 0.7, 1.0};
  const Eigen::Vector3d v = rfid_core::compose(a.vector(), b.vector());
  const Pose2 p = rfid_core::compose(a, b);
  EXPECT_EQ(v.x(), p.x);
  EXPECT_EQ(v.y(), p.y);
  EXPECT_EQ(v.z(), p.theta);  // 3.5 rad wrapped to 3.5 - 2π
  EXPECT_NEAR(p.theta, 3.5 - 2.0 * M_PI, 1e-15);
  const Eigen::Isometry3d t = a.isometry();
  const Eigen::Vector3d moved = t * Eigen::Vector3d(b.x, b.y, 0.0);
  EXPECT_NEAR(moved.x(), p.x, 1e-15);
  EXPECT_NEAR(moved.y(), p.y, 1e-15);
}
