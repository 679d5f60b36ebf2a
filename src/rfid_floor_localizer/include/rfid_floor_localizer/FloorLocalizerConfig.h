// Everything the node and the offline twin configure: the floor localizer component's one parameter table.
// The node reads its private parameters through it, the offline twin localize_floor reads
// config/floor_localizer.yaml (--config) and flags of the same names through it, and scripts/param_tables.py
// renders the README and that file from it: one default and one range per parameter.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_core/ParameterTable.h"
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
  double particles_period = 0.1;      // s of message time
  bool publish_tf = true;
  double transform_tolerance = 0.1;   // s
  double marker_period = 0.0;         // s (wall); 0: latched once
  double antenna_tf_timeout = 3.0;    // s (wall)
  double future_tolerance = 0.5;      // s: inputs stamped further ahead of the clock are dropped

  rfid_sensor_model::DetectionArea detectionArea() const;
  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // The table's ranges, then what one entry alone cannot say (primary among the estimators, a polygon of
  // at least 3 vertices). Throws std::invalid_argument naming the key and what is allowed.
  void validate() const;
};

// Overrides `config` with the keys present in `path`; an unknown or repeated key, a value of the wrong
// type, a non-finite number, a list of the wrong size or a value out of range is an error (a typo must not
// silently fall back to a default). Throws rfid_core::ConfigError "<path>:<line>: <problem>".
FloorLocalizerConfig loadFloorLocalizerConfig(const std::string& path, FloorLocalizerConfig config = {});

}  // namespace rfid_floor_localizer
