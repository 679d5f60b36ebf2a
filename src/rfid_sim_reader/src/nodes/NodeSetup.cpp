#include "NodeSetup.h"

#include "rfid_core/ros/ParamCheck.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_sim_reader/SimRunConfig.h"
#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/DataPaths.h"
#include "rfid_core/ros/PoseConversion.h"

#include <cmath>

namespace rfid_sim_reader {

SimRunConfig readRunConfig(ros::NodeHandle& pnh) {
  SimRunConfig run;
  rfid_core::readParameters(pnh, run.table());
  return run;
}

Scenario loadScenarioParam(ros::NodeHandle& pnh, const SimRunConfig& run) {
  try {
    return loadScenario(resolveScenario(run.scenario));
  } catch (const rfid_core::ConfigError& e) {
    rfid_core::failParam(pnh, "scenario", e.what());
  }
}

World loadWorldParam(ros::NodeHandle& pnh, const SimRunConfig& run, const Scenario& scenario) {
  const std::string name = run.world.empty() ? scenario.world : run.world;
  if (name.empty()) rfid_core::failParam(pnh, "world", "is required: scenario '" + scenario.name + "' names no world");
  try {
    return loadWorld(resolveWorld(name));
  } catch (const rfid_core::ConfigError& e) {
    rfid_core::failParam(pnh, "world", e.what());
  }
}

GroundTruthListener::GroundTruthListener(ros::NodeHandle& nh)
    : sub_(nh.subscribe("ground_truth/odom", 200, &GroundTruthListener::onGroundTruth, this)) {}

void GroundTruthListener::onGroundTruth(const nav_msgs::Odometry& m) {
  history_.push(m.header.stamp.toSec(), rfid_core::toPose2(m.pose.pose));
}

SimReaderInputs::SimReaderInputs(ros::NodeHandle& nh, ros::NodeHandle& pnh, const SimRunConfig& run, Reader reader)
    : seed(run.seed), scenario(loadScenarioParam(pnh, run)), tf_listener(tf), truth(nh) {
  const bool uhf = reader == Reader::kUhf;
  if (!(uhf ? scenario.has_uhf : scenario.has_hf)) {
    rfid_core::failParam(pnh, "scenario", "scenario '" + scenario.name + "' has no " + (uhf ? "uhf_reader" : "hf_reader"));
  }
  world = loadWorldParam(pnh, run, scenario);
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
