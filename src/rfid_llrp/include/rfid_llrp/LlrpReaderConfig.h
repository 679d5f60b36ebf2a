// The llrp_reader node's one parameter table: the LLRP session (LlrpClientConfig) plus the node's own
// settings (antenna frames, reader clock check, output). scripts/param_tables.py renders the README and
// config/llrp_reader.yaml from it; the node reads the ROS parameters through it.
#pragma once

#include <string>
#include <vector>

#include "rfid_core/ParameterTable.h"
#include "rfid_llrp/LlrpClient.h"

namespace rfid_llrp {

struct LlrpReaderConfig {
  LlrpReaderConfig();

  LlrpClientConfig client;  // host (required), timeouts, ROSpec settings
  int port = kDefaultPort;
  int rospec_id = 1;
  std::vector<int> antenna_ports{1};                      // queried in this order in every round
  std::vector<std::string> antenna_frames{"rfid_antenna"};  // one tf frame per port
  double tx_power = 0.0;           // dBm; 0 = the reader's highest
  std::string clock = "offset";    // offset: reader time mapped to host time; reader: reader time as is
  double max_clock_skew = 5.0;     // s
  int clock_reanchor_rounds = 20;
  std::string base_frame = "base_link";
  std::string reader = "llrp_reader";
  std::string output_topic = "rfid/inventory";  // relative: resolved in the node's namespace
  double diagnostics_period = 1.0;  // s

  // Binds to this object's fields: keep the object alive and in place while the table is used.
  rfid_core::ParameterTable table();
  // The table's ranges, then what one entry alone cannot say (one frame per port, no port twice,
  // reconnect_max >= reconnect_min, a host). Throws std::invalid_argument naming the parameter.
  void validate() const;
  // The session configuration these settings describe (antenna ports, tx power NaN for "highest").
  LlrpClientConfig clientConfig() const;
};

}  // namespace rfid_llrp
