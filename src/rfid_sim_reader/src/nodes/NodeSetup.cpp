#include "NodeSetup.h"

#include "NodeParams.h"
#include "rfid_sim_reader/ConfigError.h"
#include "rfid_sim_reader/DataPaths.h"

#include <cmath>

namespace rfid_sim_reader {

Scenario loadScenarioParam(ros::NodeHandle& pnh, std::uint64_t& seed) {
  const std::string name = nodeParamName(pnh, "scenario", true, "", "a scenario name or file");
  seed = static_cast<std::uint64_t>(nodeParam<int>(pnh, "seed", 0, 0, 2147483647));
  try {
    return loadScenario(resolveScenario(name));
  } catch (const ConfigError& e) {
    failNodeParam(pnh, "scenario", e.what());
  }
}

World loadWorldParam(ros::NodeHandle& pnh, const Scenario& scenario) {
  const std::string name = nodeParamName(pnh, "world", false, scenario.world, "a world name or file");
  if (name.empty()) failNodeParam(pnh, "world", "is required: scenario '" + scenario.name + "' names no world");
  try {
    return loadWorld(resolveWorld(name));
  } catch (const ConfigError& e) {
    failNodeParam(pnh, "world", e.what());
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
