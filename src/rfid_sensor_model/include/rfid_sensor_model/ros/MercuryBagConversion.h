// The offline twin of inventory_adapter (library rfid_sensor_model_ros): rewrites a bag whose reader topic
// carries Mercury API strings (std_msgs/String, one read each) into one with rfid_msgs/Inventory rounds,
// using the same InventoryGrouper, reads stamped with their bag time. Every other topic is copied as is.
#pragma once

#include <string>

#include "rfid_sensor_model/InventoryGrouper.h"

namespace rfid_sensor_model {

struct MercuryBagConversionOptions {
  std::string in, out;
  std::string input_topic = "/rfid/rfid_detect";
  std::string output_topic = "/rfid/inventory";
  bool copy_other_topics = true;
  InventoryGrouperParams grouper;
};

struct MercuryBagConversionReport {
  long long strings = 0, bad_strings = 0, rounds = 0, late_reads = 0, copied = 0;
};

// Throws std::runtime_error naming the bag on unreadable input or an input topic without messages.
MercuryBagConversionReport convertMercuryBag(const MercuryBagConversionOptions& options);

}  // namespace rfid_sensor_model
