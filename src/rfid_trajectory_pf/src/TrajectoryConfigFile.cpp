#include "rfid_trajectory_pf/TrajectoryConfigFile.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/YamlMap.h"

#include <stdexcept>

namespace rfid_trajectory_pf {

rfid_core::ParameterTable TrajectoryConfig::table() {
  rfid_core::ParameterTable t("trajectory_pf");
  t.addText("model", model, true, "fingerprint model file (learn_fingerprint_model); required");
  estimator.addParameters(t);
  t.addText("map_frame", node.map_frame, false, "frame of the published trajectory");
  t.addText("odom_frame", node.odom_frame, false, "odometry frame (for publish_tf)");
  t.add("publish_tf", node.publish_tf, "broadcast map -> odom from the best particle");
  t.add("publish_particles", node.publish_particles, "publish the particles' poses (PoseArray)");
  t.add("path_every", node.path_every, 1, 1000000, "publish the trajectory every n-th round");
  t.add("time_jump_tolerance", node.time_jump_tolerance, 0.0, 1e6, "s; a backwards clock jump beyond this restarts");
  t.add("future_tolerance", node.future_tolerance, 0.0, 1e9, "s; messages stamped further ahead of the clock are dropped");
  t.add("max_message_age", node.max_message_age, 0.0, 1e12, "s; older messages are dropped (0: off)");
  return t;
}

void TrajectoryConfig::validate() const {
  TrajectoryConfig copy = *this;
  copy.table().validate();
}

TrajectoryConfig loadTrajectoryConfig(const std::string& path, const TrajectoryConfig& base) {
  TrajectoryConfig config = base;
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  config.table().readAll(root);
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw rfid_core::ConfigError(path + ": " + e.what());
  }
  return config;
}

}  // namespace rfid_trajectory_pf
