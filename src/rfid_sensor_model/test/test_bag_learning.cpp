#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>

#include "rfid_core/TestTempDir.h"
#include "rfid_sensor_model/ros/BagLearning.h"

using namespace rfid_sensor_model;
using rfid_core_test::tempPath;

namespace {

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double t, double x,
                                          double z) {
  geometry_msgs::TransformStamped tf;
  tf.header.frame_id = parent;
  tf.header.stamp = ros::Time(t);
  tf.child_frame_id = child;
  tf.transform.translation.x = x;
  tf.transform.translation.z = z;
  tf.transform.rotation.w = 1.0;
  return tf;
}

rfid_msgs::TagRead read(const std::string& epc, float rssi) {
  rfid_msgs::TagRead r;
  r.epc = epc;
  r.antenna = "rfid_antenna_top";
  r.rssi = rssi;
  r.phase = std::nanf("");
  return r;
}

// The robot drives along x at 1 m/s from x = 0 at t = 100; its antenna sits 1 m above base_link.
// Inventories at t = 101, 102, 103 (robot at x = 1, 2, 3).
struct TinyLog {
  std::string bag, world = tempPath("learning_world.yaml");
  // swapped: the first round reports BB before AA (a different order of first appearance).
  explicit TinyLog(bool swapped = false) : bag(tempPath(swapped ? "learning_swapped.bag" : "learning.bag")) {
    rfid_core_test::writeText(world,
                                      "frame: map\nname: tiny\ntags:\n"
                                      "  - {epc: AA, position: [5.1, 0.1, 1.1]}\n"
                                      "  - {epc: BB, position: [5.1, 2.1, 1.1]}\n"
                                      "  - {epc: CC, position: [100, 0, 0]}\n");
    rosbag::Bag b(bag, rosbag::bagmode::Write);
    tf2_msgs::TFMessage st;
    st.transforms.push_back(transform("base_link", "rfid_antenna_top", 100.0, 0.0, 1.0));
    b.write("/tf_static", ros::Time(100.0), st);
    for (int i = 0; i <= 10; ++i) {
      const double t = 100.0 + i;
      tf2_msgs::TFMessage m;
      m.transforms.push_back(transform("map", "odom", t, 0.0, 0.0));
      m.transforms.push_back(transform("odom", "base_link", t, i, 0.0));
      b.write("/tf", ros::Time(t), m);
      nav_msgs::Odometry o;
      o.header.stamp = ros::Time(t);
      o.header.frame_id = "map";
      o.child_frame_id = "base_link";
      o.pose.pose.position.x = i;
      o.pose.pose.orientation.w = 1.0;
      b.write("/ground_truth/odom", ros::Time(t), o);
    }
    for (int i = 1; i <= 3; ++i) {
      rfid_msgs::Inventory inv;
      inv.header.stamp = ros::Time(100.0 + i);
      inv.header.frame_id = "base_link";
      inv.antennas = {"rfid_antenna_top"};
      if (i == 1 && !swapped) inv.reads = {read("AA", -55.0f), read("BB", -60.0f), read("FF", -70.0f)};
      if (i == 1 && swapped) inv.reads = {read("BB", -60.0f), read("AA", -55.0f), read("FF", -70.0f)};
      if (i == 2) inv.reads = {read("AA", -57.0f), read("AA", -59.0f)};
      b.write("/rfid/inventory", ros::Time(100.0 + i), inv);
    }
  }
};

AntennaModelLearnerParams rawParams() {
  AntennaModelLearnerParams p;  // default 3D grid, 0.25 m cells
  p.prior_strength = 0.0;
  return p;
}

}  // namespace

TEST(BagLearning, AntennaCountsFromTfPoses) {
  const TinyLog log;
  AntennaBagLearningOptions o;
  o.bag = log.bag;
  o.world = log.world;
  AntennaModelLearner learner(rawParams());
  const AntennaBagLearningReport r = learnAntennaModelFromBag(o, learner);
  EXPECT_EQ(r.inventories, 3);
  EXPECT_EQ(r.rounds_used, 3);
  EXPECT_EQ(r.reads_unknown_tag, 1);  // FF is not in the world
  EXPECT_EQ(r.antennas, std::vector<std::string>{"rfid_antenna_top"});
  // AA and BB in each of 3 rounds; CC (100 m away) is outside the grid.
  EXPECT_EQ(learner.observations(), 6);
  EXPECT_EQ(learner.detections(), 3);
  EXPECT_EQ(learner.outsideGrid(), 3);
  const AntennaModel m = learner.learn();
  // AA seen from x = 1, 2, 3 lies at (4.1, 0.1, 0.1), (3.1, ...), (2.1, ...) in the antenna frame.
  EXPECT_NEAR(m.detectionProbability(m.cellIndex({4.1, 0.1, 0.1})), 1.0 - m.floorProbability(), 1e-9);
  EXPECT_NEAR(m.detectionProbability(m.cellIndex({2.1, 0.1, 0.1})), m.floorProbability(), 1e-9);
  EXPECT_NEAR(m.detectionProbability(m.cellIndex({3.1, 2.1, 0.1})), m.floorProbability(), 1e-9);
  // Both reads of AA at t = 102 are RSS samples of one detection.
  const int c = m.cellIndex({3.1, 0.1, 0.1});
  EXPECT_EQ(learner.counts().detections[c], 1);
  EXPECT_NEAR(m.rssMean()[c], -58.0, 1e-5);
}

TEST(BagLearning, AntennaPoseFromOdometryTopicAndExclusion) {
  const TinyLog log;
  AntennaBagLearningOptions o;
  o.bag = log.bag;
  o.world = log.world;
  o.pose_topic = "/ground_truth/odom";
  o.exclude = {"aa"};
  AntennaModelLearner learner(rawParams());
  learnAntennaModelFromBag(o, learner);
  EXPECT_EQ(learner.observations(), 3);  // BB only
  EXPECT_EQ(learner.detections(), 1);
  const AntennaModel m = learner.learn();
  EXPECT_NEAR(m.detectionProbability(m.cellIndex({4.1, 2.1, 0.1})), 1.0 - m.floorProbability(), 1e-9);

  o.exclude = {"DD"};  // not in the world: refused
  AntennaModelLearner other(rawParams());
  EXPECT_THROW(learnAntennaModelFromBag(o, other), std::runtime_error);
  o.exclude.clear();
  o.antennas = {"rfid_antenna_bottom"};  // never queried: nothing to learn from
  EXPECT_THROW(learnAntennaModelFromBag(o, other), std::runtime_error);
}

TEST(BagLearning, FingerprintsWithTruePoses) {
  const TinyLog log;
  FingerprintBagLearningOptions o;
  o.bag = log.bag;
  FingerprintModelLearnerParams p;
  p.k_max = 2;
  FingerprintModelLearner learner(p);
  const FingerprintBagLearningReport r = learnFingerprintModelFromBag(o, learner);
  EXPECT_EQ(r.fingerprints, 3);
  EXPECT_EQ(r.empty, 1);
  EXPECT_EQ(r.tags, 3u);  // AA, BB, FF (fingerprints need no world)
  EXPECT_EQ(r.antennas, 1u);
  const FingerprintModelLearning l = learner.learn();
  // (101, 102): d = 1, shares AA; (101, 103) d = 2 and (102, 103) d = 1 share nothing.
  EXPECT_EQ(l.pair_counts, (std::vector<long long>{2, 1, 0}));
}

TEST(BagLearning, PooledBagsShareTagIds) {
  const TinyLog a, b(true);
  FingerprintBagLearningOptions o;
  FingerprintModelLearnerParams p;
  p.k_max = 2;
  FingerprintModelLearner learner(p);
  IdDictionary tags, antennas;
  o.bag = a.bag;
  learnFingerprintModelFromBag(o, learner, tags, antennas);
  o.bag = b.bag;
  learnFingerprintModelFromBag(o, learner, tags, antennas);
  EXPECT_EQ(tags.size(), 3u);
  // Within each bag k = (2, 1, 0). Across: f1-f1' shares AA, BB, FF (k = 3 -> 2); f1-f2', f2-f1', f2-f2'
  // share AA; the 5 pairs with an empty f3 share nothing.
  EXPECT_EQ(learner.learn().pair_counts, (std::vector<long long>{9, 5, 1}));
}
