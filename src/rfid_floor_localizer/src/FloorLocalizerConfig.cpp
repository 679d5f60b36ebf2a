#include "rfid_floor_localizer/FloorLocalizerConfig.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <stdexcept>

namespace rfid_floor_localizer {

rfid_sensor_model::DetectionArea FloorLocalizerConfig::detectionArea() const {
  if (!detection_polygon.empty()) return rfid_sensor_model::DetectionArea::polygon(detection_polygon);
  return rfid_sensor_model::DetectionArea::circle(detection_radius);
}

void FloorLocalizerConfig::validate() const {
  localizer.validate();
  bool found = false;
  for (const auto& e : localizer.estimators) found |= e == primary;
  if (!found) throw std::invalid_argument("primary '" + primary + "' must be one of the running estimators");
  if (detection_polygon.empty() && !(detection_radius > 0.0 && detection_radius <= 1.0)) {
    throw std::invalid_argument("detection_radius must be in (0, 1] m, got " + std::to_string(detection_radius));
  }
  if (!detection_polygon.empty() && detection_polygon.size() < 3) {
    throw std::invalid_argument("detection_polygon needs at least 3 vertices");
  }
  for (const std::string* f : {&antenna_frame, &base_frame, &odom_frame, &map_frame}) {
    if (f->empty()) throw std::invalid_argument("frame names must not be empty");
  }
}

std::vector<std::string> splitEstimatorList(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream s(list);
  while (std::getline(s, item, ',')) {
    std::string trimmed;
    for (char ch : item) {
      if (ch != ' ' && ch != '\t') trimmed += ch;
    }
    if (!trimmed.empty()) out.push_back(trimmed);
  }
  return out;
}

FloorLocalizerConfig loadFloorLocalizerConfig(const std::string& path, FloorLocalizerConfig config) {
  auto fail = [&](const std::string& problem) { return std::runtime_error("config " + path + ": " + problem); };
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw fail(std::string("cannot read: ") + e.what());
  }
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw fail("top level must be a mapping of parameter names");
  FloorLocalizerParams& p = config.localizer;
  const std::set<std::string> known = {
      "estimators", "primary", "seed", "floor_map", "detection_radius", "detection_polygon", "antenna_frame",
      "base_frame", "odom_frame", "map_frame", "latency", "tag_placement_sigma", "detection_probability",
      "edge_sigma_min", "motion_alpha", "motion_sigma_min", "mcpf_particles", "mcpf_resample_threshold",
      "mcpf_likelihood_floor", "mcpf_use_no_tag", "qefir_horizon", "qefir_length_unit", "min_baseline", "max_translation_step",
      "max_rotation_step", "use_coupling_error", "publish_particles", "publish_tf", "marker_period", "particles_period",
      "antenna_tf_timeout", "transform_tolerance"};
  try {
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key)) throw fail("unknown key '" + key + "'");
    }
    if (root["estimators"]) {
      const YAML::Node e = root["estimators"];
      p.estimators = e.IsSequence() ? e.as<std::vector<std::string>>() : splitEstimatorList(e.as<std::string>());
    }
    if (root["primary"]) config.primary = root["primary"].as<std::string>();
    if (root["seed"]) p.mcpf.seed = root["seed"].as<std::uint64_t>();
    if (root["detection_radius"]) config.detection_radius = root["detection_radius"].as<double>();
    if (root["detection_polygon"] && root["detection_polygon"].size() > 0) {
      config.detection_polygon.clear();
      for (const auto& v : root["detection_polygon"]) {
        if (!v.IsSequence() || v.size() != 2) throw fail("detection_polygon entries must be [x, y]");
        config.detection_polygon.emplace_back(v[0].as<double>(), v[1].as<double>());
      }
    }
    for (auto [key, field] : {std::pair{"antenna_frame", &config.antenna_frame}, std::pair{"base_frame", &config.base_frame},
                              std::pair{"odom_frame", &config.odom_frame}, std::pair{"map_frame", &config.map_frame}}) {
      if (root[key]) *field = root[key].as<std::string>();
    }
    for (auto [key, field] : {std::pair{"latency", &p.measurement.latency},
                              std::pair{"tag_placement_sigma", &p.measurement.tag_placement_sigma},
                              std::pair{"detection_probability", &p.measurement.detection_probability},
                              std::pair{"edge_sigma_min", &p.measurement.edge_sigma_min},
                              std::pair{"mcpf_resample_threshold", &p.mcpf.resample_threshold},
                              std::pair{"mcpf_likelihood_floor", &p.mcpf.likelihood_floor},
                              std::pair{"min_baseline", &p.global.min_baseline},
                              std::pair{"max_translation_step", &p.max_translation_step},
                              std::pair{"max_rotation_step", &p.max_rotation_step}}) {
      if (root[key]) *field = root[key].as<double>();
    }
    if (root["motion_alpha"]) {
      const auto a = root["motion_alpha"].as<std::vector<double>>();
      if (a.size() != 12) throw fail("motion_alpha must have 12 numbers (3 x 4, row-major), got " + std::to_string(a.size()));
      for (int i = 0; i < 12; ++i) p.motion.alpha(i / 4, i % 4) = a[static_cast<std::size_t>(i)];
    }
    if (root["motion_sigma_min"]) {
      const auto s = root["motion_sigma_min"].as<std::vector<double>>();
      if (s.size() != 3) throw fail("motion_sigma_min must have 3 numbers");
      p.motion.sigma_min = Eigen::Vector3d(s[0], s[1], s[2]);
    }
    if (root["floor_map"]) config.floor_map = root["floor_map"].as<std::string>();
    if (root["use_coupling_error"]) config.use_coupling_error = root["use_coupling_error"].as<bool>();
    if (root["mcpf_particles"]) p.mcpf.particles = root["mcpf_particles"].as<int>();
    if (root["mcpf_use_no_tag"]) p.mcpf.use_no_tag = root["mcpf_use_no_tag"].as<bool>();
    if (root["qefir_horizon"]) p.qefir.horizon = root["qefir_horizon"].as<int>();
    if (root["qefir_length_unit"]) p.qefir.length_unit = root["qefir_length_unit"].as<double>();
    config.validate();
  } catch (const YAML::Exception& e) {
    throw fail(std::string("bad value: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  }
  return config;
}

}  // namespace rfid_floor_localizer
