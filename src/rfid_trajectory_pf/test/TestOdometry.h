// The odometry message the node tests publish: a planar pose in odom → base_link.
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/time.h>

#include <cmath>

#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf::test {

using rfid_core::Pose2;

inline nav_msgs::Odometry odometryMessage(double stamp, const Pose2& p) {
  nav_msgs::Odometry o;
  o.header.stamp = ros::Time(stamp);
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = p.x;
  o.pose.pose.position.y = p.y;
  o.pose.pose.orientation.z = std::sin(0.5 * p.theta);
  o.pose.pose.orientation.w = std::cos(0.5 * p.theta);
  return o;
}

}  // namespace rfid_trajectory_pf::test
