// ROS wrapper of TagMapperPipeline (the TagMapper behind the intake it shares with map_tags): /rfid/inventory
// in, the tag map, rviz markers and particle clouds out, services to save, load and reset, periodic autosave
// and resume, /diagnostics. Antenna poses come from tf map -> antenna frame at the read's stamp (pose_source:
// tf) or from /amcl_pose composed with odometry since that AMCL update (pose_source: amcl) and the static tf
// base -> antenna.
//
// Threads: inventories arrive on their own spinner and only go into a bounded queue (the oldest round is
// dropped and counted when it is full), one worker thread waits for each round's poses and runs the filters,
// and the main spinner publishes the map, diagnostics and autosaves on wall timers. So a flood of reads
// costs at most `queue_size` rounds of memory and never stops the outputs, and a paused or reset sim clock
// never stops them either. What is decided (drops, queue, waiting, pose composition, the map file) is the
// pipeline's; this class holds the threads, the locks around the pipeline's three groups of state, and ROS.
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
#include <rfid_core/ros/NodeDiagnostics.h>

#include "rfid_tag_mapper/MapFileKeeper.h"
#include "rfid_tag_mapper/TagMapperParameters.h"
#include "rfid_tag_mapper/TagMapperPipeline.h"

namespace rfid_tag_mapper {

class TagMapperNode {
 public:
  TagMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  // Processes every queued round (also those still waiting for poses), then writes the final autosave.
  ~TagMapperNode();

 private:
  // What the diagnostics report, updated by the worker after each round (so /diagnostics never waits for
  // the filters).
  struct Snapshot {
    TagMapperStats stats;
    std::size_t tags = 0;
    std::vector<std::string> moved_tags;
  };

  void onInventory(const rfid_msgs::Inventory::ConstPtr& msg);
  void onAmclPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void workerLoop();
  bool posesReady(const rfid_sensor_model::InventoryRound& round);
  void processOne(const rfid_sensor_model::InventoryRound& round);
  // Waits (at most `timeout` wall seconds) until every round queued so far is processed, then makes the worker
  // process the rest without waiting for their poses (again at most `timeout`). False if still not done.
  bool flushQueue(double timeout);
  void resetPoseBuffers(const std::string& why);
  std::optional<Eigen::Isometry3d> antennaPose(const std::string& frame, double stamp);
  std::optional<Eigen::Isometry3d> antennaOdometryPose(const std::string& frame, double stamp);
  // tf target <- source at t (0: the newest), or nothing.
  std::optional<Eigen::Isometry3d> tfLookup(const std::string& target, const std::string& source, double t) const;
  void publish();
  void publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp);
  void publishParticles(const ros::Time& stamp);
  bool saveMap(const std::string& path, std::string& message);
  void autosave();
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat);
  bool saveMapService(rfid_msgs::SaveMap::Request& req, rfid_msgs::SaveMap::Response& res);
  bool loadMapService(rfid_msgs::LoadMap::Request& req, rfid_msgs::LoadMap::Response& res);
  bool resetTagService(rfid_msgs::ResetTag::Request& req, rfid_msgs::ResetTag::Response& res);

  ros::NodeHandle nh_, pnh_;
  TagMapperParameters params_;     // read from the parameter table at start
  std::unique_ptr<TagMapperPipeline> pipeline_;
  TagMapperPipeline::TfLookup tf_lookup_;    // tfLookup() as the pipeline takes it
  TagMapper::PoseLookup odometry_poses_;     // empty unless a phase mode has an odom_frame
  TagMapper* mapper_ = nullptr;    // pipeline_->mapper()
  std::mutex mapper_mutex_;        // the pipeline's map state: mapper_, newestStamp()
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::string map_frame_, map_file_;
  std::vector<std::string> particle_tags_;
  int particles_max_points_ = 50000;
  double marker_scale_sigma_ = 2.0;
  double autosave_period_ = 30.0;

  // The pipeline's intake state (its queue, the clock watch) between the subscriber and the worker.
  std::mutex queue_mutex_;
  std::condition_variable queue_cv_, done_cv_;
  std::uint64_t processed_seq_ = 0;
  bool stop_ = false;
  bool worker_busy_ = false;  // the worker holds a round taken from the queue

  // The pipeline's pose state for pose_source amcl (callbacks on the main spinner, read by the worker).
  std::mutex pose_mutex_;
  std::atomic<long long> pose_resets_{0};

  std::mutex snapshot_mutex_;
  Snapshot snapshot_;
  std::mutex save_mutex_;
  std::unique_ptr<MapFileKeeper> map_file_keeper_;  // under save_mutex_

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
