// Core samples -> ROS messages, shared by generate_dataset and the live nodes (one place for the topic
// contract of doc/CONTRACTS.md).
#pragma once

#include "rfid_sim_reader/HfReader.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/Simulation.h"
#include "rfid_sim_reader/UhfReader.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <tf2_msgs/TFMessage.h>

#include <string>
#include <vector>

namespace rfid_sim_reader {

geometry_msgs::TransformStamped toTransform(const Pose2& pose, const std::string& parent, const std::string& child,
                                            double stamp);
geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& pose, const std::string& parent,
                                            const std::string& child, double stamp);
// /odom (frame odom, child base_link) with the measured twist.
nav_msgs::Odometry toOdometry(const OdometrySample& s, const std::string& odom_frame, const std::string& base_frame);
// /ground_truth/odom (frame map, child base_link) with the true twist.
nav_msgs::Odometry toGroundTruth(const OdometrySample& s, const std::string& map_frame, const std::string& base_frame);
geometry_msgs::PoseWithCovarianceStamped toAmclPose(const AmclSample& s, const std::string& map_frame);
rfid_msgs::Inventory toInventory(const SimInventory& inv, const std::string& reader,
                                 const std::vector<AntennaMount>& antennas, const std::string& base_frame);
rfid_msgs::Inventory toFloorReads(const SimFloorRead& r, const std::string& reader, const std::string& antenna_frame,
                                  const std::string& base_frame);
geometry_msgs::Vector3Stamped toCouplingError(const OdometrySample& s, const std::string& base_frame);
tf2_msgs::TFMessage staticAntennaTransforms(const Scenario& s, const std::string& base_frame, double stamp);

}  // namespace rfid_sim_reader
