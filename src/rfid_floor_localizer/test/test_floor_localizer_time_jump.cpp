// rostest: time as rosbag play --loop and use_sim_time make it. The test owns /clock: it holds the clock at
// 0 (sensors stamp 0 then) for 2 s, drives a straight run over the NaviFloor at clock 100 + t, then jumps the
// clock and the stamps back to 50 + t and drives the same run again. The node must stay alive at clock 0
// (diagnostics keep coming, the zero stamps are counted), publish poses in both passes, report the jump on
// /diagnostics, and after the jump start afresh: its second pass repeats the first.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include "SyntheticFloorRun.h"
#include "rfid_floor_localizer/FloorMap.h"

using namespace rfid_floor_localizer;

namespace {

struct Seen {
  std::map<std::string, std::map<double, Eigen::Vector2d>> poses;  // estimator -> stamp -> position
  std::map<std::string, std::string> diagnostics;
  int diagnostics_messages = 0;
};

std::string value(const Seen& s, const std::string& key) {
  const auto it = s.diagnostics.find(key);
  return it == s.diagnostics.end() ? "" : it->second;
}

}  // namespace

TEST(FloorLocalizerTimeJump, ClockZeroThenJumpBackResetsAndKeepsPublishing) {
  ros::NodeHandle nh;
  Seen seen;
  std::vector<ros::Subscriber> subs;
  for (const std::string name : {"mcpf", "qekf", "qefir"}) {
    subs.push_back(nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "rfid_floor/" + name + "/pose", 2000, [&seen, name](const geometry_msgs::PoseWithCovarianceStampedConstPtr& m) {
          seen.poses[name][m->header.stamp.toSec()] = Eigen::Vector2d(m->pose.pose.position.x, m->pose.pose.position.y);
        }));
  }
  subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArrayConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("floor localizer") == std::string::npos) continue;
          ++seen.diagnostics_messages;
          for (const auto& kv : s.values) seen.diagnostics[kv.key] = kv.value;
        }
      }));
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 100);
  ros::Publisher reads_pub = nh.advertise<rfid_msgs::Inventory>("rfid/floor_reads", 100);
  tf2_ros::StaticTransformBroadcaster static_tf;
  geometry_msgs::TransformStamped antenna;
  antenna.header.frame_id = "base_link";
  antenna.child_frame_id = "rfid_antenna_floor";
  antenna.transform.rotation.w = 1.0;  // at the robot centre
  static_tf.sendTransform(antenna);

  auto spin = [](double wall_seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.002).sleep();
    }
  };
  auto publishClock = [&](double t) {
    rosgraph_msgs::Clock c;
    c.clock.fromSec(t);
    clock_pub.publish(c);
  };
  auto publishSample = [&](double stamp, const PoseVector& odom, bool polled, const std::vector<std::string>& uids) {
    ros::Time t;
    t.fromSec(stamp);
    if (polled) {
      rfid_msgs::Inventory inv;
      inv.header.stamp = t;
      inv.header.frame_id = "base_link";
      inv.reader = "kts_srr1356";
      inv.antennas = {"rfid_antenna_floor"};
      for (const auto& uid : uids) {
        rfid_msgs::TagRead r;
        r.epc = uid;
        r.antenna = "rfid_antenna_floor";
        r.rssi = r.phase = std::numeric_limits<float>::quiet_NaN();
        inv.reads.push_back(r);
      }
      reads_pub.publish(inv);
    }
    nav_msgs::Odometry o;
    o.header.stamp = t;
    o.header.frame_id = "odom";
    o.child_frame_id = "base_link";
    o.pose.pose.position.x = odom.x();
    o.pose.pose.position.y = odom.y();
    o.pose.pose.orientation.z = std::sin(0.5 * odom.z());
    o.pose.pose.orientation.w = std::cos(0.5 * odom.z());
    odom_pub.publish(o);
  };

  // Wait for the node's subscriptions (wall time: the clock is still 0).
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && (odom_pub.getNumSubscribers() == 0 || reads_pub.getNumSubscribers() == 0 ||
                       clock_pub.getNumSubscribers() == 0) && ros::WallTime::now() < connect_deadline) {
    spin(0.05);
  }
  ASSERT_GT(odom_pub.getNumSubscribers(), 0u) << "the node never subscribed to /odom";
  spin(1.0);  // for the static antenna transform to reach the node

  // Phase A: clock 0; drivers stamp what ros::Time::now() says, i.e. 0.
  publishClock(0.0);
  for (int i = 0; i < 20; ++i) {
    publishSample(0.0, PoseVector(0, 0, 0), i % 4 == 0, {});
    spin(0.1);
  }
  spin(1.5);  // at least one diagnostics period (wall timer) at clock 0
  EXPECT_GT(seen.diagnostics_messages, 0) << "no /diagnostics while the clock is 0";
  // Refused as stamped 0, or (if the antenna transform had not arrived yet) before the localizer existed.
  EXPECT_GT(std::atoi(value(seen, "dropped_bad_stamp").c_str()), 0);
  EXPECT_EQ(std::atoi(value(seen, "dropped_bad_stamp").c_str()) +
                std::atoi(value(seen, "dropped_before_localization").c_str()), 20);
  EXPECT_EQ(value(seen, "localized"), "False");

  // Phases B and C: the same straight run along tag row 2, first at clock 100 + t, then at 50 + t.
  const FloorMap map = FloorMap::loadYaml(NAVIFLOOR_GRID_FILE);
  test::SyntheticRunSpec spec;
  spec.waypoints = {Eigen::Vector2d(0.2, 0.625), Eigen::Vector2d(2.6, 0.625)};
  spec.odom_scale = 1.0;
  spec.odom_heading_drift = 0.0;
  const auto run = test::syntheticRun(map, spec);
  for (const double offset : {100.0, 50.0}) {
    for (const auto& s : run) {
      publishClock(offset + s.stamp);
      publishSample(offset + s.stamp, s.odom, s.polled, s.uids);
      spin(0.01);  // real time
    }
    spin(2.0);
  }
  spin(1.5);  // one more diagnostics period

  EXPECT_EQ(value(seen, "time_jumps"), "1");
  EXPECT_NE(value(seen, "last_time_jump").find("-> 50.01"), std::string::npos) << value(seen, "last_time_jump");
  EXPECT_EQ(value(seen, "localized"), "True");
  const bool in_order = value(seen, "dropped_from_past") == "0" && value(seen, "dropped_from_future") == "0";
  for (const std::string name : {"mcpf", "qekf", "qefir"}) {
    std::map<double, Eigen::Vector2d> first, second;
    for (const auto& [t, p] : seen.poses[name]) (t >= 100.0 ? first : second)[t] = p;
    std::cout << name << ": " << first.size() << " poses before the jump, " << second.size() << " after\n";
    EXPECT_GT(first.size(), 300u) << name;
    EXPECT_GT(second.size(), 300u) << name << ": no poses after the jump back";
    if (!in_order || name == "mcpf") continue;
    // Reset, so the second pass starts from the same state and repeats the first (only the stamps' rounding
    // differs). Without the reset it would carry the first pass's end state into the second.
    double worst = 0.0;
    std::size_t compared = 0;
    for (const auto& [t, p] : second) {
      const auto it = first.lower_bound(t + 50.0 - 1e-6);
      if (it == first.end() || std::abs(it->first - (t + 50.0)) > 1e-6) continue;
      worst = std::max(worst, (it->second - p).norm());
      ++compared;
    }
    EXPECT_GT(compared, 300u) << name;
    EXPECT_LT(worst, 1e-6) << name << ": the second pass differs from the first by up to " << worst << " m";
  }
  if (!in_order) std::cout << "inputs arrived out of order beyond the reorder delay: pass comparison skipped\n";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_floor_localizer_time_jump");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
