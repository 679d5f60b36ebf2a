// sim_llrp_reader: the scenario's UHF reader served over LLRP (rfid_sim_reader::SimLlrpReader on
// ~bind_address:~port), so that a real LLRP driver (rfid_llrp's llrp_reader) can be run against the
// simulator. The rounds are sim_uhf_reader's (UhfRoundLoop: same start, antennas, draws): they are
// simulated whether or not a client listens, and reported while a client's ROSpec runs, so a client that
// is away loses exactly the rounds of its absence. Scenario antenna i is LLRP port i + 1.
// Parameters: ~scenario, ~world, ~seed as sim_uhf_reader; ~port (5084, [1, 65535]); ~bind_address
// (127.0.0.1); ~impinj (true: manufacturer 25882 with its extensions); ~inventory_topic ("": off; else
// the rounds are also published there as sim_uhf_reader would publish them, for comparisons).
#pragma once

#include <ros/ros.h>

#include <memory>
#include <string>

#include "NodeSetup.h"
#include "UhfRoundLoop.h"
#include "rfid_sim_reader/SimLlrpReader.h"
#include "rfid_sim_reader/UhfReader.h"

namespace rfid_sim_reader {

class SimLlrpReaderNode {
 public:
  // Reads the parameters and listens on ~bind_address:~port (a port that cannot be bound stops the node
  // naming ~port).
  SimLlrpReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Serves the LLRP client and simulates the rounds until shutdown; returns the exit code.
  int run();

 private:
  // Declared (so built) in this order: the parameters fill config_ and topic_, then in_ reads the run.
  SimLlrpReaderConfig config_;
  std::string topic_;                 // ~inventory_topic; empty: off
  SimRunConfig run_;
  SimReaderInputs in_;
  std::unique_ptr<UhfReader> reader_;
  std::unique_ptr<UhfRoundLoop> loop_;
  std::unique_ptr<SimLlrpReader> server_;
  ros::Publisher pub_;
};

}  // namespace rfid_sim_reader
