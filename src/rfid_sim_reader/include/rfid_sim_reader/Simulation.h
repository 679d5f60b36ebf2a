// Runs a scenario in a world as fast as the CPU allows: ground-truth motion, odometry, the AMCL stand-in
// and the readers, and hands every sample to a sink in time order (the bag writer of generate_dataset,
// or a test). Deterministic for a seed.
#pragma once

#include "rfid_sim_reader/HfReader.h"
#include "rfid_sim_reader/BodyIncrement.h"
#include "rfid_sim_reader/PathFollower.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/SimulatedRobot.h"
#include "rfid_sim_reader/UhfReader.h"
#include "rfid_sim_reader/World.h"

#include <cstdint>

namespace rfid_sim_reader {

struct MapToOdomSample {
  double stamp = 0.0;
  Pose2 map_to_odom;
};

class SimulationSink {
 public:
  virtual ~SimulationSink() = default;
  virtual void odometry(const OdometrySample&) {}
  virtual void amcl(const AmclSample&) {}
  virtual void mapToOdom(const MapToOdomSample&) {}
  virtual void inventory(const SimInventory&) {}
  virtual void floorRead(const SimFloorRead&) {}
};

struct SimulationSummary {
  double start = 0.0;
  double end = 0.0;
  double distance = 0.0;  // true path length, m
  long odometry_samples = 0;
  long amcl_updates = 0;
  long inventories = 0;
  long reads = 0;
  long ghost_reads = 0;
  long floor_polls = 0;
  long floor_detections = 0;
  Pose2 final_truth;
  Pose2 final_odom;
};

class Simulation {
 public:
  Simulation(const World& world, const Scenario& scenario, std::uint64_t seed);
  SimulationSummary run(SimulationSink& sink);

 private:
  const World& world_;
  const Scenario& scenario_;
  std::uint64_t seed_;
};

// The environment seed of a world used by a scenario: the world's radio field is a property of the
// place (fixed by its name and the scenario's environment_seed), not of a run.
std::uint64_t environmentSeed(const World& world, const Scenario& scenario);

}  // namespace rfid_sim_reader
