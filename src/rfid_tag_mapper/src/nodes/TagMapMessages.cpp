#include "TagMapMessages.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace rfid_tag_mapper {

rfid_msgs::TagEstimate toMsg(const TagEstimate& t) {
  rfid_msgs::TagEstimate e;
  e.epc = t.epc;
  e.position.x = t.position.x();
  e.position.y = t.position.y();
  e.position.z = t.position.z();
  for (int k = 0; k < 9; ++k) e.covariance[k] = t.covariance(k / 3, k % 3);
  e.detections = static_cast<std::uint32_t>(t.detections);
  e.particles = static_cast<std::uint32_t>(t.particles);
  e.converged = t.converged;
  e.moved = t.moves > 0;
  e.first_seen = t.first_seen;
  e.last_seen = t.last_seen;
  return e;
}

TagEstimate fromMsg(const rfid_msgs::TagEstimate& m) {
  TagEstimate t;
  t.epc = m.epc;
  t.position = Eigen::Vector3d(m.position.x, m.position.y, m.position.z);
  for (int k = 0; k < 9; ++k) t.covariance(k / 3, k % 3) = m.covariance[k];
  t.detections = m.detections;
  t.particles = static_cast<int>(m.particles);
  t.converged = m.converged;
  t.moves = m.moved ? 1 : 0;
  t.first_seen = m.first_seen;
  t.last_seen = m.last_seen;
  return t;
}

visualization_msgs::MarkerArray tagMarkers(const std::vector<TagEstimate>& tags, const std::string& frame,
                                           const ros::Time& stamp, double sigma) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const auto& t : tags) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.pose.position.x = t.position.x();
    m.pose.position.y = t.position.y();
    m.pose.position.z = t.position.z();
    m.pose.orientation.w = 1.0;
    m.ns = "tags";
    m.id = id++;
    m.type = visualization_msgs::Marker::SPHERE;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    m.color.r = t.converged ? 0.1f : 1.0f;
    m.color.g = t.converged ? 0.8f : 0.5f;
    m.color.b = 0.1f;
    m.color.a = 1.0f;
    array.markers.push_back(m);
    // Ellipsoid: axes along the covariance's eigenvectors, sigma standard deviations.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(t.covariance);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(0) *= -1.0;
    const Eigen::Quaterniond q(axes);
    const Eigen::Vector3d sd = eig.eigenvalues().cwiseMax(1e-6).cwiseSqrt();
    m.ns = "covariance";
    m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y();
    m.pose.orientation.z = q.z();
    m.pose.orientation.w = q.w();
    m.scale.x = std::max(0.01, 2.0 * sigma * sd.x());
    m.scale.y = std::max(0.01, 2.0 * sigma * sd.y());
    m.scale.z = std::max(0.01, 2.0 * sigma * sd.z());
    m.color.a = 0.3f;
    array.markers.push_back(m);
    m.ns = "labels";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.pose.orientation = geometry_msgs::Quaternion();
    m.pose.orientation.w = 1.0;
    m.pose.position.z += 0.12;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    m.color.r = m.color.g = m.color.b = 1.0f;
    m.color.a = 1.0f;
    m.text = t.epc.size() > 8 ? t.epc.substr(t.epc.size() - 8) : t.epc;
    array.markers.push_back(m);
  }
  return array;
}

}  // namespace rfid_tag_mapper
