// The floor localizer's inputs read from a bag, in the bag's recorded order (the order rosbag play
// publishes them in): odometry poses, floor polls and the Mecanum coupling error, and the antenna's tf. One reader for the
// offline twin (localize_floor) and the calibration tool (calibrate_floor).
#pragma once

#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <functional>
#include <string>
#include <vector>

#include "rfid_core/CommandLine.h"
#include "rfid_core/Pose2.h"
#include "rfid_core/ros/PoseConversion.h"
#include "rfid_floor_localizer/FloorMeasurementModel.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_floor_localizer {

struct FloorBagTopics {
  std::string odometry = "/odom";
  std::string reads = "/rfid/floor_reads";
  std::string coupling;  // empty: not read
};

// --odom-topic, --reads-topic (and --coupling-topic) with the node's topic names as defaults.
inline void declareTopicOptions(rfid_core::CommandLine& cl, bool coupling) {
  const FloorBagTopics defaults;
  cl.option("odom-topic", "odometry topic", defaults.odometry);
  cl.option("reads-topic", "floor reads topic", defaults.reads);
  if (coupling) cl.option("coupling-topic", "Mecanum coupling error topic", "/odom_coupling_error");
}
// The topics given to declareTopicOptions (`coupling`: read the coupling error topic too).
inline FloorBagTopics topicsFrom(const rfid_core::CommandLine& cl, bool coupling) {
  return FloorBagTopics{cl.get("odom-topic"), cl.get("reads-topic"), coupling ? cl.get("coupling-topic") : std::string()};
}

struct FloorBagHandlers {
  std::function<void(double stamp, const rfid_core::PoseVector& odom_pose)> odometry;
  std::function<void(double stamp, const std::vector<std::string>& uids)> poll;
  std::function<void(double stamp, double phi_e)> coupling;        // optional
  std::function<void(const std::string& error)> malformed;         // an inventory the conversion refuses
  std::function<void(long long done, long long total)> progress;   // optional, every 1024 messages
};

// The antenna's place on the floor from the bag's tf base -> antenna (never hard-coded). False (with why)
// when the bag has no such transform or cannot be read.
inline bool antennaOffsetFromBag(const std::string& path, const std::string& base_frame, const std::string& antenna_frame,
                                 rfid_core::PoseVector& offset, std::string* why) {
  try {
    const rfid_sensor_model::BagTfBuffer tf(path);
    Eigen::Isometry3d t;
    std::string error;
    if (!tf.lookup(base_frame, antenna_frame, ros::Time(0), t, &error)) {
      if (why) *why = "no tf " + base_frame + " -> " + antenna_frame + " in the bag (" + error + ")";
      return false;
    }
    offset = FloorMeasurementModel::antennaOffsetOnFloor(t);
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

inline void readFloorBag(const std::string& path, const FloorBagTopics& topics, const FloorBagHandlers& on) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::vector<std::string> names = {topics.odometry, topics.reads};
  if (!topics.coupling.empty()) names.push_back(topics.coupling);
  rosbag::View view(bag, rosbag::TopicQuery(names));
  const long long total = static_cast<long long>(view.size());
  long long i = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == topics.odometry) {
      if (auto o = m.instantiate<nav_msgs::Odometry>()) {
        const auto& p = o->pose.pose;
        on.odometry(o->header.stamp.toSec(),
                    rfid_core::PoseVector(p.position.x, p.position.y, rfid_core::yawOf(p.orientation)));
      }
    } else if (m.getTopic() == topics.reads) {
      if (auto inv = m.instantiate<rfid_msgs::Inventory>()) {
        rfid_sensor_model::InventoryRound round;
        std::string error;
        if (!rfid_sensor_model::toInventoryRound(*inv, round, &error)) {
          if (on.malformed) on.malformed(error);
        } else {
          std::vector<std::string> uids;
          for (const auto& r : round.reads) uids.push_back(r.epc);
          on.poll(round.stamp, uids);
        }
      }
    } else if (auto c = m.instantiate<geometry_msgs::Vector3Stamped>()) {
      if (on.coupling) on.coupling(c->header.stamp.toSec(), c->vector.x);
    }
    if (on.progress && (++i & 1023) == 0) on.progress(i, total);
  }
}

}  // namespace rfid_floor_localizer
