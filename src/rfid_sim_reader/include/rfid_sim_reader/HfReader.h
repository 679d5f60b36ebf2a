// The HF floor reader (KTS SRR1356 at 15 mm above a NaviFloor, Heß & Röhrig Sect. 5.1-5.2): a tag is
// detected when its true position lies inside the reader's field on the floor: a circle of radius R_i
// (R = 100 mm nominal, spread per tag: inlay and coupling tolerance) around the field centre, which sits
// off the antenna frame's origin (mounting offset, drawn per environment) and is stretched and shifted
// along the antenna's x axis by a tilt; true tag positions are the nominal grid plus placement noise. An
// ISO 15693 transaction takes read_time_s: the tag must be inside the field at its start and at its end,
// so reads are missed, and the read area shrinks, the faster the robot passes. The reader polls
// periodically, the host receives the result after a latency, and a result is now and then delivered
// twice (duplicate reads). No RSS, no false positives (HF range is too short for them).
#pragma once

#include "rfid_core/ParameterTable.h"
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
  double radius_sigma_m = 0.005;        // per-tag spread of the detection radius
  double mount_offset_sigma_m = 0.005;  // field centre vs the antenna frame, per axis, per environment
  double tilt_deg = 2.0;                // antenna tilt about its y axis (stretches the field along x)
  double mount_height_m = 0.015;        // antenna above the floor (tilt shifts the centre by h tan(tilt))
  double read_time_s = 0.015;           // ISO 15693 transaction: the tag must stay in the field this long
  double duplicate_probability = 0.01;  // a result delivered twice

  rfid_core::ParameterTable table();
  void validate();  // throws rfid_core::ConfigError
};

HfReaderParams hfReaderPreset(const std::string& name);

struct SimFloorRead {
  double sample_time = 0.0;  // when the field was sampled (true pose time)
  double stamp = 0.0;        // when the host got it (message stamp)
  bool detected = false;
  std::string epc;
  bool duplicate = false;  // the host receives this result twice (the copy 1 ms later)
};

class HfReader {
 public:
  HfReader(HfReaderParams params, const World& world, std::uint64_t environment_seed, std::uint64_t run_seed);
  // Samples the field with the antenna at `antenna` (map frame) at time t; `antenna_before` is the
  // antenna read_time_s earlier (the transaction's start; the same pose at a standstill).
  SimFloorRead poll(double t, const Eigen::Isometry3d& antenna, const Eigen::Isometry3d& antenna_before);
  SimFloorRead poll(double t, const Eigen::Isometry3d& antenna) { return poll(t, antenna, antenna); }
  // Whether tag i's true position lies inside the field of an antenna at `antenna`.
  bool insideField(std::size_t tag, const Eigen::Isometry3d& antenna) const;
  double radius(std::size_t tag) const { return radius_[tag]; }
  const Eigen::Vector3d& truePosition(std::size_t tag) const { return true_positions_[tag]; }
  const HfReaderParams& params() const { return params_; }

 private:
  HfReaderParams params_;
  const World& world_;
  std::vector<Eigen::Vector3d> true_positions_;
  std::vector<double> radius_;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();  // field centre in the antenna frame (x, y on the floor)
  std::unique_ptr<TagGrid> grid_;
  Random rng_;
  std::vector<std::size_t> candidates_;
};

}  // namespace rfid_sim_reader
