#include "MessageConversion.h"
#include "rfid_core/ros/PoseConversion.h"

#include <cmath>

namespace rfid_sim_reader {

using rfid_core::yawQuaternion;

geometry_msgs::TransformStamped toTransform(const Pose2& p, const std::string& parent, const std::string& child,
                                            double stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(stamp);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.rotation = yawQuaternion(p.theta);
  return t;
}

geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& p, const std::string& parent,
                                            const std::string& child, double stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(stamp);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.translation().x();
  t.transform.translation.y = p.translation().y();
  t.transform.translation.z = p.translation().z();
  const Eigen::Quaterniond q(p.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

nav_msgs::Odometry toOdometry(const OdometrySample& s, const std::string& odom_frame, const std::string& base_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time(s.stamp);
  m.header.frame_id = odom_frame;
  m.child_frame_id = base_frame;
  m.pose.pose.position.x = s.odom.x;
  m.pose.pose.position.y = s.odom.y;
  m.pose.pose.orientation = yawQuaternion(s.odom.theta);
  m.twist.twist.linear.x = s.odom_twist.vx;
  m.twist.twist.linear.y = s.odom_twist.vy;
  m.twist.twist.angular.z = s.odom_twist.wz;
  return m;
}

nav_msgs::Odometry toGroundTruth(const OdometrySample& s, const std::string& map_frame, const std::string& base_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time(s.stamp);
  m.header.frame_id = map_frame;
  m.child_frame_id = base_frame;
  m.pose.pose.position.x = s.truth.x;
  m.pose.pose.position.y = s.truth.y;
  m.pose.pose.orientation = yawQuaternion(s.truth.theta);
  m.twist.twist.linear.x = s.true_twist.vx;
  m.twist.twist.linear.y = s.true_twist.vy;
  m.twist.twist.angular.z = s.true_twist.wz;
  return m;
}

geometry_msgs::PoseWithCovarianceStamped toAmclPose(const AmclSample& s, const std::string& map_frame) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = ros::Time(s.stamp);
  m.header.frame_id = map_frame;
  m.pose.pose.position.x = s.estimate.x;
  m.pose.pose.position.y = s.estimate.y;
  m.pose.pose.orientation = yawQuaternion(s.estimate.theta);
  m.pose.covariance[0] = s.sigma.x() * s.sigma.x();
  m.pose.covariance[7] = s.sigma.y() * s.sigma.y();
  m.pose.covariance[35] = s.sigma.z() * s.sigma.z();
  return m;
}

rfid_msgs::Inventory toInventory(const SimInventory& inv, const std::string& reader,
                                 const std::vector<AntennaMount>& antennas, const std::string& base_frame) {
  rfid_msgs::Inventory m;
  m.header.stamp = ros::Time(inv.stamp);
  m.header.frame_id = base_frame;
  m.reader = reader;
  for (int a : inv.antennas) m.antennas.push_back(antennas[static_cast<std::size_t>(a)].frame);
  m.tx_power = static_cast<float>(inv.tx_power_dbm);
  m.reads.reserve(inv.reads.size());
  for (const SimTagRead& r : inv.reads) {
    rfid_msgs::TagRead t;
    t.epc = r.epc;
    t.antenna = antennas[static_cast<std::size_t>(r.antenna)].frame;
    t.rssi = static_cast<float>(r.rssi_dbm);
    t.phase = static_cast<float>(r.phase_rad);
    t.frequency = r.frequency_hz;
    t.stamp = ros::Time(r.stamp);
    m.reads.push_back(t);
  }
  return m;
}

rfid_msgs::Inventory toFloorReads(const SimFloorRead& r, const std::string& reader, const std::string& antenna_frame,
                                  const std::string& base_frame) {
  rfid_msgs::Inventory m;
  m.header.stamp = ros::Time(r.stamp);
  m.header.frame_id = base_frame;
  m.reader = reader;
  m.antennas.push_back(antenna_frame);
  m.tx_power = std::numeric_limits<float>::quiet_NaN();
  if (r.detected) {
    rfid_msgs::TagRead t;
    t.epc = r.epc;
    t.antenna = antenna_frame;
    t.rssi = std::numeric_limits<float>::quiet_NaN();
    t.phase = std::numeric_limits<float>::quiet_NaN();
    t.frequency = 13.56e6;
    t.stamp = ros::Time(r.stamp);
    m.reads.push_back(t);
  }
  return m;
}

geometry_msgs::Vector3Stamped toCouplingError(const OdometrySample& s, const std::string& base_frame) {
  geometry_msgs::Vector3Stamped m;
  m.header.stamp = ros::Time(s.stamp);
  m.header.frame_id = base_frame;
  m.vector.x = s.coupling_error;
  return m;
}

tf2_msgs::TFMessage staticAntennaTransforms(const Scenario& s, const std::string& base_frame, double stamp) {
  tf2_msgs::TFMessage m;
  for (const AntennaMount& a : s.uhf_antennas) m.transforms.push_back(toTransform(a.pose, base_frame, a.frame, stamp));
  if (s.has_hf) m.transforms.push_back(toTransform(s.hf_antenna.pose, base_frame, s.hf_antenna.frame, stamp));
  return m;
}

}  // namespace rfid_sim_reader
