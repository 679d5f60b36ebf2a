#include <gtest/gtest.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <fstream>

#include "rfid_core/TestTempDir.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/CsvBagImport.h"

using namespace rfid_sensor_model;
using rfid_core_test::tempPath;
using rfid_core_test::writeText;

namespace {

CsvBagImportOptions smallImport(const std::string& name) {
  CsvBagImportOptions o;
  o.reads = tempPath(name + "_reads.csv");
  o.poses = tempPath(name + "_poses.csv");
  o.out = tempPath(name + ".bag");
  // Ports 1 and 2; window 0.5 s from the first read at 100.0: rounds [100, 100.5), [100.5, 101), [101, 101.5).
  writeText(o.reads,
            "time,epc,antenna,rssi,phase,frequency\n"
            "100.0,aa01,1,-60,1.0,866900000\n"
            "100.2,AA02,2,-65,,\n"
            "100.6,AA01,1,-61,2.0,865700000\n"
            "101.4,AA03,2,,,\n");
  writeText(o.poses, "time,x,y,yaw\n99.9,0,0,0\n100.5,1,0,0\n101.1,2,0,1.5707963267948966\n101.6,2,1,1.5707963267948966\n");
  o.antenna_frames = parseAntennaFrameMap("1=rfid_antenna_left, 2=rfid_antenna_right");
  o.antenna_tfs = parseAntennaMounts("rfid_antenna_left:0,0.2,0.5,1.5707963267948966;rfid_antenna_right:0,-0.2,0.5,0,0,-1.5707963267948966");
  return o;
}

}  // namespace

TEST(CsvBagImport, WritesRoundsTfAndStaticMounts) {
  const CsvBagImportOptions o = smallImport("import_ok");
  const CsvBagImportReport r = importCsvBag(o);
  EXPECT_EQ(r.reads, 4);
  EXPECT_EQ(r.poses, 4);
  EXPECT_EQ(r.rounds, 3);
  EXPECT_EQ(r.reads_outside_poses, 0);
  EXPECT_EQ(r.frames, (std::vector<std::string>{"rfid_antenna_left", "rfid_antenna_right"}));

  rosbag::Bag bag(o.out, rosbag::bagmode::Read);
  std::vector<rfid_msgs::Inventory> rounds;
  std::vector<ros::Time> bag_times;
  for (const auto& m : rosbag::View(bag, rosbag::TopicQuery("/rfid/inventory"))) {
    rounds.push_back(*m.instantiate<rfid_msgs::Inventory>());
    bag_times.push_back(m.getTime());
  }
  ASSERT_EQ(rounds.size(), 3u);
  EXPECT_EQ(rounds[0].header.stamp, ros::Time(100.5));
  EXPECT_EQ(rounds[1].header.stamp, ros::Time(101.0));
  EXPECT_EQ(rounds[2].header.stamp, ros::Time(101.5));
  EXPECT_EQ(bag_times[2], ros::Time(101.5));
  EXPECT_EQ(rounds[0].header.frame_id, "base_link");
  EXPECT_EQ(rounds[0].reader, "csv");
  // Every round queries both antennas, reads or not.
  EXPECT_EQ(rounds[1].antennas, (std::vector<std::string>{"rfid_antenna_left", "rfid_antenna_right"}));
  ASSERT_EQ(rounds[0].reads.size(), 2u);
  EXPECT_EQ(rounds[0].reads[0].epc, "AA01");
  EXPECT_EQ(rounds[0].reads[0].antenna, "rfid_antenna_left");
  EXPECT_EQ(rounds[0].reads[0].stamp, ros::Time(100.0));
  EXPECT_FLOAT_EQ(rounds[0].reads[0].rssi, -60.0f);
  EXPECT_FLOAT_EQ(rounds[0].reads[0].phase, 1.0f);
  EXPECT_DOUBLE_EQ(rounds[0].reads[0].frequency, 866.9e6);
  EXPECT_EQ(rounds[0].reads[1].antenna, "rfid_antenna_right");
  EXPECT_FLOAT_EQ(rounds[0].reads[1].rssi, -65.0f);
  EXPECT_TRUE(std::isnan(rounds[0].reads[1].phase));  // empty field: not reported
  EXPECT_EQ(rounds[0].reads[1].frequency, 0.0);
  EXPECT_TRUE(std::isnan(rounds[2].reads[0].rssi));
  ASSERT_EQ(rounds[1].reads.size(), 1u);
  ASSERT_EQ(rounds[2].reads.size(), 1u);
  EXPECT_EQ(rounds[2].reads[0].epc, "AA03");

  std::vector<tf2_msgs::TFMessage> tfs;
  for (const auto& m : rosbag::View(bag, rosbag::TopicQuery("/tf"))) tfs.push_back(*m.instantiate<tf2_msgs::TFMessage>());
  ASSERT_EQ(tfs.size(), 4u);
  EXPECT_EQ(tfs[0].transforms.at(0).header.frame_id, "map");
  EXPECT_EQ(tfs[0].transforms.at(0).child_frame_id, "base_link");
  EXPECT_EQ(tfs[2].transforms.at(0).header.stamp, ros::Time(101.1));
  std::vector<tf2_msgs::TFMessage> statics;
  for (const auto& m : rosbag::View(bag, rosbag::TopicQuery("/tf_static"))) {
    statics.push_back(*m.instantiate<tf2_msgs::TFMessage>());
    EXPECT_EQ(m.getTime(), ros::Time(99.9));  // the earliest stamp of either log
  }
  ASSERT_EQ(statics.size(), 1u);
  ASSERT_EQ(statics[0].transforms.size(), 2u);
  EXPECT_EQ(statics[0].transforms[1].header.frame_id, "base_link");
  EXPECT_EQ(statics[0].transforms[1].child_frame_id, "rfid_antenna_right");
  bag.close();

  // What an estimator sees: map -> left antenna at 101.1 = base (2, 0) turned by 90°, then the mount
  // (0, 0.2) -> (-0.2, 0) in the map, looking along -x (mount yaw 90° + base yaw 90°).
  const BagTfBuffer tf(o.out);
  Eigen::Isometry3d pose;
  ASSERT_TRUE(tf.lookup("map", "rfid_antenna_left", ros::Time(101.1), pose));
  EXPECT_NEAR(pose.translation().x(), 1.8, 1e-9);
  EXPECT_NEAR(pose.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(pose.translation().z(), 0.5, 1e-9);
  EXPECT_NEAR((pose.linear() * Eigen::Vector3d::UnitX()).x(), -1.0, 1e-9);
}

TEST(CsvBagImport, RefusesUnmappedAntennasMissingMountsAndBadOptions) {
  CsvBagImportOptions o = smallImport("import_bad");
  auto error = [](const CsvBagImportOptions& opt) -> std::string {
    try {
      importCsvBag(opt);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  CsvBagImportOptions unmapped = o;
  unmapped.antenna_frames = parseAntennaFrameMap("1=rfid_antenna_left");
  EXPECT_EQ(error(unmapped), o.reads + ":3: antenna '2' is not in the antenna frame map (--antenna-frames)");
  CsvBagImportOptions unmounted = o;
  unmounted.antenna_tfs.pop_back();
  EXPECT_EQ(error(unmounted), "antenna frame 'rfid_antenna_right' has no mount (--antenna-tf rfid_antenna_right:x,y,z,yaw)");
  CsvBagImportOptions extra = o;
  extra.antenna_tfs.push_back(parseAntennaMounts("rfid_antenna_top:0,0,1,0").at(0));
  EXPECT_EQ(error(extra), "--antenna-tf names frame 'rfid_antenna_top', which no read uses");
  // A refused import leaves no bag behind.
  EXPECT_FALSE(std::ifstream(o.out).good());
  EXPECT_FALSE(std::ifstream(o.out + ".tmp").good());

  EXPECT_THROW(parseAntennaFrameMap("1=a,1=b"), std::invalid_argument);
  EXPECT_THROW(parseAntennaFrameMap("1:a"), std::invalid_argument);
  EXPECT_THROW(parseAntennaMounts("a:1,2,3"), std::invalid_argument);
  EXPECT_THROW(parseAntennaMounts("a:1,2,3,x"), std::invalid_argument);
  EXPECT_THROW(parseAntennaMounts("a:1,2,3,4;a:0,0,0,0"), std::invalid_argument);
  const auto m = parseAntennaMounts("a:1,2,3,0.1,0.2,0.3");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].pitch, 0.2);
}
