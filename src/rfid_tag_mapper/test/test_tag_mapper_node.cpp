// rostest: a short simulated Liu-lab bag is played into the rfid_tag_mapper node; the published map must
// locate the tags it saw within the accuracy the offline twin reaches on such a short run, and the
// services must save, reset and load the map.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>

#include <rfid_msgs/LoadMap.h>
#include <rfid_msgs/ResetTag.h>
#include <rfid_msgs/SaveMap.h>
#include <rfid_msgs/TagMap.h>
#include <rfid_sensor_model/TagWorld.h>

#include "rfid_tag_mapper/TagMapFile.h"

namespace {

rfid_msgs::TagMap::ConstPtr last_map;
void onMap(const rfid_msgs::TagMap::ConstPtr& m) { last_map = m; }

long long totalDetections(const rfid_msgs::TagMap& m) {
  long long n = 0;
  for (const auto& t : m.tags) n += t.detections;
  return n;
}

}  // namespace

TEST(TagMapperNode, MapsThePlayedBagAndServesTheMap) {
  ros::NodeHandle nh, pnh("~");
  std::string world_file;
  ASSERT_TRUE(pnh.getParam("world_file", world_file));
  const int min_tags = pnh.param("min_tags", 10);
  const double max_mean_2d = pnh.param("max_mean_error_2d", 0.6);
  const auto world = rfid_sensor_model::TagWorld::read(world_file);
  ros::Subscriber sub = nh.subscribe("rfid/tag_map", 10, onMap);

  // Wait until the map stops growing (the bag has ended) for 3 s of wall time.
  const ros::WallTime start = ros::WallTime::now();
  long long last_detections = -1;
  ros::WallTime last_change = start;
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < 90.0) {
    ros::spinOnce();
    ros::WallDuration(0.1).sleep();
    if (!last_map) continue;
    const long long d = totalDetections(*last_map);
    if (d != last_detections) {
      last_detections = d;
      last_change = ros::WallTime::now();
    } else if (d > 0 && (ros::WallTime::now() - last_change).toSec() > 3.0) {
      break;
    }
  }
  ASSERT_TRUE(last_map);
  const rfid_msgs::TagMap map = *last_map;
  EXPECT_EQ(map.header.frame_id, "map");
  ASSERT_GE(static_cast<int>(map.tags.size()), min_tags);
  double sum = 0.0;
  int matched = 0;
  for (const auto& t : map.tags) {
    const auto* truth = world.find(t.epc);
    ASSERT_NE(truth, nullptr) << "tag " << t.epc << " is not in the world";
    sum += std::hypot(t.position.x - truth->position.x(), t.position.y - truth->position.y());
    ++matched;
    EXPECT_GT(t.detections, 0u);
    // A cloud collapsed onto one particle has variance 0, computed as E[x^2] - E[x]^2, whose rounding left
    // -1.9e-15 here before TagFilter clamped the diagonal.
    EXPECT_GE(t.covariance[0], 0.0);
    EXPECT_GE(t.covariance[4], 0.0);
    EXPECT_GE(t.covariance[8], 0.0);
  }
  const double mean_2d = sum / matched;
  RecordProperty("mean_error_2d", std::to_string(mean_2d));
  std::printf("node map: %d tags, mean 2D error %.3f m\n", matched, mean_2d);
  EXPECT_LT(mean_2d, max_mean_2d);

  // save -> reset all -> load restores the same tags as compact Gaussians.
  const std::string path = "/tmp/rfid_tag_mapper_rostest_" + std::to_string(::getpid()) + ".yaml";
  rfid_msgs::SaveMap save;
  save.request.path = path;
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/save_map", save));
  EXPECT_TRUE(save.response.success) << save.response.message;
  EXPECT_EQ(rfid_tag_mapper::loadTagMap(path).size(), map.tags.size());

  rfid_msgs::ResetTag reset;
  reset.request.epc = map.tags.front().epc;
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/reset_tag", reset));
  EXPECT_TRUE(reset.response.success);
  reset.request.epc = "NOT_A_TAG";
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/reset_tag", reset));
  EXPECT_FALSE(reset.response.success);
  reset.request.epc = "*";
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/reset_tag", reset));
  EXPECT_TRUE(reset.response.success);
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();
  ASSERT_TRUE(last_map);
  EXPECT_EQ(last_map->tags.size(), 0u);

  rfid_msgs::LoadMap load;
  load.request.path = path;
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/load_map", load));
  EXPECT_TRUE(load.response.success) << load.response.message;
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();
  ASSERT_EQ(last_map->tags.size(), map.tags.size());
  for (const auto& t : last_map->tags) EXPECT_TRUE(t.converged);
  load.request.path = "/nonexistent/map.yaml";
  ASSERT_TRUE(ros::service::call("/rfid_tag_mapper/load_map", load));
  EXPECT_FALSE(load.response.success);
  std::remove(path.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tag_mapper_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
