#include <gtest/gtest.h>

#include <algorithm>

#include "SyntheticFloorRun.h"
#include "rfid_floor_localizer/FloorLocalizer.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

namespace {

FloorMap grid(int rows, int cols) {
  FloorGridDefinition g;
  g.rows = rows;
  g.columns = cols;
  g.pitch = 0.25;
  g.uid_prefix = "E004";
  return FloorMap::fromGrid(g);
}

}  // namespace

TEST(FloorLocalizer, CountsBadInputAndNeverStepsBeforeLocalization) {
  const FloorMap map = grid(4, 4);
  FloorLocalizer loc(map, DetectionArea::circle(0.1));
  loc.addRead(0.0, {"E00400000000"});  // before any odometry: counted, then dropped
  EXPECT_FALSE(loc.addOdometry(0.01, PoseVector(0, 0, 0)));
  loc.addRead(0.015, {"FFFF"});
  loc.addRead(0.016, {"E00400000000", "E00400000001"});
  EXPECT_FALSE(loc.addOdometry(0.02, PoseVector(0.01, 0, 0)));
  EXPECT_FALSE(loc.addOdometry(0.02, PoseVector(0.02, 0, 0)));    // same stamp
  EXPECT_FALSE(loc.addOdometry(0.03, PoseVector(3.0, 0, 0)));     // 3 m in 10 ms
  loc.addRead(0.035, {"E00400000000"});
  EXPECT_FALSE(loc.addOdometry(0.04, PoseVector(3.01, 0, 0)));
  const FloorLocalizerCounters& c = loc.counters();
  EXPECT_EQ(c.reads, 4u);
  EXPECT_EQ(c.unknown_uids, 1u);
  EXPECT_EQ(c.multi_tag_reads, 1u);
  EXPECT_EQ(c.tag_reads, 2u);
  EXPECT_EQ(c.odometry_out_of_order, 1u);
  EXPECT_EQ(c.odometry_jumps, 1u);
  EXPECT_EQ(c.reads_before_localization, 1u);
  EXPECT_EQ(c.steps, 0u);
  EXPECT_FALSE(loc.localized());
  // A poll stamped far in the future waits at the back and does not hold up the polls after it.
  FloorLocalizer fresh(map, DetectionArea::circle(0.1));
  fresh.addOdometry(1.0, PoseVector(0, 0, 0));
  fresh.addRead(1e9, {});
  fresh.addRead(1.005, {"E00400000000"});
  fresh.addOdometry(1.01, PoseVector(0.001, 0, 0));
  fresh.addRead(1.015, {"E00400000001"});
  fresh.addOdometry(1.02, PoseVector(0.25, 0, 0));
  EXPECT_EQ(fresh.counters().reads_before_localization, 2u);
  EXPECT_TRUE(fresh.localized());
  FloorLocalizerParams bad;
  bad.estimators = {"qekf", "ukf"};
  EXPECT_THROW(FloorLocalizer(map, DetectionArea::circle(0.1), bad), std::invalid_argument);
}

// A square path 5° transverse to the grid, clockwise, driven with an odometry that over-reports distance
// by 2 % and drifts 0.02 rad/m: after the first loop every estimator must be far better than odometry.
TEST(FloorLocalizer, AllThreeEstimatorsBeatOdometryOnASquare) {
  const FloorMap map = grid(16, 16);  // 3.75 m × 3.75 m
  test::SyntheticRunSpec spec;
  const double a = 5.0 * M_PI / 180.0;
  const Eigen::Vector2d o(0.6, 0.6);
  const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
  spec.waypoints = {o, o + 2.5 * ey, o + 2.5 * ey + 2.5 * ex, o + 2.5 * ex, o, o + 2.5 * ey};
  spec.heading = a;
  const auto run = test::syntheticRun(map, spec);

  FloorLocalizerParams params;
  params.qefir.horizon = 200;
  // The default α (per odometry sample, Eq. 5) spreads 0.3 · 3 mm · √333 ≈ 1.6 cm per metre at 100 Hz and
  // 3 mm per step, the size of this odometry's 2 % scale error.
  FloorLocalizer loc(map, DetectionArea::circle(0.1), params);
  std::vector<std::vector<double>> errors(3);
  std::vector<double> odom_errors;
  PoseVector odom_map_from_odom = PoseVector::Zero();
  bool anchored = false;
  for (const auto& s : run) {
    if (s.polled) loc.addRead(s.stamp, s.uids);
    if (!loc.addOdometry(s.stamp, s.odom) || !loc.localized()) continue;
    if (!anchored) {
      // Odometry alone, anchored at the true pose where the estimators start.
      odom_map_from_odom = compose(s.truth, inverse(s.odom));
      anchored = true;
    }
    odom_errors.push_back((compose(odom_map_from_odom, s.odom).head<2>() - s.truth.head<2>()).norm());
    for (std::size_t e = 0; e < 3; ++e) {
      errors[e].push_back((loc.estimators()[e]->pose().head<2>() - s.truth.head<2>()).norm());
    }
  }
  ASSERT_TRUE(loc.localized());
  ASSERT_GT(loc.counters().steps, 3000u);
  auto median_of_second_half = [](std::vector<double> v) {
    v.erase(v.begin(), v.begin() + static_cast<long>(v.size() / 2));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double odom = median_of_second_half(odom_errors);
  EXPECT_GT(odom, 0.15);
  for (std::size_t e = 0; e < 3; ++e) {
    const double m = median_of_second_half(errors[e]);
    EXPECT_LT(m, 0.08) << loc.estimators()[e]->name() << " (odometry " << odom << ")";
    std::cout << loc.estimators()[e]->name() << " median error (2nd half) " << m << " m, odometry " << odom << " m\n";
  }
  EXPECT_EQ(loc.counters().multi_tag_reads, 0u);
  EXPECT_EQ(loc.counters().global_localizations, 1u);
}
