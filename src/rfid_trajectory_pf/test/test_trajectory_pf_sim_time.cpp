// The rfid_trajectory_pf node under use_sim_time, driven by this test's /clock: it must report on
// /diagnostics while the clock stands at 0, refuse messages stamped 0 or far in the future, and — when the
// clock and the stamps jump back as with `rosbag play --loop` — restart the filter instead of refusing
// every later message as out of order: a new path from the new stamps, and the jump on /diagnostics.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rfid_msgs/Inventory.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "SyntheticRun.h"
#include "TestOdometry.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

using namespace rfid_trajectory_pf;

namespace {
std::vector<nav_msgs::Path::ConstPtr> paths;
std::map<std::string, std::string> status;  // key → value of the node's latest "trajectory filter" status
int status_level = -1;
std::size_t diagnostics_messages = 0;

void onPath(const nav_msgs::Path::ConstPtr& msg) { paths.push_back(msg); }
void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  for (const auto& s : msg->status) {
    if (s.name.find("trajectory filter") == std::string::npos) continue;
    ++diagnostics_messages;
    status_level = s.level;
    status.clear();
    for (const auto& kv : s.values) status[kv.key] = kv.value;
  }
}

// Spins until `done` or `seconds` of wall time have passed.
bool waitFor(const std::function<bool()>& done, double seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!done() && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.02).sleep();
    ros::spinOnce();
  }
  return done();
}

long statusValue(const std::string& key) {
  const auto it = status.find(key);
  return it == status.end() ? -1 : std::stol(it->second);
}
}  // namespace

TEST(TrajectoryPfSimTime, StartsAtClockZeroAndRestartsAfterAJumpBack) {
  ros::NodeHandle nh;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 2000);
  auto inv_pub = nh.advertise<rfid_msgs::Inventory>("rfid/inventory", 2000);
  auto path_sub = nh.subscribe("rfid/trajectory", 100, onPath);
  auto diag_sub = nh.subscribe("/diagnostics", 100, onDiagnostics);
  const auto setClock = [&clock_pub](double t) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock_pub.publish(c);
  };
  ASSERT_TRUE(waitFor([&] {
    return odom_pub.getNumSubscribers() > 0 && inv_pub.getNumSubscribers() > 0 && clock_pub.getNumSubscribers() > 0;
  }, 20.0)) << "node did not subscribe";

  // Clock at 0 (sim time before any bag): the node is alive and reports, and a message stamped 0 is refused.
  setClock(0.0);
  odom_pub.publish(test::odometryMessage(0.0, Pose2{}));
  ASSERT_TRUE(waitFor([] { return statusValue("dropped_stamp_not_set") == 1; }, 10.0))
      << "no /diagnostics with the refused stamp-0 message while the clock is 0";
  EXPECT_EQ(statusValue("steps"), 0);

  const auto run = test::makeRectangleRun(1, 0.01);
  const std::size_t n = run.stamps.size();
  // The run with every stamp shifted by `offset` s.
  const auto play = [&](double offset, bool with_future_round) {
    setClock(run.stamps[0] - 0.5 + offset);
    odom_pub.publish(test::odometryMessage(run.stamps[0] - 0.5 + offset, run.odometry[0]));
    for (std::size_t s = 0; s < n; ++s) {
      setClock(run.stamps[s] + offset);
      odom_pub.publish(test::odometryMessage(run.stamps[s] + offset, run.odometry[s]));
      auto round = run.rounds[s];
      round.stamp += offset;
      for (auto& read : round.reads) read.stamp = round.stamp;
      inv_pub.publish(rfid_sensor_model::toInventoryMsg(round));
      if (with_future_round && s == 10) {
        auto future = run.rounds[s];
        future.stamp += 1e4;  // beyond future_tolerance (1000 s): refused
        inv_pub.publish(rfid_sensor_model::toInventoryMsg(future));
      }
      ros::WallDuration(0.002).sleep();
    }
    setClock(run.stamps.back() + 0.5 + offset);
    odom_pub.publish(test::odometryMessage(run.stamps.back() + 0.5 + offset, run.odometry.back()));
  };
  // One pose per round plus the start pose; paths[i] the latest.
  const auto fullPath = [n] { return !paths.empty() && paths.back()->poses.size() == n + 1; };

  play(0.0, true);
  ASSERT_TRUE(waitFor(fullPath, 30.0)) << "first run: no complete path";
  const double first_end = paths.back()->poses.back().header.stamp.toSec();
  EXPECT_NEAR(first_end, run.stamps.back(), 1e-6);
  ASSERT_TRUE(waitFor([] { return statusValue("dropped_stamp_future") == 1; }, 10.0));
  EXPECT_EQ(statusValue("time_jumps"), 0);
  const std::size_t paths_before_jump = paths.size();

  // Jump back (rosbag play --loop): the clock first, then the run again with stamps 50 s earlier than the
  // first time, i.e. 139 s before the newest stamp the filter has seen.
  const double offset = -50.0;
  setClock(run.stamps[0] - 1.0 + offset);
  ros::WallDuration(0.5).sleep();  // the node's clock watch (0.2 s wall timer) sees the jump before any message
  play(offset, false);
  ASSERT_TRUE(waitFor([&] { return paths.size() > paths_before_jump && fullPath(); }, 30.0))
      << "no complete new path after the jump back";
  // Every path published after the jump is the new trajectory only (nothing of the old one in it).
  for (std::size_t i = paths_before_jump; i < paths.size(); ++i) {
    if (paths[i]->poses.empty()) continue;  // the restart's empty path, if it was not overtaken
    EXPECT_NEAR(paths[i]->poses.front().header.stamp.toSec(), run.stamps[0] - 0.5 + offset, 1e-6);
    EXPECT_LE(paths[i]->poses.back().header.stamp.toSec(), first_end + offset + 1e-6);
  }
  EXPECT_NEAR(paths.back()->poses.back().header.stamp.toSec(), first_end + offset, 1e-6);
  ASSERT_TRUE(waitFor([] { return statusValue("time_jumps") == 1; }, 10.0)) << "jump not on /diagnostics";
  EXPECT_EQ(status_level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_EQ(statusValue("steps"), static_cast<long>(2 * n));
  EXPECT_EQ(statusValue("steps_since_restart"), static_cast<long>(n));
  EXPECT_EQ(statusValue("dropped_inventory_out_of_order"), 0);  // nothing of the replay was refused
  EXPECT_EQ(statusValue("dropped_odometry_out_of_order"), 0);
  RecordProperty("diagnostics_messages", std::to_string(diagnostics_messages));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trajectory_pf_sim_time");
  return RUN_ALL_TESTS();
}
