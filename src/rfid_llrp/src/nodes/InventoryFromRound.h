// A round of the LLRP reader -> rfid_msgs/Inventory (library rfid_llrp_ros; the node and the benchmark).
#pragma once

#include "rfid_llrp/RoundAssembler.h"

#include <rfid_msgs/Inventory.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_llrp {

struct AntennaFrame {
  std::uint16_t port = 0;
  std::string frame;
};

// header.stamp = end of the round, reads[].stamp = first seen (0 if the reader gave no time), both as
// reader time (s) + offset_s; antennas = the frames of `antennas` in query order. Reads from a port not in
// `antennas` are left out and counted in `unknown_port`, reads with an empty EPC (EPCData of 0 bits) in
// `empty_epc`.
void toInventory(const Round& round, const std::vector<AntennaFrame>& antennas, const std::string& base_frame,
                 const std::string& reader, float tx_power_dbm, double offset_s, rfid_msgs::Inventory& out,
                 std::size_t& unknown_port, std::size_t& empty_epc);

}  // namespace rfid_llrp
