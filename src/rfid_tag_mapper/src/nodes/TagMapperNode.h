// ROS wrapper of TagMapper: /rfid/inventory in, the tag map, rviz markers and particle clouds out, services
// to save, load and reset, periodic autosave and resume. Antenna poses come from tf map -> antenna frame at
// the read's stamp (pose_source: tf) or from /amcl_pose composed with odometry since that AMCL update
// (pose_source: amcl) and the static tf base -> antenna.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <rfid_msgs/Inventory.h>
#include <rfid_msgs/LoadMap.h>
#include <rfid_msgs/ResetTag.h>
#include <rfid_msgs/SaveMap.h>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

class TagMapperNode {
 public:
  TagMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  struct StampedIso {
    double stamp;
    Eigen::Isometry3d pose;
  };
  void inventoryCallback(const rfid_msgs::Inventory::ConstPtr& msg);
  void amclCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void processPending(bool force);
  void processOne(const rfid_msgs::Inventory& msg);
  std::optional<Eigen::Isometry3d> antennaPose(const std::string& frame, double stamp);
  std::optional<Eigen::Isometry3d> basePoseFromAmcl(double stamp) const;
  void resetPoseBuffers(const std::string& why);
  void publish();
  void publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp);
  void publishParticles(const ros::Time& stamp);
  bool saveMap(const std::string& path, std::string& message);
  bool saveMapService(rfid_msgs::SaveMap::Request& req, rfid_msgs::SaveMap::Response& res);
  bool loadMapService(rfid_msgs::LoadMap::Request& req, rfid_msgs::LoadMap::Response& res);
  bool resetTagService(rfid_msgs::ResetTag::Request& req, rfid_msgs::ResetTag::Response& res);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<TagMapper> mapper_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::string map_frame_, base_frame_, pose_source_, map_file_;
  std::vector<std::string> particle_tags_;
  int particles_max_points_ = 50000;
  double tf_wait_ = 0.5;
  double marker_scale_sigma_ = 2.0;
  std::deque<rfid_msgs::Inventory::ConstPtr> pending_;
  std::deque<StampedIso> odom_;       // odom -> base
  std::deque<StampedIso> amcl_;       // map -> base
  double last_inventory_stamp_ = -1.0;
  double newest_stamp_ = 0.0;
  long long pose_resets_ = 0, malformed_ = 0;
  ros::Subscriber inventory_sub_, amcl_sub_, odom_sub_;
  ros::Publisher map_pub_, marker_pub_, particle_pub_;
  ros::ServiceServer save_srv_, load_srv_, reset_srv_;
  ros::Timer publish_timer_, autosave_timer_, pending_timer_;
};

}  // namespace rfid_tag_mapper
