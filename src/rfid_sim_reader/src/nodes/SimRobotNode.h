// sim_robot: the scenario's robot live. Follows the scenario path (or /cmd_vel with ~use_cmd_vel) and
// publishes /odom + tf odom->base_link, /ground_truth/odom, /amcl_pose + tf map->odom (UHF robots with
// AMCL enabled), /odom_coupling_error (Mecanum) and, unless ~publish_antenna_tfs is false, the static
// base_link->antenna transforms of the scenario.
// Parameters: ~scenario (name|file, required), ~seed (0, [0, 2^31 - 1]), ~use_cmd_vel (false),
// ~publish_antenna_tfs (true); a wrong type or range stops the node naming the parameter (exit code 2).
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cstdint>

#include "rfid_sim_reader/PathFollower.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/SimulatedRobot.h"

namespace rfid_sim_reader {

class SimRobotNode {
 public:
  SimRobotNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Waits for a valid clock, then steps the robot in ROS time until shutdown; returns the exit code.
  int run();

 private:
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& m);
  void publishStep(const RobotStep& s);

  std::uint64_t seed_ = 0;
  Scenario scenario_;
  bool use_cmd_vel_ = false, publish_antenna_tfs_ = true;
  ros::Publisher odom_pub_, truth_pub_, amcl_pub_, coupling_pub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  Twist2 command_;
  ros::Subscriber cmd_sub_;
  double next_tf_ = 0.0;  // when map -> odom is sent next (at the scenario's AMCL tf rate)
};

}  // namespace rfid_sim_reader
