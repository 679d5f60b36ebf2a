// generate_dataset end to end on a short Liu run: the bag holds exactly the contract's topics with the
// right frames, the truth file matches /ground_truth/odom, a refused scenario leaves no file behind.
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace {
std::string dir() { return testing::TempDir(); }

int run(const std::string& args) {
  const std::string cmd = std::string(GENERATE_DATASET) + " " + args + " --quiet > /dev/null 2> " + dir() + "gd_err.txt";
  return std::system(cmd.c_str());
}

std::string writeShortScenario() {
  // The shipped Liu scenario, cut to 60 rounds.
  std::ifstream in(std::string(SCENARIO_DIR) + "/liu_b110.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find("min_inventories: 2100");
  s.replace(at, 21, "min_inventories: 60");
  const std::string path = dir() + "liu_short.yaml";
  std::ofstream(path) << s;
  return path;
}
}  // namespace

TEST(GenerateDataset, WritesTheContractTopics) {
  const std::string out = dir() + "gd_liu.bag";
  ASSERT_EQ(run("--scenario " + writeShortScenario() + " --seed 4 --out " + out), 0);
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  rosbag::View view(bag);
  std::map<std::string, int> count;
  std::set<std::string> tf_pairs, static_children;
  int inventories_with_reads = 0;
  double last_truth = 0.0;
  for (const rosbag::MessageInstance& m : view) {
    ++count[m.getTopic()];
    if (m.getTopic() == "/tf" || m.getTopic() == "/tf_static") {
      const auto tf = m.instantiate<tf2_msgs::TFMessage>();  // keep it alive through the loop
      for (const auto& t : tf->transforms) {
        if (m.getTopic() == "/tf") tf_pairs.insert(t.header.frame_id + ">" + t.child_frame_id);
        else static_children.insert(t.header.frame_id + ">" + t.child_frame_id);
      }
    } else if (m.getTopic() == "/rfid/inventory") {
      const auto inv = m.instantiate<rfid_msgs::Inventory>();
      EXPECT_EQ(inv->header.frame_id, "base_link");
      ASSERT_EQ(inv->antennas.size(), 2u);
      EXPECT_EQ(inv->antennas[0], "rfid_antenna_bottom");
      EXPECT_EQ(inv->antennas[1], "rfid_antenna_top");
      EXPECT_EQ(inv->reader, "impinj_speedway_r1000");
      inventories_with_reads += !inv->reads.empty();
    } else if (m.getTopic() == "/ground_truth/odom") {
      const auto o = m.instantiate<nav_msgs::Odometry>();
      EXPECT_EQ(o->header.frame_id, "map");
      EXPECT_EQ(o->child_frame_id, "base_link");
      last_truth = o->header.stamp.toSec();
    }
  }
  EXPECT_EQ(count.size(), 6u);  // exactly these topics:
  EXPECT_EQ(count["/rfid/inventory"], 60);
  EXPECT_GT(inventories_with_reads, 50);
  EXPECT_EQ(count["/tf_static"], 1);
  EXPECT_GT(count["/amcl_pose"], 5);
  EXPECT_EQ(count["/odom"], count["/ground_truth/odom"]);
  EXPECT_GT(count["/tf"], count["/odom"]);  // odom->base_link per sample + map->odom at 10 Hz
  EXPECT_EQ(tf_pairs, (std::set<std::string>{"map>odom", "odom>base_link"}));
  EXPECT_EQ(static_children, (std::set<std::string>{"base_link>rfid_antenna_bottom", "base_link>rfid_antenna_top"}));
  // The truth file: one line per /ground_truth/odom sample, same last stamp.
  std::ifstream tum(out + ".truth.tum");
  std::string line, last;
  int lines = 0;
  while (std::getline(tum, line))
    if (!line.empty() && line[0] != '#') ++lines, last = line;
  EXPECT_EQ(lines, count["/ground_truth/odom"]);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(' '))), last_truth, 1e-6);
}

TEST(GenerateDataset, RefusesABadScenarioAndLeavesNoFile) {
  const std::string bad = dir() + "bad_scenario.yaml";
  std::ofstream(bad) << "name: bad\nworld: liu_lab\nrobot: {drive: tracked, start: [0, 0, 0]}\npath: {waypoints: [[1, 0]]}\n";
  const std::string out = dir() + "gd_bad.bag";
  std::remove(out.c_str());
  EXPECT_NE(run("--scenario " + bad + " --seed 1 --out " + out), 0);
  std::ifstream err(dir() + "gd_err.txt");
  std::stringstream msg;
  msg << err.rdbuf();
  EXPECT_NE(msg.str().find("bad_scenario.yaml:3: robot: drive must be 'differential' or 'mecanum'"), std::string::npos)
      << msg.str();
  EXPECT_FALSE(std::ifstream(out).good());
  EXPECT_FALSE(std::ifstream(out + ".tmp").good());
  EXPECT_NE(run("--scenario liu_b110 --seed -3 --out " + out), 0);
}
