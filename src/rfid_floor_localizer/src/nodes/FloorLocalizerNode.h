// ROS node around the core FloorLocalizer: /odom (+ /odom_coupling_error) and /rfid/floor_reads in,
// /rfid_floor/<estimator>/pose, the MCPF particles, tf map -> odom (primary estimator), the floor tags as
// markers and what was dropped (rfid_core::NodeDiagnostics) as diagnostics out. Parameters:
// config/floor_localizer.yaml. The inputs go through FloorPipeline, the same processing order as the offline
// twin (localize_floor), so that a replayed bag gives the twin's poses; a jump back in time (rosbag play
// --loop) resets the estimators there.
#pragma once

#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "rfid_core/ros/NodeDiagnostics.h"
#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_floor_localizer/FloorPipeline.h"

namespace rfid_floor_localizer {

class FloorLocalizerNode {
 public:
  FloorLocalizerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~FloorLocalizerNode();

 private:
  // The localizer needs the antenna pose on the robot: built once tf has it (or, after the timeout, with
  // the antenna assumed at the robot centre). Inputs before that are dropped (before_localization).
  bool ready();
  // Refuses inputs stamped ahead of the clock: they would hold back the order of everything after them.
  // While the clock is 0 (use_sim_time before the first /clock) there is nothing to compare with.
  bool fromFuture(const ros::Time& stamp, const char* what);

  void onCouplingError(const geometry_msgs::Vector3StampedConstPtr& msg);
  void onFloorReads(const rfid_msgs::InventoryConstPtr& msg);
  void onOdometry(const nav_msgs::OdometryConstPtr& msg);
  // The pipeline's events: a filter step done at `seconds`, a reset by a jump back in time.
  void onStep(double seconds, bool first);
  void onReset(double from, double to);

  ros::Time stampOf(double seconds);
  void publishPose(const FloorEstimator& e, const ros::Time& stamp);
  void publishTf(const ros::Time& stamp);
  void publishParticles(const ros::Time& stamp);
  void publishMarkers();
  std::string countersText() const;
  // The node's own values; the dropped_<kind> counters are added by rfid_core::NodeDiagnostics.
  void fillStatus(diagnostic_updater::DiagnosticStatusWrapper& stat);

  FloorLocalizerConfig config_;
  std::unique_ptr<FloorMap> map_;
  std::unique_ptr<FloorPipeline> pipeline_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  rfid_core::NodeDiagnostics diagnostics_;
  std::map<std::string, ros::Publisher> pose_pubs_;
  ros::Publisher particles_pub_, markers_pub_;
  ros::Subscriber odom_sub_, reads_sub_, coupling_sub_;
  ros::WallTimer marker_timer_;
  ros::Time last_particles_;
  std::deque<std::pair<double, ros::Time>> stamps_;  // odometry stamps exactly as received, by seconds
  std::string last_jump_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rfid_floor_localizer
