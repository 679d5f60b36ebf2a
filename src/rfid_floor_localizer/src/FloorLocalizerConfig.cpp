#include "rfid_floor_localizer/FloorLocalizerConfig.h"

#include <yaml-cpp/yaml.h>

#include "YamlFields.h"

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
  pipeline.validate();
  auto range = [](const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      throw std::invalid_argument(std::string(key) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                  "] s, got " + std::to_string(v));
    }
  };
  range("particles_period", particles_period, 0.0, 60.0);
  range("transform_tolerance", transform_tolerance, 0.0, 10.0);
  range("marker_period", marker_period, 0.0, 3600.0);
  range("antenna_tf_timeout", antenna_tf_timeout, 0.0, 600.0);
  range("future_tolerance", future_tolerance, 0.0, 3600.0);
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
  const YamlFields yaml(path);
  const YAML::Node root = yaml.load();
  if (root.IsNull()) return config;
  FloorLocalizerParams& p = config.localizer;
  yaml.checkKeys(root, "",
                 {"estimators", "primary", "seed", "floor_map", "detection_radius", "detection_polygon", "antenna_frame",
                  "base_frame", "odom_frame", "map_frame", "latency", "tag_placement_sigma", "detection_probability",
                  "edge_sigma_min", "motion_alpha", "motion_sigma_min", "mcpf_particles", "mcpf_resample_threshold",
                  "mcpf_likelihood_floor", "mcpf_use_no_tag", "qefir_horizon", "qefir_length_unit", "min_baseline",
                  "max_translation_step", "max_rotation_step", "use_coupling_error", "reorder_delay",
                  "time_jump_tolerance", "publish_particles", "publish_tf", "marker_period", "particles_period",
                  "antenna_tf_timeout", "transform_tolerance", "future_tolerance"});
  if (const YAML::Node e = root["estimators"]) {
    if (e.IsSequence()) {
      p.estimators.clear();
      for (std::size_t i = 0; i < e.size(); ++i) p.estimators.push_back(yaml.string(e[i], "estimators[" + std::to_string(i) + "]"));
    } else {
      p.estimators = splitEstimatorList(yaml.string(e, "estimators"));
    }
  }
  if (root["primary"]) config.primary = yaml.string(root["primary"], "primary");
  if (root["seed"]) p.mcpf.seed = static_cast<std::uint64_t>(yaml.integer(root["seed"], "seed", 0, 2147483647));
  if (root["detection_radius"]) config.detection_radius = yaml.finite(root["detection_radius"], "detection_radius");
  if (const YAML::Node poly = root["detection_polygon"]) {
    if (!poly.IsSequence()) yaml.fail("detection_polygon", poly, "must be [] or a list of [x, y] vertices");
    config.detection_polygon.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto v = yaml.finiteSequence(poly[i], "detection_polygon[" + std::to_string(i) + "]", 2, 2);
      config.detection_polygon.emplace_back(v[0], v[1]);
    }
  }
  for (auto [key, field] : {std::pair{"antenna_frame", &config.antenna_frame}, std::pair{"base_frame", &config.base_frame},
                            std::pair{"odom_frame", &config.odom_frame}, std::pair{"map_frame", &config.map_frame},
                            std::pair{"floor_map", &config.floor_map}}) {
    if (root[key]) *field = yaml.string(root[key], key);
  }
  for (auto [key, field] : {std::pair{"latency", &p.measurement.latency},
                            std::pair{"tag_placement_sigma", &p.measurement.tag_placement_sigma},
                            std::pair{"detection_probability", &p.measurement.detection_probability},
                            std::pair{"edge_sigma_min", &p.measurement.edge_sigma_min},
                            std::pair{"mcpf_resample_threshold", &p.mcpf.resample_threshold},
                            std::pair{"mcpf_likelihood_floor", &p.mcpf.likelihood_floor},
                            std::pair{"qefir_length_unit", &p.qefir.length_unit},
                            std::pair{"min_baseline", &p.global.min_baseline},
                            std::pair{"max_translation_step", &p.max_translation_step},
                            std::pair{"max_rotation_step", &p.max_rotation_step},
                            std::pair{"reorder_delay", &config.pipeline.reorder_delay},
                            std::pair{"time_jump_tolerance", &config.pipeline.time_jump_tolerance},
                            std::pair{"particles_period", &config.particles_period},
                            std::pair{"transform_tolerance", &config.transform_tolerance},
                            std::pair{"marker_period", &config.marker_period},
                            std::pair{"antenna_tf_timeout", &config.antenna_tf_timeout},
                            std::pair{"future_tolerance", &config.future_tolerance}}) {
    if (root[key]) *field = yaml.finite(root[key], key);
  }
  for (auto [key, field] : {std::pair{"use_coupling_error", &config.use_coupling_error},
                            std::pair{"mcpf_use_no_tag", &p.mcpf.use_no_tag},
                            std::pair{"publish_particles", &config.publish_particles},
                            std::pair{"publish_tf", &config.publish_tf}}) {
    if (root[key]) *field = yaml.boolean(root[key], key);
  }
  if (root["motion_alpha"]) {
    const auto a = yaml.finiteSequence(root["motion_alpha"], "motion_alpha", 12, 12);
    for (int i = 0; i < 12; ++i) p.motion.alpha(i / 4, i % 4) = a[static_cast<std::size_t>(i)];
  }
  if (root["motion_sigma_min"]) {
    const auto v = yaml.finiteSequence(root["motion_sigma_min"], "motion_sigma_min", 3, 3);
    p.motion.sigma_min = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (root["mcpf_particles"]) p.mcpf.particles = static_cast<int>(yaml.integer(root["mcpf_particles"], "mcpf_particles", 10, 1000000));
  if (root["qefir_horizon"]) p.qefir.horizon = static_cast<int>(yaml.integer(root["qefir_horizon"], "qefir_horizon", 2, 100000));
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    yaml.fail(e.what());
  }
  return config;
}

}  // namespace rfid_floor_localizer
