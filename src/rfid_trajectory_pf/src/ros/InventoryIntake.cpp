#include "rfid_trajectory_pf/ros/InventoryIntake.h"

#include <algorithm>

#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_trajectory_pf {

bool intakeInventory(const rfid_msgs::Inventory& msg, rfid_sensor_model::InventoryRound& out,
                     InventoryIntakeCounters& counters, std::string* error) {
  if (rfid_sensor_model::toInventoryRound(msg, out, error)) {
    ++counters.accepted;
    return true;
  }
  rfid_msgs::Inventory kept = msg;
  kept.reads.clear();
  for (const auto& read : msg.reads) {
    if (std::find(msg.antennas.begin(), msg.antennas.end(), read.antenna) != msg.antennas.end())
      kept.reads.push_back(read);
  }
  const std::size_t dropped = msg.reads.size() - kept.reads.size();
  if (dropped > 0 && rfid_sensor_model::toInventoryRound(kept, out, error)) {
    ++counters.repaired;
    counters.dropped_reads += dropped;
    return true;
  }
  ++counters.rejected;
  return false;
}

}  // namespace rfid_trajectory_pf
