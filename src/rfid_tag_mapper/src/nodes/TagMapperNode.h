// ROS wrapper of TagMapper: /rfid/inventory in, the tag map, rviz markers and particle clouds out, services
// to save, load and reset, periodic autosave and resume, /diagnostics. Antenna poses come from tf map ->
// antenna frame at the read's stamp (pose_source: tf) or from /amcl_pose composed with odometry since that
// AMCL update (pose_source: amcl) and the static tf base -> antenna.
//
// Threads: inventories arrive on their own spinner and only go into a bounded queue (the oldest round is
// dropped and counted when it is full), one worker thread waits for each round's poses and runs the filters,
// and the main spinner publishes the map, diagnostics and autosaves on wall timers. So a flood of reads
// costs at most `queue_size` rounds of memory and never stops the outputs, and a paused or reset sim clock
// never stops them either.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <rfid_msgs/Inventory.h>
#include <rfid_msgs/LoadMap.h>
#include <rfid_msgs/ResetTag.h>
#include <rfid_msgs/SaveMap.h>
#include <rfid_core/TimeJumpDetector.h>
#include <rfid_core/ros/NodeDiagnostics.h>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

class TagMapperNode {
 public:
  TagMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  // Processes every queued round (also those still waiting for poses), then writes the final autosave.
  ~TagMapperNode();

 private:
  struct StampedIso {
    double stamp;
    Eigen::Isometry3d pose;
  };
  // One queued round, or (reset) the point in the stream where the clock jumped back.
  struct Item {
    rfid_msgs::Inventory::ConstPtr msg;
    std::uint64_t seq = 0;
    bool reset = false;
    std::string reason;
  };
  // What the diagnostics report, updated by the worker after each round (so /diagnostics never waits for
  // the filters).
  struct Snapshot {
    TagMapperStats stats;
    std::size_t tags = 0;
    std::vector<std::string> moved_tags;
  };

  void inventoryCallback(const rfid_msgs::Inventory::ConstPtr& msg);
  void amclCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void workerLoop();
  bool poseReady(const rfid_msgs::Inventory& msg);
  void processOne(const rfid_msgs::Inventory& msg);
  // Waits (at most `timeout` wall seconds) until every round queued so far is processed, then makes the worker
  // process the rest without waiting for their poses (again at most `timeout`). False if still not done.
  bool flushQueue(double timeout);
  void watchClock();
  void resetPoseBuffers(const std::string& why);
  std::optional<Eigen::Isometry3d> antennaPose(const std::string& frame, double stamp);
  std::optional<Eigen::Isometry3d> basePoseFromAmcl(double stamp);
  void publish();
  void publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp);
  void publishParticles(const ros::Time& stamp);
  bool saveMap(const std::string& path, std::string& message);
  void autosave();
  void removeTornTemporaryFiles();
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat);
  bool saveMapService(rfid_msgs::SaveMap::Request& req, rfid_msgs::SaveMap::Response& res);
  bool loadMapService(rfid_msgs::LoadMap::Request& req, rfid_msgs::LoadMap::Response& res);
  bool resetTagService(rfid_msgs::ResetTag::Request& req, rfid_msgs::ResetTag::Response& res);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<TagMapper> mapper_;
  std::mutex mapper_mutex_;        // mapper_ and newest_stamp_
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::string map_frame_, base_frame_, pose_source_, map_file_;
  std::vector<std::string> particle_tags_;
  int particles_max_points_ = 50000;
  double tf_wait_ = 0.5;
  double marker_scale_sigma_ = 2.0;
  double max_future_ = 5.0, max_age_ = 60.0, stalled_clock_wait_ = 1.0, autosave_period_ = 30.0;
  std::size_t queue_size_ = 200;
  double newest_stamp_ = 0.0;

  // The queue between the subscriber and the worker.
  std::mutex queue_mutex_;
  std::condition_variable queue_cv_, done_cv_;
  std::deque<Item> queue_;
  std::uint64_t next_seq_ = 1, flush_seq_ = 0, processed_seq_ = 0;
  std::size_t rounds_queued_ = 0, markers_queued_ = 0;
  bool stop_ = false;
  bool worker_busy_ = false;  // the worker holds a round taken from the queue
  rfid_core::TimeJumpDetector stamp_jumps_;  // on the rounds' header stamps (subscriber thread only)

  // Poses for pose_source amcl (callbacks on the main spinner, read by the worker).
  std::mutex pose_mutex_;
  std::deque<StampedIso> odom_;  // odom -> base
  std::deque<StampedIso> amcl_;  // map -> base

  // Clock watch (worker thread only, except the counters).
  rfid_core::TimeJumpDetector clock_jumps_;
  double last_clock_ = -1.0;
  ros::WallTime last_clock_change_;
  std::atomic<bool> clock_valid_{false};
  std::atomic<long long> pose_resets_{0}, clock_jump_count_{0}, stamp_jump_count_{0};

  std::mutex snapshot_mutex_;
  Snapshot snapshot_;
  std::mutex save_mutex_;
  ros::WallTime last_save_;
  std::size_t last_save_tags_ = 0;
  long long saves_ = 0, save_failures_ = 0;
  std::string last_save_error_, resume_status_;

  std::unique_ptr<rfid_core::NodeDiagnostics> diagnostics_;
  ros::CallbackQueue inventory_queue_;
  std::unique_ptr<ros::AsyncSpinner> inventory_spinner_;
  std::thread worker_;
  ros::Subscriber inventory_sub_, amcl_sub_, odom_sub_;
  ros::Publisher map_pub_, marker_pub_, particle_pub_;
  ros::ServiceServer save_srv_, load_srv_, reset_srv_;
  ros::WallTimer publish_timer_, autosave_timer_;
};

}  // namespace rfid_tag_mapper
