// antenna_model_view: shows a learned antenna model in rviz. Publishes (latched) the model's cells as a
// sensor_msgs/PointCloud2 in the antenna's frame: one point per cell centre with p(d) above a threshold,
// fields x y z rgb p_detect rss_mean (NaN for detection models), coloured by p(d) (blue low, yellow high).
//
// Parameters (private): model (path, required), frame_id (default rfid_antenna_top),
// min_probability (default 0.05, in [0, 1]), topic (default antenna_model).
#pragma once

#include <ros/ros.h>

namespace rfid_sensor_model {

class AntennaModelViewNode {
 public:
  // Reads the parameters, loads the model and publishes its cloud (latched: once is enough).
  AntennaModelViewNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  ros::Publisher pub_;
};

}  // namespace rfid_sensor_model
