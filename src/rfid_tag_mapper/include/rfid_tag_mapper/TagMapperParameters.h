// Every parameter of the tag mapper, node and offline twin alike, as one rfid_core::ParameterTable: name,
// type, allowed range and meaning (unit first). The defaults are the member initializers of the structs the
// table binds to (TagMapperParams and its parts, TagMapperPipelineParams, TagMapperOutputParams); a range is
// written once, in the table. The node reads its ROS parameters through the table (rfid_core::readConfig)
// and prints it with --print-parameters, map_tags reads the same keys from --config and as flags, and
// scripts/param_tables.py writes config/tag_mapper.yaml and the README rows from the printed table.
#pragma once

#include <string>
#include <vector>

#include <rfid_core/ParameterTable.h>

#include "rfid_tag_mapper/TagMapper.h"
#include "rfid_tag_mapper/TagMapperPipeline.h"

namespace rfid_tag_mapper {

// What only the node uses (the offline twin checks these but ignores them).
struct TagMapperOutputParams {
  std::string model_file;                        // antenna model YAML (required)
  std::string map_file;                          // autosave / resume file; "" = off
  double publish_rate = 1.0;                     // Hz
  std::vector<std::string> particle_tags{"*"};   // ["*"] = all, [] = none
  int particles_max_points = 50000;
  double marker_sigma = 2.0;                     // standard deviations spanned by a covariance ellipsoid
  double autosave_period = 30.0;                 // s of wall time; 0 = off
  bool resume = true;
  double diagnostics_period = 1.0;               // s of wall time
};

struct TagMapperParameters {
  TagMapperParams mapper;
  TagMapperPipelineParams pipeline;
  TagMapperOutputParams outputs;
  // Set when the table stores `particles` from any source (a file, a ROS parameter, a flag). Until then
  // `particles` follows `dims`: its default for "3", 1000 for "2" (the paper's 2D filter).
  bool particles_given = false;

  // Nested names use '/' ("kld/delta": key delta of the YAML map kld, ROS ~kld/delta, flag --kld-delta).
  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // The table's ranges, then what one entry alone cannot say (z_max < z_min, shard_index >= shard_count,
  // ...): rfid_core::ParameterError naming the parameter; the core's own checks (std::invalid_argument).
  void validate() const;
};

// Overrides `p` with the keys present in the YAML file (nested maps for '/' names); an unknown key, a value
// of the wrong type or out of its range is refused with file:line (rfid_core::ConfigError). Does not run
// validate(): flags may still follow.
void loadTagMapperParameters(const std::string& path, TagMapperParameters& p);

}  // namespace rfid_tag_mapper
