// The inventory_adapter node's one parameter table: how Mercury API read strings are grouped into rounds
// (InventoryGrouperParams) plus the node's own settings (RSSI plausibility, reader clock check, topics).
// scripts/param_tables.py renders the README and config/inventory_adapter.yaml from it.
#pragma once

#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_sensor_model/InventoryGrouper.h"

namespace rfid_sensor_model {

struct InventoryAdapterConfig {
  InventoryAdapterConfig() { grouper.reader = "thingmagic_mercury"; }

  std::string format = "mercury";  // the input's string format (only Mercury API strings so far)
  InventoryGrouperParams grouper;
  double min_rssi = -150.0;         // dBm; reads outside [min_rssi, max_rssi] are refused as bad_rssi
  double max_rssi = 30.0;
  bool check_reader_clock = true;
  double max_clock_skew = 5.0;      // s
  int clock_reanchor_reads = 20;
  double time_jump_tolerance = 1.0;  // s
  int max_reads_before_clock = 1000;
  double diagnostics_period = 1.0;  // s
  std::string input_topic = "rfid/rfid_detect";  // relative: resolved in the node's namespace
  std::string output_topic = "rfid/inventory";

  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // The table's ranges, then max_rssi > min_rssi and distinct antenna frames. Throws std::invalid_argument.
  void validate() const;
};

}  // namespace rfid_sensor_model
