// rostest: the node on a recorded run of the simulator's Heß scenario. Every estimator's pose must stay
// close to the truth of the bag, the particles, markers and tf must appear, and bad reads injected by the
// test (an unknown UID, two tags in one read) must be counted in the diagnostics without harm.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <map>

namespace {

struct Collected {
  std::map<double, geometry_msgs::Pose> truth;  // by stamp
  std::map<std::string, std::vector<double>> errors;
  std::size_t particles = 0, marker_points = 0;
  std::map<std::string, std::string> diagnostics;
  ros::Time last_odom;
};

std::string diag(const Collected& c, const std::string& key) {
  auto it = c.diagnostics.find(key);
  return it == c.diagnostics.end() ? "" : it->second;
}

}  // namespace

TEST(FloorLocalizerNode, TracksTheTruthAndCountsBadInput) {
  ros::NodeHandle nh;
  Collected c;
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>("ground_truth/odom", 1000, [&](const nav_msgs::OdometryConstPtr& m) {
    c.truth[m->header.stamp.toSec()] = m->pose.pose;
  });
  auto odom_sub = nh.subscribe<nav_msgs::Odometry>("odom", 10, [&](const nav_msgs::OdometryConstPtr& m) {
    c.last_odom = m->header.stamp;
  });
  std::vector<ros::Subscriber> pose_subs;
  for (const std::string name : {"mcpf", "qekf", "qefir"}) {
    pose_subs.push_back(nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "rfid_floor/" + name + "/pose", 1000, [&c, name](const geometry_msgs::PoseWithCovarianceStampedConstPtr& m) {
          EXPECT_EQ(m->header.frame_id, "map");
          EXPECT_GT(m->pose.covariance[0], 0.0);
          auto it = c.truth.find(m->header.stamp.toSec());
          if (it == c.truth.end()) return;
          c.errors[name].push_back(std::hypot(m->pose.pose.position.x - it->second.position.x,
                                              m->pose.pose.position.y - it->second.position.y));
        }));
  }
  auto particles_sub = nh.subscribe<geometry_msgs::PoseArray>("rfid_floor/mcpf/particles", 5,
      [&](const geometry_msgs::PoseArrayConstPtr& m) { c.particles = m->poses.size(); });
  auto markers_sub = nh.subscribe<visualization_msgs::MarkerArray>("rfid_floor/floor_tags", 1,
      [&](const visualization_msgs::MarkerArrayConstPtr& m) {
        if (!m->markers.empty()) c.marker_points = m->markers[0].points.size();
      });
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArrayConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("floor localizer") == std::string::npos) continue;
          for (const auto& kv : s.values) c.diagnostics[kv.key] = kv.value;
        }
      });
  ros::Publisher reads_pub = nh.advertise<rfid_msgs::Inventory>("rfid/floor_reads", 10);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);

  bool injected = false, tf_seen = false;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(45.0);
  std::size_t last_count = 0;
  ros::WallTime last_growth = ros::WallTime::now();
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
    const std::size_t n = c.errors["qefir"].size();
    if (n != last_count) {
      last_count = n;
      last_growth = ros::WallTime::now();
    }
    if (!injected && n > 100) {
      // Bad input in the middle of the run, stamped like the live data.
      rfid_msgs::Inventory bad;
      bad.header.stamp = c.last_odom;
      bad.header.frame_id = "base_link";
      bad.reader = "kts_srr1356";
      bad.antennas = {"rfid_antenna_floor"};
      rfid_msgs::TagRead r;
      r.antenna = "rfid_antenna_floor";
      r.rssi = r.phase = std::numeric_limits<float>::quiet_NaN();
      r.epc = "DEADBEEF";
      bad.reads = {r};
      reads_pub.publish(bad);
      r.epc = "E004015000000001";
      rfid_msgs::TagRead r2 = r;
      r2.epc = "E004015000000002";
      bad.reads = {r, r2};
      reads_pub.publish(bad);
      injected = true;
    }
    if (!tf_seen && tf.canTransform("map", "odom", ros::Time(0))) tf_seen = true;
    // The bag is over once no pose arrived for 3 s.
    if (n > 500 && (ros::WallTime::now() - last_growth).toSec() > 3.0 && !diag(c, "dropped_multi_tag_read").empty()) break;
  }
  ASSERT_TRUE(injected) << "the node published fewer than 100 QEFIR poses";
  for (const std::string name : {"mcpf", "qekf", "qefir"}) {
    std::vector<double> e = c.errors[name];
    ASSERT_GT(e.size(), 500u) << name;
    std::sort(e.begin(), e.end());
    const double median = e[e.size() / 2], p95 = e[e.size() * 95 / 100];
    std::cout << name << ": " << e.size() << " poses, median error " << median << " m, p95 " << p95 << " m\n";
    // Within the detection radius R = 0.1 m most of the time (the quantization of the measurement; the QEKF
    // needs most of these 16 s to correct the 5° heading of the global localization), never a pitch off.
    EXPECT_LT(median, 0.1) << name;
    EXPECT_LT(p95, 0.25) << name;
  }
  EXPECT_TRUE(tf_seen);
  EXPECT_EQ(c.particles, 1000u);
  EXPECT_EQ(c.marker_points, 1000u);
  EXPECT_EQ(diag(c, "dropped_unknown_uid"), "1");
  EXPECT_EQ(diag(c, "dropped_multi_tag_read"), "1");
  EXPECT_EQ(diag(c, "dropped_odometry_jump"), "0");
  EXPECT_EQ(diag(c, "dropped_from_past"), "0");
  EXPECT_NE(diag(c, "reads_for_global_localization"), "0");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_floor_localizer_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
