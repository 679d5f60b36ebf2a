// Message -> Eigen conversions of the tag mapper's node and offline twin (header-only, ROS side): both turn
// /amcl_pose, /odom and tf into the same Isometry3d, normalising the quaternion (a recorded one may be off
// unit length by rounding), so that node and twin compose bit-identical poses.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>

#include <Eigen/Geometry>

namespace rfid_tag_mapper {

inline Eigen::Isometry3d toIso(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  out.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  return out;
}

inline Eigen::Isometry3d toIso(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
  return out;
}

}  // namespace rfid_tag_mapper
