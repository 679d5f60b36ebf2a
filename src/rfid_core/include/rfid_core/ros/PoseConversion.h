// Planar poses to and from geometry_msgs (library rfid_core_ros), for every node and offline twin: one yaw
// convention (rotation about z, tf2's) instead of one hand-written quaternion formula per node.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include <Eigen/Geometry>

#include "rfid_core/Pose2.h"

namespace rfid_core {

// The rotation by `yaw` about z (roll = pitch = 0).
inline geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

// The heading of a (not necessarily planar) orientation: tf2's yaw of its yaw-pitch-roll decomposition.
inline double yawOf(const geometry_msgs::Quaternion& q) { return tf2::getYaw(q); }

inline Pose2 toPose2(const geometry_msgs::Pose& p) { return {p.position.x, p.position.y, yawOf(p.orientation)}; }

inline geometry_msgs::Pose toPoseMsg(const Pose2& p) {
  geometry_msgs::Pose out;
  out.position.x = p.x;
  out.position.y = p.y;
  out.orientation = yawQuaternion(p.theta);
  return out;
}

// A tf transform (e.g. base → antenna, from lookupTransform) as the Isometry the cores take; the
// quaternion is normalized, as tf2 does not guarantee it for hand-written static transforms.
inline Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const auto& q = t.rotation;
  out.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

}  // namespace rfid_core
