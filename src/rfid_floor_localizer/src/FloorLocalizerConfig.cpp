#include "rfid_floor_localizer/FloorLocalizerConfig.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/YamlMap.h"

#include <stdexcept>

namespace rfid_floor_localizer {

rfid_sensor_model::DetectionArea FloorLocalizerConfig::detectionArea() const {
  if (!detection_polygon.empty()) return rfid_sensor_model::DetectionArea::polygon(detection_polygon);
  return rfid_sensor_model::DetectionArea::circle(detection_radius);
}

rfid_core::ParameterTable FloorLocalizerConfig::table() {
  rfid_core::ParameterTable t("floor_localizer");
  localizer.addParameters(t);
  t.addChoice("primary", primary, {"mcpf", "qekf", "qefir"}, "the estimator behind tf map -> odom (one of estimators)");
  t.addText("floor_map", floor_map, true, "floor map YAML (tag grid); required");
  t.add("detection_radius", detection_radius, 1e-3, 1.0, "m; circular detection area (when no detection_polygon)");
  rfid_core::ParameterEntry polygon;
  polygon.name = "detection_polygon";
  polygon.type = "list of [x, y]";
  polygon.range = "[] or >= 3 vertices";
  polygon.doc = "m, antenna frame: the detection area as a polygon (replaces detection_radius)";
  polygon.set = [this](const YAML::Node& n, const rfid_core::ParameterEntry::Fail& fail) {
    if (!n.IsSequence()) fail("must be [] or a list of [x, y] vertices (m)");
    std::vector<Eigen::Vector2d> out;
    for (const auto& v : n) {
      const std::vector<double> xy = rfid_core::parseReals(v, 2, -10.0, 10.0, fail);
      out.emplace_back(xy[0], xy[1]);
    }
    if (!out.empty() && out.size() < 3) fail("needs at least 3 vertices");
    detection_polygon = out;
  };
  polygon.get = [this]() {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& v : detection_polygon) n.push_back(rfid_core::realsNode({v.x(), v.y()}));
    return n;
  };
  polygon.check = [this]() -> std::string {
    if (!detection_polygon.empty() && detection_polygon.size() < 3) return "needs at least 3 vertices";
    for (const auto& v : detection_polygon) {
      const std::string problem = rfid_core::checkReals({v.x(), v.y()}, 2, -10.0, 10.0);
      if (!problem.empty()) return problem;
    }
    return "";
  };
  t.addEntry(std::move(polygon));
  t.addText("antenna_frame", antenna_frame, false, "tf frame of the floor antenna");
  t.addText("base_frame", base_frame, false, "robot base frame");
  t.addText("odom_frame", odom_frame, false, "odometry frame");
  t.addText("map_frame", map_frame, false, "map frame (the floor map's)");
  t.add("use_coupling_error", use_coupling_error, "take the coupling error dphi_e from /odom_coupling_error when published");
  pipeline.addParameters(t);
  t.add("publish_particles", publish_particles, "publish the MCPF particles (PoseArray)");
  t.add("particles_period", particles_period, 0.0, 60.0, "s of message time between particle messages");
  t.add("publish_tf", publish_tf, "broadcast map -> odom from the primary estimator");
  t.add("transform_tolerance", transform_tolerance, 0.0, 10.0, "s; the map -> odom transform is stamped this far ahead");
  t.add("marker_period", marker_period, 0.0, 3600.0, "s (wall) between floor map markers; 0 = latched once");
  t.add("antenna_tf_timeout", antenna_tf_timeout, 0.0, 600.0, "s (wall) to wait for tf base -> antenna at start");
  t.add("future_tolerance", future_tolerance, 0.0, 3600.0, "s; inputs stamped further ahead of the clock are dropped");
  return t;
}

void FloorLocalizerConfig::validate() const {
  localizer.validate();
  FloorLocalizerConfig copy = *this;
  copy.table().validate();
  bool found = false;
  for (const auto& e : localizer.estimators) found |= e == primary;
  if (!found) throw rfid_core::ParameterError("floor_localizer", "primary", "value '" + primary + "' is not one of the running estimators");
}

FloorLocalizerConfig loadFloorLocalizerConfig(const std::string& path, FloorLocalizerConfig config) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  config.table().readAll(root);
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw rfid_core::ConfigError(path + ": " + e.what());
  }
  return config;
}

}  // namespace rfid_floor_localizer
