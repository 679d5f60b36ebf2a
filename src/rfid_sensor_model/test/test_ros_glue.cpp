#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>

#include "rfid_core/TestTempDir.h"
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
  const std::string path = rfid_core_test::tempPath("tf.bag");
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
  EXPECT_THROW(BagTfBuffer(rfid_core_test::tempPath("missing.bag")), std::runtime_error);
}

#include <rosbag/view.h>
#include <std_msgs/String.h>

#include "rfid_sensor_model/ros/MercuryBagConversion.h"

TEST(MercuryBagConversion, GroupsStringsAndCopiesOtherTopics) {
  const std::string in = rfid_core_test::tempPath("mercury_in.bag");
  const std::string out = rfid_core_test::tempPath("mercury_out.bag");
  {
    rosbag::Bag bag(in, rosbag::bagmode::Write);
    // Reader clock (ms) 100 s behind the bag time; the last three are refused as the node would.
    const char* reads[] = {"0:AA01:-60:10:865700:0:1", "0:AA02:-61:20:866300:0:2", "garbage",
                           "0:AA01:-62:30:866900:0:3", "0:AA01:nan:30:866900:0:4", "3:AA01:-62:30:866900:0:5",
                           "0:AA01:-62:30:866900:0:1000000"};
    const double times[] = {100.0, 100.3, 100.4, 100.7, 100.8, 100.85, 100.9};
    for (int i = 0; i < 7; ++i) {
      std_msgs::String s;
      s.data = reads[i];
      bag.write("/rfid/rfid_detect", ros::Time(times[i]), s);
    }
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(transform("odom", "base_link", 100.1, 0.0, 0.0, 0.0));
    bag.write("/tf", ros::Time(100.1), tf);
  }
  MercuryBagConversionOptions o;
  o.in = in;
  o.out = out;
  o.grouper.antennas = {"rfid_antenna_0", "rfid_antenna_1"};  // port 3 names no frame
  const MercuryBagConversionReport r = convertMercuryBag(o);
  EXPECT_EQ(r.strings, 7);
  EXPECT_EQ(r.bad_strings, 4);
  EXPECT_EQ(r.drops.summary(),
            "malformed_string 1, bad_rssi 1, unknown_antenna_port 1, read_from_past 0, read_from_future 1");
  EXPECT_EQ(r.rounds, 2);  // [100.0, 100.5) with AA01, AA02; [100.5, 101.0) with AA01
  EXPECT_EQ(r.copied, 1);
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("/rfid/inventory"));
  std::vector<rfid_msgs::Inventory> rounds;
  for (const auto& m : view) rounds.push_back(*m.instantiate<rfid_msgs::Inventory>());
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].header.stamp, ros::Time(100.5));
  ASSERT_EQ(rounds[0].reads.size(), 2u);
  EXPECT_EQ(rounds[0].reads[1].epc, "AA02");
  EXPECT_FLOAT_EQ(rounds[0].reads[1].rssi, -61.0f);
  EXPECT_DOUBLE_EQ(rounds[0].reads[1].frequency, 866.3e6);
  EXPECT_EQ(rounds[1].header.stamp, ros::Time(101.0));
  EXPECT_EQ(rounds[1].reads[0].stamp, ros::Time(100.7));
  rosbag::View tf_view(bag, rosbag::TopicQuery("/tf"));
  EXPECT_EQ(tf_view.size(), 1u);
}
