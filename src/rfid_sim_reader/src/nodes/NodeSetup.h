// What the simulator nodes share: reading ~scenario / ~world / ~seed, and the ground-truth pose
// history the readers use for their physics (the true pose, never AMCL's).
#pragma once

#include "rfid_sim_reader/PoseHistory.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/SimRunConfig.h"
#include "rfid_sim_reader/World.h"

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <string>

namespace rfid_sim_reader {

// ~scenario, ~world, ~seed through SimRunConfig's table (generate_dataset reads it as flags), for the
// nodes with no other parameter. Throws rfid_core::ParamError (after ROS_FATAL) naming the parameter.
SimRunConfig readRunConfig(ros::NodeHandle& pnh);
// The run's scenario (name or file); a refused file stops the node naming ~scenario.
Scenario loadScenarioParam(ros::NodeHandle& pnh, const SimRunConfig& run);
// The run's world ("": the scenario's); a refused file stops the node naming ~world.
World loadWorldParam(ros::NodeHandle& pnh, const SimRunConfig& run, const Scenario& scenario);

// Keeps /ground_truth/odom as a pose history.
class GroundTruthListener {
 public:
  explicit GroundTruthListener(ros::NodeHandle& nh);
  const PoseHistory& history() const { return history_; }
  bool ready() const { return !history_.empty(); }

 private:
  void onGroundTruth(const nav_msgs::Odometry& msg);
  ros::Subscriber sub_;
  PoseHistory history_{30.0};
};

// base_link -> frame from tf (static antenna mounts); false until it is available.
bool lookupMount(const tf2_ros::Buffer& tf, const std::string& base, const std::string& frame, Eigen::Isometry3d& out);

// What every simulated reader node starts from: ~scenario (which must have the node's reader), ~world and
// ~seed as above, tf for the antenna mounts and the true poses. Not movable: the readers refer to `world`.
class SimReaderInputs {
 public:
  enum class Reader { kUhf, kHf };
  // Throws rfid_core::ParamError (after ROS_FATAL) naming ~scenario if it has no such reader, or as above.
  SimReaderInputs(ros::NodeHandle& nh, ros::NodeHandle& pnh, const SimRunConfig& run, Reader reader);
  SimReaderInputs(const SimReaderInputs&) = delete;
  SimReaderInputs& operator=(const SimReaderInputs&) = delete;

  std::uint64_t seed = 0;
  Scenario scenario;
  World world;
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener tf_listener;  // fills `tf`
  GroundTruthListener truth;
};

}  // namespace rfid_sim_reader
