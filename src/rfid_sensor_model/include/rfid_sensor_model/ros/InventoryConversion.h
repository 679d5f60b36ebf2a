// rfid_msgs/Inventory <-> InventoryRound (library rfid_sensor_model_ros). Every node and offline twin that
// consumes inventories converts here, so that a malformed message is refused the same way everywhere.
#pragma once

#include <rfid_msgs/Inventory.h>

#include <string>

#include "rfid_sensor_model/InventoryRound.h"

namespace rfid_sensor_model {

// Checks and converts: the stamp is set, `antennas` is non-empty without empty or duplicate names, every
// read has a hex EPC (upper-cased here), an antenna from `antennas`, an RSS and phase that are finite or NaN
// and a finite frequency >= 0. A read stamp of zero becomes the round's stamp.
// Returns false and sets *error (if given) to the first problem found.
bool toInventoryRound(const rfid_msgs::Inventory& msg, InventoryRound& out, std::string* error = nullptr);
// The same, throwing std::invalid_argument.
InventoryRound toInventoryRound(const rfid_msgs::Inventory& msg);

// The reverse (for adapters, simulators of tests): no checks.
rfid_msgs::Inventory toInventoryMsg(const InventoryRound& round);

}  // namespace rfid_sensor_model
