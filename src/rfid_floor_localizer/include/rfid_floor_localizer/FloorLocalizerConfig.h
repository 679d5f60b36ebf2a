// Everything the node and the offline twin configure, with the defaults of the core structs. The offline
// twin reads it from a YAML file with the same keys as the node's private parameters
// (config/floor_localizer.yaml documents every key), so both doors run the same configuration.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorLocalizer.h"
#include "rfid_sensor_model/DetectionArea.h"

namespace rfid_floor_localizer {

struct FloorLocalizerConfig {
  FloorLocalizerParams localizer;
  std::string primary = "qefir";               // estimator behind tf map -> odom
  double detection_radius = 0.1;               // m, circle; ignored when detection_polygon is set
  std::vector<Eigen::Vector2d> detection_polygon;  // antenna frame, m
  std::string antenna_frame = "rfid_antenna_floor";
  std::string base_frame = "base_link";
  std::string odom_frame = "odom";
  std::string map_frame = "map";
  std::string floor_map;              // floor map YAML (FloorMap::loadYaml)
  bool use_coupling_error = true;     // take Δφ_e from /odom_coupling_error when it is published

  rfid_sensor_model::DetectionArea detectionArea() const;
  // Throws std::invalid_argument naming the key and the allowed range.
  void validate() const;
};

// Overrides the defaults with the keys present in `path`; an unknown key is an error (a typo must not
// silently fall back to a default). Throws std::runtime_error "config <path>: <problem>".
FloorLocalizerConfig loadFloorLocalizerConfig(const std::string& path, FloorLocalizerConfig config = {});

// "mcpf,qekf" -> {"mcpf", "qekf"} (whitespace ignored).
std::vector<std::string> splitEstimatorList(const std::string& list);

}  // namespace rfid_floor_localizer
