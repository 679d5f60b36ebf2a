// Everything the node and the offline twin configure, with the defaults of the core structs. The offline
// twin reads it from a YAML file with the same keys as the node's private parameters
// (config/floor_localizer.yaml documents every key), so both doors run the same configuration.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorLocalizer.h"
#include "rfid_floor_localizer/FloorPipeline.h"
#include "rfid_sensor_model/DetectionArea.h"

namespace rfid_floor_localizer {

struct FloorLocalizerConfig {
  FloorLocalizerParams localizer;
  FloorPipelineParams pipeline;                // reorder_delay, time_jump_tolerance
  std::string primary = "qefir";               // estimator behind tf map -> odom
  double detection_radius = 0.1;               // m, circle; ignored when detection_polygon is set
  std::vector<Eigen::Vector2d> detection_polygon;  // antenna frame, m
  std::string antenna_frame = "rfid_antenna_floor";
  std::string base_frame = "base_link";
  std::string odom_frame = "odom";
  std::string map_frame = "map";
  std::string floor_map;              // floor map YAML (FloorMap::loadYaml)
  bool use_coupling_error = true;     // take Δφ_e from /odom_coupling_error when it is published
  // Node only (the offline twin checks but ignores them).
  bool publish_particles = true;
  double particles_period = 0.1;      // s of message time, [0, 60]
  bool publish_tf = true;
  double transform_tolerance = 0.1;   // s, [0, 10]
  double marker_period = 0.0;         // s (wall), [0, 3600]; 0: latched once
  double antenna_tf_timeout = 3.0;    // s (wall), [0, 600]
  double future_tolerance = 0.5;      // s, [0, 3600]: inputs stamped further ahead of the clock are dropped

  rfid_sensor_model::DetectionArea detectionArea() const;
  // Throws std::invalid_argument naming the key and the allowed range.
  void validate() const;
};

// Overrides the defaults with the keys present in `path`; an unknown or repeated key, a value of the wrong
// type, a non-finite number, a list of the wrong size or a value out of range is an error (a typo must not
// silently fall back to a default). Throws std::runtime_error "<path>: <key> (line n): <problem>".
FloorLocalizerConfig loadFloorLocalizerConfig(const std::string& path, FloorLocalizerConfig config = {});

// "mcpf,qekf" -> {"mcpf", "qekf"} (whitespace ignored).
std::vector<std::string> splitEstimatorList(const std::string& list);

}  // namespace rfid_floor_localizer
