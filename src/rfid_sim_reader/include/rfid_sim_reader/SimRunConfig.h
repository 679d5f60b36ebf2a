// What picks one simulated run: the scenario, the world and the seed. One table read by the simulator's
// nodes (private ROS parameters ~scenario, ~world, ~seed) and by its offline twin generate_dataset
// (--scenario, --world, --seed), so that a bag and a live run of the same seed are the same run.
#pragma once

#include <rfid_core/ParameterTable.h>

#include <cstdint>
#include <string>

namespace rfid_sim_reader {

struct SimRunConfig {
  std::string scenario;       // required: a name under scenarios/ or a file
  std::string world;          // "" = the scenario's world
  std::uint64_t seed = 0;     // ROS parameters are 32-bit integers: the range keeps node and twin alike

  rfid_core::ParameterTable table();
  // The three rows into a node's own table (a node reads one table: these and its own options).
  void addParameters(rfid_core::ParameterTable& t);
  // ParameterError naming the parameter (scenario missing, seed out of range).
  void validate() const;
};

}  // namespace rfid_sim_reader
