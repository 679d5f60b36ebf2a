// rfid_msgs/Inventory → InventoryRound for the node and the offline twin (library rfid_trajectory_pf_ros).
// rfid_sensor_model's conversion refuses a whole round for one read from an antenna the round did not
// query; a fingerprint is still worth its other reads, so such reads are dropped (and counted) and the
// rest of the round is kept.
#pragma once

#include <rfid_msgs/Inventory.h>

#include <cstddef>
#include <string>

#include "rfid_sensor_model/InventoryRound.h"

namespace rfid_trajectory_pf {

struct InventoryIntakeCounters {
  std::size_t accepted = 0;
  std::size_t repaired = 0;      // accepted after dropping reads from unqueried antennas
  std::size_t rejected = 0;      // still malformed
  std::size_t dropped_reads = 0;
};

// False (and *error set) if the round is rejected.
bool intakeInventory(const rfid_msgs::Inventory& msg, rfid_sensor_model::InventoryRound& out,
                     InventoryIntakeCounters& counters, std::string* error = nullptr);

}  // namespace rfid_trajectory_pf
