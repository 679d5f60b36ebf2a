// inventory_adapter on hand-made Mercury strings: good reads become a round, each kind of bad read is
// dropped and counted under its own /diagnostics key.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <cstdint>
#include <map>
#include <string>

namespace {

// "<port>:<epc>:<rssi>:<phase>:<kHz>:<tsHigh>:<tsLow>" with the reader clock at `reader_s`.
std::string mercury(int port, const std::string& epc, const std::string& rssi, double reader_s) {
  const std::uint64_t ms = static_cast<std::uint64_t>(reader_s * 1000.0);
  return std::to_string(port) + ":" + epc + ":" + rssi + ":90:866900:" + std::to_string(ms >> 32) + ":" +
         std::to_string(ms & 0xffffffffULL);
}

}  // namespace

TEST(InventoryAdapter, CountsEachKindOfBadReadOnDiagnostics) {
  ros::NodeHandle nh;
  std::vector<rfid_msgs::Inventory> rounds;
  std::map<std::string, std::string> values;
  std::string level_message;
  ros::Subscriber inv = nh.subscribe<rfid_msgs::Inventory>(
      "/rfid/inventory", 100, [&](const rfid_msgs::Inventory::ConstPtr& m) { rounds.push_back(*m); });
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("inventory adapter") == std::string::npos) continue;
          level_message = s.message;
          for (const auto& kv : s.values) values[kv.key] = kv.value;
        }
      });
  ros::Publisher pub = nh.advertise<std_msgs::String>("/rfid/rfid_detect", 100);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);

  const double now = ros::Time::now().toSec();  // wall time: the reader clock agrees with it
  const std::string strings[] = {
      mercury(0, "E200AA01", "-60", now),         // accepted, anchors the reader clock
      mercury(1, "e200aa02", "-65", now),         // accepted, second antenna
      "garbage",                                   // malformed_string
      mercury(0, "E200AA03", "nan", now),         // bad_rssi (NaN)
      mercury(0, "E200AA03", "-120", now),        // bad_rssi (below min_rssi = -100)
      mercury(5, "E200AA03", "-60", now),         // unknown_antenna_port (2 frames)
      mercury(0, "E200AA03", "-60", now - 60.0),  // read_from_past (taken a minute before it arrived)
      mercury(0, "E200AA03", "-60", now + 60.0),  // read_from_future
  };
  for (const auto& s : strings) {
    std_msgs::String m;
    m.data = s;
    pub.publish(m);
    ros::WallDuration(0.01).sleep();
  }
  while (ros::WallTime::now() < deadline &&
         (rounds.empty() || values["dropped_read_from_future"] != "1" || values["reads_accepted"] != "2")) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_EQ(rounds.size(), 1u);
  ASSERT_EQ(rounds[0].reads.size(), 2u);
  EXPECT_EQ(rounds[0].reads[0].antenna, "rfid_antenna_0");
  EXPECT_EQ(rounds[0].reads[1].antenna, "rfid_antenna_1");
  EXPECT_EQ(rounds[0].reads[1].epc, "E200AA02");
  EXPECT_EQ(values["reads_accepted"], "2");
  EXPECT_EQ(values["dropped_malformed_string"], "1");
  EXPECT_EQ(values["dropped_bad_rssi"], "2");
  EXPECT_EQ(values["dropped_unknown_antenna_port"], "1");
  EXPECT_EQ(values["dropped_read_from_past"], "1");
  EXPECT_EQ(values["dropped_read_from_future"], "1");
  EXPECT_EQ(values["dropped_no_clock"], "0");
  EXPECT_EQ(level_message, "running; dropped 6 inputs");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_inventory_adapter_drops");
  return RUN_ALL_TESTS();
}
