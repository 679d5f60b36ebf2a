// inventory_adapter under sim time from this test's /clock: a read before the first /clock is held and
// taken at the first valid time (rosbag play cannot keep /clock ahead of the data topics), and a jump back
// of ROS time publishes the open round and restarts the windows (rounds stamped in the new time).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include <cstdint>
#include <map>
#include <string>

namespace {

std::string mercury(const std::string& epc, double reader_s) {
  const std::uint64_t ms = static_cast<std::uint64_t>(reader_s * 1000.0);
  return "0:" + epc + ":-60:90:866900:" + std::to_string(ms >> 32) + ":" + std::to_string(ms & 0xffffffffULL);
}

}  // namespace

TEST(InventoryAdapter, HoldsReadsBeforeTheClockAndRestartsAfterATimeJump) {
  ros::NodeHandle nh;
  std::vector<rfid_msgs::Inventory> rounds;
  std::map<std::string, std::string> values;
  ros::Subscriber inv = nh.subscribe<rfid_msgs::Inventory>(
      "/rfid/inventory", 100, [&](const rfid_msgs::Inventory::ConstPtr& m) { rounds.push_back(*m); });
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("inventory adapter") == std::string::npos) continue;
          for (const auto& kv : s.values) values[kv.key] = kv.value;
        }
      });
  ros::Publisher reads = nh.advertise<std_msgs::String>("/rfid/rfid_detect", 100);
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((reads.getNumSubscribers() == 0 || clock.getNumSubscribers() == 0) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(reads.getNumSubscribers(), 0u);
  // Lets the adapter process what was published (wall time: sim time only moves when we say so).
  auto settle = [&]() {
    for (int i = 0; i < 20; ++i) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  };
  auto setClock = [&](double t) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock.publish(c);
    settle();
  };
  auto read = [&](const std::string& text) {
    std_msgs::String m;
    m.data = text;
    reads.publish(m);
    settle();
  };
  read(mercury("AA00", 999.9));  // no /clock yet: ROS time 0, held
  setClock(1000.0);
  read(mercury("AA01", 1000.0));
  setClock(1000.1);
  read(mercury("AA02", 1000.1));
  setClock(900.0);  // the bag starts over
  read(mercury("AA03", 900.0));
  setClock(901.0);  // closes the round of AA03
  while (ros::WallTime::now() < deadline && (rounds.size() < 2 || values["time_jumps"] != "1")) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].header.stamp, ros::Time(1000.5));  // published when time jumped back
  // The held read is first, stamped with the first valid time (1000 s), in the window opened by it.
  ASSERT_EQ(rounds[0].reads.size(), 3u);
  EXPECT_EQ(rounds[0].reads[0].epc, "AA00");
  EXPECT_EQ(rounds[0].reads[0].stamp, ros::Time(1000.0));
  EXPECT_EQ(rounds[0].reads[1].epc, "AA01");
  EXPECT_EQ(rounds[0].reads[2].epc, "AA02");
  EXPECT_EQ(rounds[1].header.stamp, ros::Time(900.5));  // windows restarted at the first read after the jump
  ASSERT_EQ(rounds[1].reads.size(), 1u);
  EXPECT_EQ(rounds[1].reads[0].epc, "AA03");
  EXPECT_EQ(values["dropped_no_clock"], "0");
  EXPECT_EQ(values["reads_held_before_clock"], "1");
  EXPECT_EQ(values["time_jumps"], "1");
  EXPECT_EQ(values["reads_accepted"], "4");
  // The reader clock was anchored anew after the jump: AA03 is not "from the past".
  EXPECT_EQ(values["dropped_read_from_past"], "0");
  EXPECT_EQ(values["late_reads"], "0");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_inventory_adapter_sim_time");
  return RUN_ALL_TESTS();
}
