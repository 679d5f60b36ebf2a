// rostest: sim_robot + a reader node run live; an inventory with reads arrives on ~topic, odometry and
// ground truth flow, and (UHF) the AMCL stand-in publishes.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>

#include <cmath>
#include <string>
#include <vector>

namespace {
std::string g_topic;
std::vector<std::string> g_antennas;
bool g_expect_amcl = false;
bool g_expect_rssi = false;
}  // namespace

TEST(SimNodes, InventoryWithReadsArrives) {
  ros::NodeHandle nh;
  rfid_msgs::Inventory with_reads;
  int inventories = 0, odom = 0, truth = 0, amcl = 0;
  double last_stamp = 0.0;
  bool stamps_increase = true;
  auto inv_sub = nh.subscribe<rfid_msgs::Inventory>(g_topic, 50, [&](const rfid_msgs::Inventory::ConstPtr& m) {
    ++inventories;
    stamps_increase = stamps_increase && m->header.stamp.toSec() >= last_stamp;
    last_stamp = m->header.stamp.toSec();
    if (!m->reads.empty() && with_reads.reads.empty()) with_reads = *m;
  });
  auto odom_sub = nh.subscribe<nav_msgs::Odometry>("/odom", 50, [&](const nav_msgs::Odometry::ConstPtr& m) {
    odom += m->header.frame_id == "odom" && m->child_frame_id == "base_link";
  });
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>("/ground_truth/odom", 50, [&](const nav_msgs::Odometry::ConstPtr& m) {
    truth += m->header.frame_id == "map";
  });
  auto amcl_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/amcl_pose", 10, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        amcl += m->header.frame_id == "map" && m->pose.covariance[0] > 0.0;
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         (with_reads.reads.empty() || inventories < 3 || (g_expect_amcl && amcl == 0))) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_FALSE(with_reads.reads.empty()) << "no inventory with reads on " << g_topic << " (" << inventories << " inventories)";
  EXPECT_TRUE(stamps_increase);
  EXPECT_EQ(with_reads.header.frame_id, "base_link");
  EXPECT_EQ(with_reads.antennas, g_antennas);
  for (const auto& r : with_reads.reads) {
    EXPECT_FALSE(r.epc.empty());
    EXPECT_NE(std::find(g_antennas.begin(), g_antennas.end(), r.antenna), g_antennas.end());
    if (g_expect_rssi) {
      EXPECT_GE(r.rssi, -80.0f);
      EXPECT_LE(r.rssi, -35.0f);
    } else {
      EXPECT_TRUE(std::isnan(r.rssi));
    }
  }
  EXPECT_GT(odom, 10);
  EXPECT_GT(truth, 10);
  if (g_expect_amcl) {
    EXPECT_GT(amcl, 0);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_nodes");
  ros::NodeHandle pnh("~");
  pnh.getParam("topic", g_topic);
  pnh.getParam("antennas", g_antennas);
  pnh.param("expect_amcl", g_expect_amcl, false);
  pnh.param("expect_rssi", g_expect_rssi, false);
  return RUN_ALL_TESTS();
}
