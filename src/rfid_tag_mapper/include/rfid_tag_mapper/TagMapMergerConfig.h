// The tag_map_merger node's one parameter table (rfid_core::ParameterTable): the node reads its private
// parameters through it and prints it with --print-parameters, and scripts/param_tables.py writes
// config/tag_map_merger.yaml and the README rows from it: one default and one range per parameter.
#pragma once

#include <string>
#include <vector>

#include <rfid_core/ParameterTable.h>

namespace rfid_tag_mapper {

struct TagMapMergerConfig {
  int shards = 1;
  std::string shard_topic = "rfid/shard_{i}/tag_map";  // {i}: the shard index
  std::string map_frame = "map";
  double publish_rate = 1.0;        // Hz (wall)
  std::string zones_file;           // "" = no zones
  double stale_after = 600.0;       // s
  std::string marker_frame = "base_link";
  int marker_nearest = 200;
  std::vector<std::string> marker_epcs;
  double marker_sigma = 2.0;
  double cloud_sd_good = 0.5;       // m
  double cloud_sd_bad = 1.5;        // m
  double diagnostics_period = 1.0;  // s (wall)

  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // The table's ranges, then what one entry alone cannot say (shard_topic without {i} for several shards,
  // cloud_sd_bad not above cloud_sd_good): rfid_core::ParameterError naming the parameter.
  void validate() const;
};

}  // namespace rfid_tag_mapper
