// ROS node around TrajectoryEstimator: /odom and /rfid/inventory in; the most likely particle's trajectory
// (nav_msgs/Path), the particles (PoseArray), the current pose with covariance and optionally tf map→odom
// out. Time comes from message headers only, so rosbag play --clock and the offline twin agree; the clock
// (ros::Time::now()) is only watched: time running backwards restarts the filter, messages stamped far from
// it are dropped. Every refused input is counted on /diagnostics (rfid_core::NodeDiagnostics).
#pragma once

#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rfid_core/TimeJumpDetector.h"
#include "rfid_core/ros/NodeDiagnostics.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"

namespace rfid_trajectory_pf {

class TrajectoryPfNode {
 public:
  TrajectoryPfNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~TrajectoryPfNode();

 private:
  // False (and counted) if a message stamp cannot be used: unset, or too far from ros::Time::now().
  bool usableStamp(double t, const char* what);
  // ros::Time::now() going back (rosbag play --loop, /clock restarted): restart if the filter holds data
  // from after the new clock (it would refuse every new message as out of order).
  void checkClock();
  void restart(const std::string& reason);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onInventory(const rfid_msgs::Inventory::ConstPtr& msg);
  // heading_cue: the mount of every antenna of `round` not known yet, from tf (base frame → antenna).
  void lookUpAntennaMounts(const rfid_sensor_model::InventoryRound& round);
  // Moves what the estimator counted since the last call into the diagnostics.
  void syncCounters(const std::string& detail = "");
  void fillStatus(diagnostic_updater::DiagnosticStatusWrapper& stat);
  // Runs the filter over what is ready and publishes the path, the particles, the pose and tf.
  void process();

  std::unique_ptr<TrajectoryEstimator> estimator_;
  std::unique_ptr<rfid_core::NodeDiagnostics> diagnostics_;
  bool density_warned_ = false;
  ros::Publisher path_pub_, particles_pub_, pose_pub_;
  ros::Subscriber odom_sub_, inventory_sub_;
  ros::WallTimer clock_timer_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;  // only with heading_cue
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::map<std::string, ros::WallTime> mount_warned_;
  std::string map_frame_, odom_frame_, base_frame_;
  bool publish_tf_ = false, publish_particles_ = true;
  int path_every_ = 1;
  double future_tolerance_ = 5.0, max_message_age_ = 0.0;
  std::size_t steps_ = 0, last_path_step_ = 0;
  rfid_core::TimeJumpDetector odom_time_, clock_time_;
  std::uint64_t time_jumps_ = 0;
  std::string last_jump_;
  ros::WallTime last_jump_wall_;
  std::map<std::string, std::size_t> reported_;
  static constexpr std::size_t kJumpConfirm = 3;
  std::vector<StampedPose2D> held_odometry_;  // suspected jump, not confirmed yet

};

}  // namespace rfid_trajectory_pf
