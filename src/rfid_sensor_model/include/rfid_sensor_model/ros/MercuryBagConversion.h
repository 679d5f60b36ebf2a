// The offline twin of inventory_adapter (library rfid_sensor_model_ros): rewrites a bag whose reader topic
// carries Mercury API strings (std_msgs/String, one read each) into one with rfid_msgs/Inventory rounds,
// using the same InventoryGrouper, reads stamped with their bag time, and the same refusals as the node
// (counted per kind with the node's /diagnostics names). Every other topic is copied as is.
#pragma once

#include <string>

#include "rfid_core/DropCounters.h"
#include "rfid_sensor_model/InventoryGrouper.h"

namespace rfid_sensor_model {

struct MercuryBagConversionOptions {
  std::string in, out;
  std::string input_topic = "/rfid/rfid_detect";
  std::string output_topic = "/rfid/inventory";
  bool copy_other_topics = true;
  InventoryGrouperParams grouper;
  // As the node's parameters of the same names.
  double min_rssi = -150.0, max_rssi = 30.0;
  bool check_reader_clock = true;
  double max_clock_skew = 5.0;
  int clock_reanchor_reads = 20;
};

struct MercuryBagConversionReport {
  long long strings = 0, bad_strings = 0, rounds = 0, late_reads = 0, copied = 0;
  // bad_strings by kind: malformed_string, bad_rssi, unknown_antenna_port, read_from_past, read_from_future.
  rfid_core::DropCounters drops;
};

// Throws std::runtime_error naming the bag on unreadable input or an input topic without messages.
MercuryBagConversionReport convertMercuryBag(const MercuryBagConversionOptions& options);

}  // namespace rfid_sensor_model
