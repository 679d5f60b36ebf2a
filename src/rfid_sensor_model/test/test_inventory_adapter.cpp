#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>

// The real recording at 4x: 1932 reads of 10 tags over 40.7 s, RSSI -79..-41 dBm, four EU channels.
TEST(InventoryAdapter, RealMercuryBagBecomesInventoryRounds) {
  ros::NodeHandle nh, pnh("~");
  // The real recordings live in shared/ beside the checkout (as in CI), not in the repository.
  const std::string bag = pnh.param<std::string>("bag", "");
  if (!std::ifstream(bag).good()) GTEST_SKIP() << "real recording not found: " << bag;
  std::vector<rfid_msgs::Inventory> rounds;
  ros::Subscriber sub = nh.subscribe<rfid_msgs::Inventory>(
      "/rfid/inventory", 1000, [&](const rfid_msgs::Inventory::ConstPtr& m) { rounds.push_back(*m); });
  std::map<std::string, std::string> diagnostics;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("inventory adapter") == std::string::npos) continue;
          for (const auto& kv : s.values) diagnostics[kv.key] = kv.value;
        }
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(22.0);
  while (rounds.size() < 40 && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  // 40.7 s in 0.5 s windows with reads at ~50 Hz: ~80 rounds; at least half must have arrived.
  ASSERT_GE(rounds.size(), 40u);
  std::set<std::string> epcs;
  double previous = 0.0;
  std::size_t reads = 0;
  for (const auto& r : rounds) {
    EXPECT_EQ(r.header.frame_id, "base_link");
    ASSERT_EQ(r.antennas.size(), 1u);
    EXPECT_EQ(r.antennas[0], "rfid_antenna");
    EXPECT_FALSE(r.reads.empty());  // emit_empty_rounds is off
    // Stamps are window ends in the recording's time (2016-08-31), 0.5 s apart or a multiple.
    const double t = r.header.stamp.toSec();
    EXPECT_GT(t, 1472651370.0);
    EXPECT_LT(t, 1472651420.0);
    if (previous > 0.0) {
      const double gap = (t - previous) / 0.5;
      EXPECT_NEAR(gap, std::round(gap), 1e-3);
      EXPECT_GE(std::round(gap), 1.0);
    }
    previous = t;
    for (const auto& read : r.reads) {
      ++reads;
      epcs.insert(read.epc);
      EXPECT_EQ(read.epc.size(), 24u) << read.epc;
      EXPECT_EQ(read.antenna, "rfid_antenna");
      EXPECT_GE(read.rssi, -80.0f);
      EXPECT_LE(read.rssi, -40.0f);
      EXPECT_GE(read.phase, 0.0f);
      EXPECT_LT(read.phase, 6.3f);
      EXPECT_GE(read.frequency, 865.6e6);
      EXPECT_LE(read.frequency, 867.6e6);
      EXPECT_GE(read.stamp.toSec(), t - 0.5 - 1e-6);
      EXPECT_LE(read.stamp.toSec(), t + 1e-6);
    }
  }
  EXPECT_GE(reads, 40u * 10u);
  EXPECT_GE(epcs.size(), 5u);
  EXPECT_LE(epcs.size(), 10u);
  // The real recording is clean: nothing dropped, its reader clock agrees with the arrival times.
  while (diagnostics.count("reads_accepted") == 0 && ros::WallTime::now() < deadline + ros::WallDuration(5.0)) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  for (const char* kind : {"malformed_string", "bad_rssi", "unknown_antenna_port", "read_from_past",
                           "read_from_future", "no_clock"}) {
    EXPECT_EQ(diagnostics["dropped_" + std::string(kind)], "0") << kind;
  }
  EXPECT_NE(diagnostics["reads_accepted"], "0");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_inventory_adapter");
  return RUN_ALL_TESTS();
}
