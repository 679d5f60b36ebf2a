// Drives the rfid_trajectory_pf node with a generated run and checks the path it publishes: one pose per
// valid inventory, in the map frame, in time order, and a better fit to the truth than the odometry —
// although the stream carries an out-of-order round, an empty round, a round with a read from an antenna it
// did not query (refused whole) and a 20 m odometry jump. A second test checks that the heading cue finds
// the antennas' mounts in tf.
#include <gtest/gtest.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rfid_msgs/Inventory.h>

#include <cmath>

#include "SyntheticRun.h"
#include "TestOdometry.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_trajectory_pf/TrajectoryAlignment.h"

using namespace rfid_trajectory_pf;
using rfid_core::Pose2;

namespace {
nav_msgs::Path::ConstPtr latest;
void onPath(const nav_msgs::Path::ConstPtr& msg) { latest = msg; }

double residual(const std::vector<Eigen::Vector2d>& est, const std::vector<Pose2>& truth) {
  std::vector<Eigen::Vector2d> ref;
  for (const auto& p : truth) ref.emplace_back(p.x, p.y);
  return TrajectoryAlignment::align(est, ref).mean_error;
}
}  // namespace

TEST(TrajectoryPfNode, PublishesCorrectedPathDespiteBadInput) {
  ros::NodeHandle nh;
  auto odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 2000);
  auto inv_pub = nh.advertise<rfid_msgs::Inventory>("rfid/inventory", 2000);
  auto sub = nh.subscribe("rfid/trajectory", 10, onPath);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((odom_pub.getNumSubscribers() == 0 || inv_pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_GT(odom_pub.getNumSubscribers(), 0u) << "node did not subscribe";

  const auto run = test::makeRectangleRun(2, 0.01);
  const std::size_t n = run.stamps.size();
  odom_pub.publish(test::odometryMessage(run.stamps[0] - 0.5, run.odometry[0]));
  std::size_t valid_rounds = 0;
  for (std::size_t s = 0; s < n; ++s) {
    Pose2 odo = run.odometry[s];
    if (s >= n / 2 + 10) odo.x += 20.0;  // odometry jump mid-edge: bridged, must add no motion
    odom_pub.publish(test::odometryMessage(run.stamps[s], odo));
    auto round = run.rounds[s];
    if (s == 100) round.reads.clear();  // empty round: a prediction-only step
    inv_pub.publish(rfid_sensor_model::toInventoryMsg(round));
    ++valid_rounds;
    if (s == 150 && s + 1 < n && !round.reads.empty()) {
      // A round that contradicts itself (a read from an antenna it did not query), stamped between two valid
      // rounds: refused whole (rfid_sensor_model's intake policy), so it adds no pose; kept, it would add one.
      auto malformed = round;
      malformed.stamp = 0.5 * (run.stamps[s] + run.stamps[s + 1]);
      for (auto& r : malformed.reads) r.stamp = malformed.stamp;
      auto ghost = malformed.reads.front();
      ghost.antenna = "rfid_antenna_unknown";
      malformed.reads.push_back(ghost);
      inv_pub.publish(rfid_sensor_model::toInventoryMsg(malformed));
    }
    if (s == 200) {
      auto stale = run.rounds[150];  // out of order: dropped
      inv_pub.publish(rfid_sensor_model::toInventoryMsg(stale));
    }
    ros::WallDuration(0.002).sleep();
  }
  // Odometry past the last round, so that it is covered and processed.
  Pose2 last = run.odometry.back();
  last.x += 20.0;
  odom_pub.publish(test::odometryMessage(run.stamps.back() + 0.5, last));

  const std::size_t expected = valid_rounds + 1;  // + the start pose at the first odometry message
  while ((!latest || latest->poses.size() < expected) && ros::WallTime::now() < deadline + ros::WallDuration(20)) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_TRUE(latest);
  ASSERT_EQ(latest->poses.size(), expected);
  EXPECT_EQ(latest->header.frame_id, "map");
  std::vector<Eigen::Vector2d> est, odo;
  for (std::size_t i = 1; i < latest->poses.size(); ++i) {
    EXPECT_GT(latest->poses[i].header.stamp, latest->poses[i - 1].header.stamp);
    EXPECT_NEAR(latest->poses[i].header.stamp.toSec(), run.stamps[i - 1], 1e-6);
    est.emplace_back(latest->poses[i].pose.position.x, latest->poses[i].pose.position.y);
    odo.emplace_back(run.odometry[i - 1].x, run.odometry[i - 1].y);
  }
  const double odometry_error = residual(odo, run.truth);
  const double path_error = residual(est, run.truth);
  RecordProperty("odometry_residual_m", std::to_string(odometry_error));
  RecordProperty("path_residual_m", std::to_string(path_error));
  EXPECT_GT(odometry_error, 1.0);
  EXPECT_LT(path_error, 0.5 * odometry_error);  // the jump was absorbed, the loops closed
}

// heading_cue (on by default): the node looks up every queried antenna in tf (base frame = the odometry's
// child frame) and reports on /diagnostics how many relative headings the mounts give. The launch file
// publishes ant0 at +45° and ant1 at −45° (Vorst's layout): one pair, turns ±90°.
TEST(TrajectoryPfNode, HeadingCueTakesTheAntennaMountsFromTf) {
  ros::NodeHandle nh;
  std::string turns;
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArrayConstPtr& m) {
        for (const auto& status : m->status)
          for (const auto& kv : status.values)
            if (kv.key == "heading_cue_turns") turns = kv.value;
      });
  auto odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 10);
  auto inv_pub = nh.advertise<rfid_msgs::Inventory>("rfid/inventory", 10);
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((odom_pub.getNumSubscribers() == 0 || inv_pub.getNumSubscribers() == 0 || turns.empty()) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_FALSE(turns.empty()) << "no heading_cue_turns on /diagnostics";
  // Stamps after anything the other test sent; the round queries both antennas, reads on each.
  const double t0 = 10000.0;
  odom_pub.publish(test::odometryMessage(t0, Pose2{}));
  rfid_sensor_model::InventoryRound round;
  round.stamp = t0 + 0.5;
  round.antennas = {"ant0", "ant1"};
  for (const char* antenna : {"ant0", "ant1"}) {
    rfid_sensor_model::TagReadData read;
    read.epc = "E200000000000001";
    read.antenna = antenna;
    read.stamp = round.stamp;
    round.reads.push_back(read);
  }
  deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (turns != "2" && ros::WallTime::now() < deadline) {
    round.stamp += 0.5;
    for (auto& r : round.reads) r.stamp = round.stamp;
    odom_pub.publish(test::odometryMessage(round.stamp + 0.1, Pose2{}));
    inv_pub.publish(rfid_sensor_model::toInventoryMsg(round));
    ros::WallDuration(0.2).sleep();
    ros::spinOnce();
  }
  EXPECT_EQ(turns, "2");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trajectory_pf_node");
  return RUN_ALL_TESTS();
}
