#include "AntennaModelViewNode.h"

#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "rfid_sensor_model/AntennaModelFile.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_sensor_model/AntennaModelViewConfig.h"

namespace rfid_sensor_model {
namespace {

// A blue -> green -> yellow ramp (viridis-like, three anchors) for p in [0, 1].
void colour(double p, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
  static const double anchors[3][3] = {{68, 1, 84}, {33, 145, 140}, {253, 231, 37}};
  p = std::clamp(p, 0.0, 1.0) * 2.0;
  const int i = std::min(static_cast<int>(p), 1);
  const double t = p - i;
  r = static_cast<std::uint8_t>(anchors[i][0] + t * (anchors[i + 1][0] - anchors[i][0]));
  g = static_cast<std::uint8_t>(anchors[i][1] + t * (anchors[i + 1][1] - anchors[i][1]));
  b = static_cast<std::uint8_t>(anchors[i][2] + t * (anchors[i + 1][2] - anchors[i][2]));
}

sensor_msgs::PointCloud2 toCloud(const AntennaModel& model, const std::string& frame, double min_probability) {
  std::vector<int> cells;
  for (int c = 0; c < model.cellCount(); ++c) {
    if (model.pDetect()[c] >= min_probability) cells.push_back(c);
  }
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frame;
  cloud.header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2Fields(6, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "rgb", 1, sensor_msgs::PointField::FLOAT32,
                                "p_detect", 1, sensor_msgs::PointField::FLOAT32, "rss_mean", 1,
                                sensor_msgs::PointField::FLOAT32);
  modifier.resize(cells.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), p(cloud, "p_detect"),
      rss(cloud, "rss_mean");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> rgb(cloud, "rgb");
  const bool has_rss = !model.rssMean().empty();
  for (const int c : cells) {
    const Eigen::Vector3d centre = model.cellCenter(c);
    *x = static_cast<float>(centre.x());
    *y = static_cast<float>(centre.y());
    *z = model.dims() == ModelDims::k2D ? 0.0f : static_cast<float>(centre.z());
    *p = model.pDetect()[c];
    *rss = has_rss ? model.rssMean()[c] : std::nanf("");
    std::uint8_t r, g, b;
    colour(model.pDetect()[c], r, g, b);
    rgb[0] = b;  // PCL/rviz packing: b, g, r, a in memory
    rgb[1] = g;
    rgb[2] = r;
    rgb[3] = 255;
    ++x, ++y, ++z, ++p, ++rss, ++rgb;
  }
  return cloud;
}

}  // namespace

AntennaModelViewNode::AntennaModelViewNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  AntennaModelViewConfig config;
  rfid_core::readParameters(pnh, config.table());
  if (config.model.empty()) rfid_core::failParam(pnh, "model", "is required (path of an antenna model file)");
  const AntennaModel model = loadAntennaModel(config.model);
  pub_ = nh.advertise<sensor_msgs::PointCloud2>(config.topic, 1, true);
  const sensor_msgs::PointCloud2 cloud = toCloud(model, config.frame_id, config.min_probability);
  pub_.publish(cloud);
  ROS_INFO_STREAM("antenna_model_view: " << config.model << ": " << cloud.width << " of " << model.cellCount()
                                         << " cells with p(d) >= " << config.min_probability << " on "
                                         << pub_.getTopic() << " in " << config.frame_id);
}

}  // namespace rfid_sensor_model
