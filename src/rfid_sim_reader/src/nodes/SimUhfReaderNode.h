// sim_uhf_reader: the scenario's UHF reader live. Antenna mounts come from tf (base_link -> antenna
// frame); the physics uses the true pose from /ground_truth/odom (never AMCL's). Publishes one
// rfid_msgs/Inventory per round on /rfid/inventory with the reader's round timing.
// Parameters: ~scenario (name|file, required), ~world (name|file, default: the scenario's), ~seed (0,
// [0, 2^31 - 1]); a wrong type, range or refused file stops the node naming the parameter (exit code 2).
#pragma once

#include <ros/ros.h>

#include <memory>

#include "NodeSetup.h"
#include "UhfRoundLoop.h"
#include "rfid_sim_reader/UhfReader.h"

namespace rfid_sim_reader {

class SimUhfReaderNode {
 public:
  SimUhfReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Publishes every round whose true poses are known until shutdown; returns the exit code.
  int run();

 private:
  SimReaderInputs in_;
  std::unique_ptr<UhfReader> reader_;
  ros::Publisher pub_;
  std::unique_ptr<UhfRoundLoop> rounds_;  // frames from the scenario, poses from tf
};

}  // namespace rfid_sim_reader
