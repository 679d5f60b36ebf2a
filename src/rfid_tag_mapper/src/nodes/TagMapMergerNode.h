// ROS wrapper of TagMapMerger: subscribes to the shards' maps (rfid/shard_<i>/tag_map), publishes their
// union as rfid/tag_map, the estimates as one PointCloud2 coloured by uncertainty (rfid/tag_cloud), covariance
// markers for a selection and the tags nearest the robot (rfid/tag_markers), the site summary on
// /diagnostics, and answers ~query_tags (by EPC or box).
#pragma once

#include <ros/ros.h>
#include <rfid_msgs/QueryTags.h>
#include <rfid_msgs/TagMap.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <rfid_core/ros/NodeDiagnostics.h>

#include "rfid_tag_mapper/SiteZones.h"
#include "rfid_tag_mapper/TagMapMerger.h"

namespace rfid_tag_mapper {

class TagMapMergerNode {
 public:
  TagMapMergerNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onShardMap(int index, const rfid_msgs::TagMap::ConstPtr& msg);
  void publish();
  void publishCloud(const std::vector<TagEstimate>& tags, const ros::Time& stamp);
  void publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp);
  bool onQueryTags(rfid_msgs::QueryTags::Request& req, rfid_msgs::QueryTags::Response& res);
  void status(diagnostic_updater::DiagnosticStatusWrapper& s);
  double now() const;

  ros::NodeHandle nh_, pnh_;
  std::string map_frame_, marker_frame_;
  std::vector<std::string> marker_epcs_;
  int marker_nearest_ = 0;
  double marker_sigma_ = 2.0, stale_after_ = 600.0, sd_good_ = 0.5, sd_bad_ = 1.5;
  SiteZones zones_;
  std::mutex mutex_;
  std::unique_ptr<TagMapMerger> merger_;
  std::vector<std::string> frames_;  // of the shards' maps
  std::vector<ros::Subscriber> subs_;
  ros::Publisher map_pub_, cloud_pub_, marker_pub_;
  ros::ServiceServer query_srv_;
  ros::WallTimer publish_timer_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<rfid_core::NodeDiagnostics> diagnostics_;
  long long maps_received_ = 0, maps_published_ = 0, frame_mismatches_ = 0;
};

}  // namespace rfid_tag_mapper
