// sim_hf_reader: the scenario's HF floor reader live. The antenna mount comes from tf (base_link ->
// rfid_antenna_floor); the physics uses the true pose from /ground_truth/odom. Publishes one
// rfid_msgs/Inventory per poll on /rfid/floor_reads (0 or 1 read), stamped when the host receives it.
// Parameters: ~scenario (name|file, required), ~world (name|file, default: the scenario's), ~seed (0,
// [0, 2^31 - 1]); a wrong type, range or refused file stops the node naming the parameter (exit code 2).
#pragma once

#include <ros/ros.h>

#include <deque>
#include <memory>

#include "NodeSetup.h"
#include "rfid_sim_reader/HfReader.h"

namespace rfid_sim_reader {

class SimHfReaderNode {
 public:
  SimHfReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Polls at the reader's period along the true poses and publishes each poll when the host would receive
  // it, until shutdown; returns the exit code.
  int run();

 private:
  SimReaderInputs in_;
  std::unique_ptr<HfReader> reader_;
  ros::Publisher pub_;
  AntennaMount mount_;
  bool have_mount_ = false;
  double next_poll_ = -1.0;
  std::deque<SimFloorRead> pending_;  // sampled, not yet arrived at the host
};

}  // namespace rfid_sim_reader
