// FloorPipeline: the processing order of the node and the offline twin. Hand-checkable cases: the same
// inputs in a shuffled arrival order give exactly the stamp-order result; inputs later than the reorder
// delay are refused by kind; a jump back in time (a looped bag) resets and the second pass repeats the first.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "SyntheticFloorRun.h"
#include "rfid_floor_localizer/FloorPipeline.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

namespace {

FloorMap grid() {
  FloorGridDefinition g;
  g.rows = 4;
  g.columns = 12;
  g.pitch = 0.25;
  g.uid_prefix = "E004";
  return FloorMap::fromGrid(g);
}

std::vector<test::SyntheticSample> straightRun(const FloorMap& map) {
  test::SyntheticRunSpec spec;
  spec.waypoints = {Eigen::Vector2d(0.05, 0.5), Eigen::Vector2d(2.6, 0.5)};
  return test::syntheticRun(map, spec);
}

// Poses of every estimator by stamp, as the node publishes and the twin writes them.
struct Recorder {
  std::map<double, std::vector<PoseVector>> poses;
  int global_localizations = 0;
  void attach(FloorPipeline& p) {
    p.onStep([this, &p](double stamp, bool first) {
      global_localizations += first ? 1 : 0;
      std::vector<PoseVector> x;
      for (const auto& e : p.localizer().estimators()) x.push_back(e->pose());
      poses[stamp] = x;
    });
  }
};

FloorPipelineParams delay(double d) {
  FloorPipelineParams p;
  p.reorder_delay = d;
  return p;
}

}  // namespace

TEST(FloorPipeline, ShuffledArrivalGivesTheStampOrderResult) {
  const FloorMap map = grid();
  const auto run = straightRun(map);
  FloorPipeline sorted(map, DetectionArea::circle(0.1)), shuffled(map, DetectionArea::circle(0.1)),
      unbuffered(map, DetectionArea::circle(0.1), {}, delay(0.0));
  Recorder a, b, c;
  a.attach(sorted);
  b.attach(shuffled);
  c.attach(unbuffered);
  // Stamp order: a poll before the odometry of its stamp.
  for (const auto& s : run) {
    if (s.polled) sorted.addRead(s.stamp, s.uids);
    sorted.addOdometry(s.stamp, s.odom);
  }
  // Arrival order of a node under load: the odometry first, every other poll three odometry messages
  // (30 ms) late, all well inside the 100 ms reorder delay.
  std::vector<std::pair<std::size_t, const test::SyntheticSample*>> late_polls;
  int polls = 0;
  for (std::size_t i = 0; i < run.size(); ++i) {
    for (FloorPipeline* p : {&shuffled, &unbuffered}) p->addOdometry(run[i].stamp, run[i].odom);
    if (run[i].polled) {
      ++polls;
      if (polls % 2 == 0) {
        late_polls.emplace_back(i + 3, &run[i]);
      } else {
        for (FloorPipeline* p : {&shuffled, &unbuffered}) p->addRead(run[i].stamp, run[i].uids);
      }
    }
    while (!late_polls.empty() && late_polls.front().first == i) {
      for (FloorPipeline* p : {&shuffled, &unbuffered}) p->addRead(late_polls.front().second->stamp, late_polls.front().second->uids);
      late_polls.erase(late_polls.begin());
    }
  }
  for (const auto& [i, s] : late_polls) {
    for (FloorPipeline* p : {&shuffled, &unbuffered}) p->addRead(s->stamp, s->uids);
  }
  for (FloorPipeline* p : {&sorted, &shuffled, &unbuffered}) p->flush();

  ASSERT_EQ(a.global_localizations, 1);
  ASSERT_GT(a.poses.size(), 500u);
  ASSERT_EQ(b.poses.size(), a.poses.size());
  for (const auto& [stamp, x] : a.poses) {
    ASSERT_EQ(b.poses.count(stamp), 1u) << stamp;
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(b.poses[stamp][k], x[k]) << "estimator " << k << " at " << stamp;
  }
  // The only refusal: the first poll, at the stamp of the first odometry, has no earlier pose to go with.
  EXPECT_EQ(sorted.drops().total(), 1u) << sorted.drops().summary();
  EXPECT_EQ(sorted.drops().count("before_localization"), 1u);
  EXPECT_EQ(shuffled.drops().summary(), sorted.drops().summary());
  // Without the buffer every poll comes after the odometry of its stamp was processed: all refused.
  EXPECT_EQ(unbuffered.drops().count("from_past"), static_cast<std::uint64_t>(polls));
  EXPECT_EQ(c.poses.size(), 0u);  // no poll, no global localization
}

TEST(FloorPipeline, RefusesLateAndBadInputByKind) {
  const FloorMap map = grid();
  FloorPipeline p(map, DetectionArea::circle(0.1));
  std::vector<std::string> kinds;
  p.onDrop([&](const std::string& kind, const std::string&) { kinds.push_back(kind); });
  p.addRead(0.5, {});               // before any odometry: reported when the first odometry is processed
  p.addOdometry(1.0, PoseVector(0, 0, 0));
  p.addOdometry(1.2, PoseVector(0.01, 0, 0));  // horizon 1.1: 0.5 and 1.0 processed
  EXPECT_EQ(p.drops().count("before_localization"), 1u);
  p.addRead(0.95, {});                      // before the processed 1.0: late
  p.addCouplingError(1.0, 0.0);             // the coupling of 1.0 belongs before the odometry of 1.0: late
  p.addRead(1.05, {});                      // after 1.0: still in time
  EXPECT_EQ(p.drops().count("from_past"), 2u);
  EXPECT_EQ(p.queued(), 2u);                // the read of 1.05 and the odometry of 1.2
  p.addOdometry(0.0, PoseVector(0, 0, 0));
  p.addRead(std::numeric_limits<double>::quiet_NaN(), {});
  p.addCouplingError(-1.0, 0.0);
  EXPECT_EQ(p.drops().count("bad_stamp"), 3u);
  p.addOdometry(1.3, PoseVector(std::nan(""), 0, 0));
  p.addCouplingError(1.3, std::numeric_limits<double>::infinity());
  EXPECT_EQ(p.drops().count("nan"), 2u);
  p.addRead(1.3, {"FFFF"});
  p.addRead(1.3, {"E00400000000", "E00400000001"});
  p.addRead(1.3, {"E00400000000", "AAAA"});
  EXPECT_EQ(p.drops().count("unknown_uid"), 2u);
  EXPECT_EQ(p.drops().count("multi_tag_read"), 2u);
  p.addOdometry(1.5, PoseVector(5.0, 0, 0));     // processed at 1.6 and later: a 5 m jump
  p.addOdometry(1.7, PoseVector(5.01, 0, 0));
  EXPECT_EQ(p.drops().count("odometry_jump"), 1u);
  p.addOdometry(1.7, PoseVector(5.02, 0, 0));    // the same stamp again
  p.flush();
  EXPECT_EQ(p.drops().count("odometry_out_of_order"), 1u);
  EXPECT_EQ(p.drops().total(), kinds.size());
  EXPECT_EQ(p.timeJumps(), 0u);

  FloorPipelineParams small;
  small.max_queued = 5;
  FloorPipeline q(map, DetectionArea::circle(0.1), {}, small);
  for (int i = 0; i < 8; ++i) q.addRead(1.0 + 0.01 * i, {});  // no odometry comes to release them
  EXPECT_EQ(q.queued(), 5u);
  EXPECT_EQ(q.drops().count("queue_overflow"), 3u);
}

TEST(FloorPipeline, JumpBackInTimeResetsAndTheSecondPassRepeatsTheFirst) {
  const FloorMap map = grid();
  const auto run = straightRun(map);
  FloorPipeline p(map, DetectionArea::circle(0.1));
  Recorder first_pass, second_pass;
  Recorder* current = &first_pass;
  p.onStep([&](double stamp, bool first) {
    current->global_localizations += first ? 1 : 0;
    std::vector<PoseVector> x;
    for (const auto& e : p.localizer().estimators()) x.push_back(e->pose());
    current->poses[stamp] = x;
  });
  double from = 0.0, to = 0.0;
  p.onReset([&](double f, double t) {
    from = f;
    to = t;
    current = &second_pass;
  });
  for (int pass = 0; pass < 2; ++pass) {  // rosbag play --loop: the same stamps again
    for (const auto& s : run) {
      if (s.polled) p.addRead(s.stamp, s.uids);
      p.addOdometry(s.stamp, s.odom);
    }
  }
  p.flush();
  EXPECT_EQ(p.timeJumps(), 1u);
  EXPECT_DOUBLE_EQ(from, run.back().stamp);
  EXPECT_DOUBLE_EQ(to, run.front().stamp);
  EXPECT_EQ(first_pass.global_localizations, 1);
  EXPECT_EQ(second_pass.global_localizations, 1);
  // The first pass lost its last 100 ms (10 odometry steps waiting in the buffer at the jump; 11 when the
  // summed stamps round the 10th just past the horizon); otherwise both are the same.
  ASSERT_GT(first_pass.poses.size(), 500u);
  EXPECT_NEAR(static_cast<double>(second_pass.poses.size() - first_pass.poses.size()), 10.5, 0.5);
  for (const auto& [stamp, x] : first_pass.poses) {
    ASSERT_EQ(second_pass.poses.count(stamp), 1u) << stamp;
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(second_pass.poses[stamp][k], x[k]) << k << " at " << stamp;
  }
}

TEST(FloorPipeline, RefusesBadParameters) {
  const FloorMap map = grid();
  EXPECT_THROW(FloorPipeline(map, DetectionArea::circle(0.1), {}, delay(-0.1)), std::invalid_argument);
  EXPECT_THROW(FloorPipeline(map, DetectionArea::circle(0.1), {}, delay(std::nan(""))), std::invalid_argument);
  FloorPipelineParams p;
  p.time_jump_tolerance = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.max_queued = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}
