#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>

#include "TestTempDir.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

using namespace rfid_sensor_model;

namespace {

rfid_msgs::Inventory goodInventory() {
  rfid_msgs::Inventory msg;
  msg.header.stamp = ros::Time(100, 500000000);
  msg.header.frame_id = "base_link";
  msg.reader = "impinj_speedway_r1000";
  msg.antennas = {"rfid_antenna_top", "rfid_antenna_bottom"};
  rfid_msgs::TagRead r;
  r.epc = "e200abcd";
  r.antenna = "rfid_antenna_bottom";
  r.rssi = -61.5f;
  r.phase = std::nanf("");
  r.frequency = 866.9e6;
  msg.reads.push_back(r);
  r.epc = "E2001234";
  r.antenna = "rfid_antenna_top";
  r.stamp = ros::Time(100, 250000000);
  msg.reads.push_back(r);
  return msg;
}

std::string errorOf(const rfid_msgs::Inventory& msg) {
  InventoryRound round;
  std::string error;
  EXPECT_FALSE(toInventoryRound(msg, round, &error));
  return error;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double t, double x,
                                          double y, double yaw) {
  geometry_msgs::TransformStamped tf;
  tf.header.frame_id = parent;
  tf.header.stamp = ros::Time(t);
  tf.child_frame_id = child;
  tf.transform.translation.x = x;
  tf.transform.translation.y = y;
  tf.transform.rotation.z = std::sin(yaw / 2);
  tf.transform.rotation.w = std::cos(yaw / 2);
  return tf;
}

}  // namespace

TEST(InventoryConversion, ConvertsAndFillsStamps) {
  const InventoryRound round = toInventoryRound(goodInventory());
  EXPECT_DOUBLE_EQ(round.stamp, 100.5);
  EXPECT_EQ(round.base_frame, "base_link");
  EXPECT_EQ(round.antennas.size(), 2u);
  ASSERT_EQ(round.reads.size(), 2u);
  EXPECT_EQ(round.reads[0].epc, "E200ABCD");
  EXPECT_DOUBLE_EQ(round.reads[0].stamp, 100.5);   // zero read stamp -> round stamp
  EXPECT_DOUBLE_EQ(round.reads[1].stamp, 100.25);
  EXPECT_FLOAT_EQ(static_cast<float>(round.reads[0].rssi), -61.5f);
  EXPECT_TRUE(std::isnan(round.reads[0].phase));
  const rfid_msgs::Inventory back = toInventoryMsg(round);
  EXPECT_EQ(back.reads[1].epc, "E2001234");
  EXPECT_EQ(back.reads[1].stamp, ros::Time(100, 250000000));
  EXPECT_EQ(back.antennas, goodInventory().antennas);
}

TEST(InventoryConversion, RefusesMalformedRounds) {
  rfid_msgs::Inventory m = goodInventory();
  m.header.stamp = ros::Time();
  EXPECT_NE(errorOf(m).find("stamp is zero"), std::string::npos);
  m = goodInventory();
  m.antennas.clear();
  EXPECT_NE(errorOf(m).find("no antennas"), std::string::npos);
  m = goodInventory();
  m.antennas.push_back("rfid_antenna_top");
  EXPECT_NE(errorOf(m).find("listed twice"), std::string::npos);
  m = goodInventory();
  m.reads[1].antenna = "rfid_antenna_side";
  EXPECT_NE(errorOf(m).find("reads[1].antenna 'rfid_antenna_side'"), std::string::npos);
  m = goodInventory();
  m.reads[0].epc = "E2-00";
  EXPECT_NE(errorOf(m).find("reads[0].epc"), std::string::npos);
  m = goodInventory();
  m.reads[0].rssi = INFINITY;
  EXPECT_NE(errorOf(m).find("rssi"), std::string::npos);
  m = goodInventory();
  m.reads[0].frequency = -1.0;
  EXPECT_NE(errorOf(m).find("frequency"), std::string::npos);
  EXPECT_THROW(toInventoryRound(m), std::invalid_argument);
}

TEST(BagTfBuffer, LooksUpChainedDynamicAndStaticTransforms) {
  const std::string path = rfid_sensor_model_test::tempPath("tf.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    tf2_msgs::TFMessage st;
    st.transforms.push_back(transform("base_link", "rfid_antenna_top", 0.0, 0.5, 0.0, 0.0));
    bag.write("/tf_static", ros::Time(1000.0), st);
    // The robot drives along x at 1 m/s and turns by 90 degrees at t = 1000 + 30 (beyond tf2's 10 s default
    // cache: the buffer must keep the whole bag).
    for (int i = 0; i <= 60; ++i) {
      tf2_msgs::TFMessage m;
      m.transforms.push_back(transform("map", "odom", 1000.0 + i, 1.0, 0.0, 0.0));
      m.transforms.push_back(transform("odom", "base_link", 1000.0 + i, i, 0.0, i >= 30 ? M_PI / 2 : 0.0));
      bag.write("/tf", ros::Time(1000.0 + i), m);
    }
  }
  const BagTfBuffer tf(path);
  EXPECT_EQ(tf.firstStamp(), ros::Time(1000.0));
  EXPECT_EQ(tf.lastStamp(), ros::Time(1060.0));
  Eigen::Isometry3d pose;
  ASSERT_TRUE(tf.lookup("map", "rfid_antenna_top", ros::Time(1002.5), pose));
  EXPECT_NEAR(pose.translation().x(), 1.0 + 2.5 + 0.5, 1e-9);
  EXPECT_NEAR(pose.translation().y(), 0.0, 1e-9);
  ASSERT_TRUE(tf.lookup("map", "rfid_antenna_top", ros::Time(1050.0), pose));
  EXPECT_NEAR(pose.translation().x(), 1.0 + 50.0, 1e-9);  // antenna 0.5 m ahead of base, now along +y
  EXPECT_NEAR(pose.translation().y(), 0.5, 1e-9);
  std::string error;
  EXPECT_FALSE(tf.lookup("map", "rfid_antenna_top", ros::Time(1100.0), pose, &error));
  EXPECT_NE(error.find("extrapolation"), std::string::npos) << error;
  EXPECT_FALSE(tf.lookup("map", "rfid_antenna_nowhere", ros::Time(1010.0), pose, &error));
  EXPECT_THROW(BagTfBuffer(rfid_sensor_model_test::tempPath("missing.bag")), std::runtime_error);
}
