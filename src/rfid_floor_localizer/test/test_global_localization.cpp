#include <gtest/gtest.h>

#include "rfid_floor_localizer/GlobalLocalization.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

namespace {

struct TwoTagScene {
  PoseVector map_from_odom = PoseVector(1.0, 2.0, 0.3);
  double heading = 0.5;  // true robot heading in the map
  FloorMeasurementParams params;
  // Odometry pose of the robot whose antenna is exactly over map point p.
  PoseVector odomWithAntennaAt(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d base = p - rotation2(heading) * params.antenna_offset.head<2>();
    return compose(inverse(map_from_odom), PoseVector(base.x(), base.y(), heading));
  }
};

}  // namespace

TEST(GlobalLocalization, TwoTagsGiveMapFromOdom) {
  TwoTagScene s;
  s.params.antenna_offset = PoseVector(0.1, 0.05, 0.0);
  const FloorMeasurementModel m(DetectionArea::circle(0.1), s.params);
  GlobalLocalization gl(m);
  const Eigen::Vector2d t1(2.0, 5.75), t2(2.5, 6.0);
  const Eigen::Vector2d along = (t2 - t1).normalized();
  // Three polls over the first tag, symmetric about it: their mean is the tag.
  EXPECT_FALSE(gl.addDetection("A1", t1, s.odomWithAntennaAt(t1 - 0.05 * along)));
  EXPECT_FALSE(gl.addDetection("A1", t1, s.odomWithAntennaAt(t1)));
  EXPECT_FALSE(gl.addDetection("A1", t1, s.odomWithAntennaAt(t1 + 0.05 * along)));
  gl.addNoTag();
  EXPECT_FALSE(gl.localized());
  // The second tag is detected on entering its area: π R / 4 before it on average.
  const double depth = M_PI / 4 * 0.1;
  const PoseVector o2 = s.odomWithAntennaAt(t2 - depth * along);
  EXPECT_TRUE(gl.addDetection("A2", t2, o2));
  ASSERT_TRUE(gl.localized());
  // (the area is integrated numerically: its radius is exact to ~1e-5)
  EXPECT_NEAR((gl.mapFromOdom() - s.map_from_odom).norm(), 0.0, 1e-4);
  const PoseVector truth = compose(s.map_from_odom, o2);
  EXPECT_NEAR((gl.pose() - truth).norm(), 0.0, 1e-4);
  EXPECT_NEAR(gl.baseline(), (t2 - t1).norm() - depth, 1e-9);
  // Position: Σ (R²/4) + placement²; heading: 2 σ² / baseline².
  const double var = m.areaCovariance()(0, 0) + 0.005 * 0.005;
  EXPECT_NEAR(gl.covariance()(0, 0), var, 1e-9);
  EXPECT_NEAR(gl.covariance()(2, 2), 2.0 * var / (t2 - t1).squaredNorm(), 1e-9);
  EXPECT_FALSE(gl.addDetection("A3", t2, o2));  // already localized
}

TEST(GlobalLocalization, ShortBaselineOrSameTagStartsOver) {
  TwoTagScene s;
  const FloorMeasurementModel m(DetectionArea::circle(0.1), s.params);
  GlobalLocalization gl(m);
  const Eigen::Vector2d t1(0.0, 0.0), t2(0.25, 0.0), t3(0.5, 0.0);
  gl.addDetection("A1", t1, s.odomWithAntennaAt(t1));
  gl.addNoTag();
  // The same tag after a gap: a new first run, not a second tag.
  EXPECT_FALSE(gl.addDetection("A1", t1, s.odomWithAntennaAt(t1 + Eigen::Vector2d(0.02, 0))));
  EXPECT_FALSE(gl.localized());
  // Odometry claims the robot barely moved: baseline 5 cm < 0.1 m, start over with A2 as the first tag.
  EXPECT_FALSE(gl.addDetection("A2", t2, s.odomWithAntennaAt(t1 + Eigen::Vector2d(0.05, 0))));
  EXPECT_FALSE(gl.localized());
  gl.addNoTag();
  EXPECT_TRUE(gl.addDetection("A3", t3, s.odomWithAntennaAt(t1 + Eigen::Vector2d(0.3, 0))));
  // A2 was "seen" at odom-antenna t1 + 0.05 and A3 at t1 + 0.3: rotation 0, shifted so A3 fits.
  EXPECT_NEAR(wrapAngle(gl.mapFromOdom().z() - s.map_from_odom.z()), 0.0, 1e-9);
  // The antenna is taken to be π R / 4 short of A3.
  EXPECT_NEAR(gl.pose().x(), 0.5 - M_PI / 4 * 0.1, 1e-5);
  EXPECT_NEAR(gl.pose().y(), 0.0, 1e-9);
}
