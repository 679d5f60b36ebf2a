// The HF floor reader (KTS SRR1356 at 15 mm above a NaviFloor, Heß & Röhrig Sect. 5.1-5.2): a tag is
// detected when its true position lies inside the circle of radius R around the antenna origin projected
// on the floor; true positions are the nominal grid plus placement noise (production tolerance and
// installation, fixed per environment); the reader polls periodically and the host receives the result
// after a latency. No RSS, no false positives (HF range is too short for them).
#pragma once

#include "rfid_sim_reader/ParameterTable.h"
#include "rfid_sim_reader/Random.h"
#include "rfid_sim_reader/TagGrid.h"
#include "rfid_sim_reader/World.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct HfReaderParams {
  std::string model = "kts_srr1356";
  double radius_m = 0.100;              // Heß & Röhrig: R = 100 mm at 15 mm antenna height
  double poll_period_s = 0.030;         // ISO 15693 single-slot inventory ~20-30 ms (chosen)
  double latency_s = 0.010;             // serial transfer + reader processing (chosen)
  double latency_jitter_s = 0.005;      // uniform +- (chosen)
  double detection_probability = 0.99;  // "nearly 1" inside the area (Heß & Röhrig Eq. 3)
  double placement_sigma_m = 0.003;     // tag placement noise per axis (production/installation)

  ParameterTable table();
  void validate() { table().validate(); }
};

HfReaderParams hfReaderPreset(const std::string& name);

struct SimFloorRead {
  double sample_time = 0.0;  // when the field was sampled (true pose time)
  double stamp = 0.0;        // when the host got it (message stamp)
  bool detected = false;
  std::string epc;
};

class HfReader {
 public:
  HfReader(HfReaderParams params, const World& world, std::uint64_t environment_seed, std::uint64_t run_seed);
  // Samples the field with the antenna at `antenna` (map frame) at time t.
  SimFloorRead poll(double t, const Eigen::Isometry3d& antenna);
  const Eigen::Vector3d& truePosition(std::size_t tag) const { return true_positions_[tag]; }
  const HfReaderParams& params() const { return params_; }

 private:
  HfReaderParams params_;
  const World& world_;
  std::vector<Eigen::Vector3d> true_positions_;
  std::unique_ptr<TagGrid> grid_;
  Random rng_;
  std::vector<std::size_t> candidates_;
};

}  // namespace rfid_sim_reader
