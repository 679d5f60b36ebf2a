// rfid_msgs/Inventory <-> InventoryRound (library rfid_sensor_model_ros). Every node and offline twin that
// consumes inventories converts here, so that a malformed message is refused the same way everywhere.
//
// The intake policy of every consumer (tag mapper, trajectory filter, floor localizer, and their twins) is
// this one: a round that breaks the message contract is refused whole and counted, never repaired. A read
// from an antenna the round does not list makes the round contradict itself, and `antennas` is what a
// consumer takes as the antennas that were queried and did not see a tag (the tag mapper's misses), so
// no part of such a round is trusted; dropping the odd read and keeping the rest would turn a driver's bug
// into evidence. Well-formed streams never lose a round to this: the drivers drop reads from a port they
// do not know before publishing (llrp_reader, inventory_adapter), and the simulator lists every antenna it
// queries. What lies within the contract but not within a consumer's use (an antenna without a model, a
// NaN RSS, a stamp out of order or far from the clock) is the consumer's to judge, read by read or round by
// round, and is counted there.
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
