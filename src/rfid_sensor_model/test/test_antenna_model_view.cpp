#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <vector>

TEST(AntennaModelView, PublishesCellsAboveThresholdLatched) {
  ros::NodeHandle nh;
  sensor_msgs::PointCloud2ConstPtr cloud;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      "antenna_model", 1, [&](const sensor_msgs::PointCloud2ConstPtr& m) { cloud = m; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!cloud && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(cloud) << "no cloud on antenna_model";
  EXPECT_EQ(cloud->header.frame_id, "rfid_antenna_top");
  // p_detect = 0.9 0.5 0.02 0.3 0.0 0.8 0.04 1.0 with min_probability 0.05: five cells.
  ASSERT_EQ(cloud->width * cloud->height, 5u);
  sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), z(*cloud, "z"), p(*cloud, "p_detect"),
      rss(*cloud, "rss_mean");
  std::vector<float> probabilities;
  for (std::size_t i = 0; i < 5; ++i, ++x, ++z, ++p, ++rss) {
    probabilities.push_back(*p);
    if (*p == 1.0f) {  // cell 7: ix = 1, iy = 1, iz = 1 -> centre (0.75, 0.25, 0.25)
      EXPECT_FLOAT_EQ(*x, 0.75f);
      EXPECT_FLOAT_EQ(*z, 0.25f);
      EXPECT_FLOAT_EQ(*rss, -40.0f);
    }
  }
  std::sort(probabilities.begin(), probabilities.end());
  EXPECT_EQ(probabilities, (std::vector<float>{0.3f, 0.5f, 0.8f, 0.9f, 1.0f}));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_antenna_model_view");
  return RUN_ALL_TESTS();
}
