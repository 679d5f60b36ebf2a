#include "NodeSetup.h"

#include "rfid_sim_reader/DataPaths.h"

#include <cmath>
#include <cstdlib>

namespace rfid_sim_reader {

Scenario loadScenarioParam(ros::NodeHandle& pnh, std::uint64_t& seed) {
  std::string name;
  if (!pnh.getParam("scenario", name)) {
    ROS_FATAL("parameter ~scenario (a scenario name or file) is required");
    std::exit(2);
  }
  int s = 0;
  pnh.param("seed", s, 0);
  if (s < 0) {
    ROS_FATAL("parameter ~seed must be >= 0, got %d", s);
    std::exit(2);
  }
  seed = static_cast<std::uint64_t>(s);
  try {
    return loadScenario(resolveScenario(name));
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    std::exit(2);
  }
}

World loadWorldParam(ros::NodeHandle& pnh, const Scenario& scenario) {
  std::string name = scenario.world;
  pnh.getParam("world", name);
  try {
    return loadWorld(resolveWorld(name));
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    std::exit(2);
  }
}

GroundTruthListener::GroundTruthListener(ros::NodeHandle& nh)
    : sub_(nh.subscribe("/ground_truth/odom", 200, &GroundTruthListener::callback, this)) {}

void GroundTruthListener::callback(const nav_msgs::Odometry& m) {
  const auto& q = m.pose.pose.orientation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  history_.push(m.header.stamp.toSec(), {m.pose.pose.position.x, m.pose.pose.position.y, yaw});
}

bool lookupMount(const tf2_ros::Buffer& tf, const std::string& base, const std::string& frame, Eigen::Isometry3d& out) {
  try {
    const auto t = tf.lookupTransform(base, frame, ros::Time(0));
    out = Eigen::Isometry3d::Identity();
    out.translation() << t.transform.translation.x, t.transform.translation.y, t.transform.translation.z;
    const auto& r = t.transform.rotation;
    out.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    return true;
  } catch (const tf2::TransformException&) {
    return false;
  }
}

}  // namespace rfid_sim_reader
