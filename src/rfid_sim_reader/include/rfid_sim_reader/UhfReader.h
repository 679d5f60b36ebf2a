// The UHF reader model: monostatic passive backscatter with a forward link (the tag powers up when the
// incident power exceeds its sensitivity) and a reverse link (the reply must exceed the reader's
// sensitivity), Friis free-space loss at the carrier, a patch antenna pattern, the tag's dipole pattern,
// polarization and mounting losses, attenuating obstacles, a deterministic shadowing field per tag, fast
// fading and measurement noise per read, Gen2 collision misses that grow with the tags in the field, a
// read capacity per dwell, rare ghost reads and the reader's round timing. Nothing here knows about any
// estimator's model.
#pragma once

#include "rfid_sim_reader/ChannelHopper.h"
#include "rfid_sim_reader/PatchAntennaPattern.h"
#include "rfid_sim_reader/Random.h"
#include "rfid_sim_reader/ShadowingField.h"
#include "rfid_sim_reader/TagGrid.h"
#include "rfid_sim_reader/UhfReaderParams.h"
#include "rfid_sim_reader/World.h"

#include <Eigen/Geometry>

#include <complex>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct SimTagRead {
  std::string epc;
  int antenna = 0;  // index into the round's antenna list of the scenario
  double rssi_dbm = 0.0;  // NaN if the reader reports none
  double phase_rad = 0.0;  // NaN if none
  double frequency_hz = 0.0;
  double stamp = 0.0;
  bool ghost = false;  // ground-truth flag only (not published)
};

struct SimInventory {
  double start = 0.0;
  double stamp = 0.0;  // end of the round
  std::vector<int> antennas;
  std::vector<SimTagRead> reads;
  double tx_power_dbm = 0.0;
  int powered = 0;  // tag-antenna pairs whose forward link was closed (ground truth, not published)
};

// Mean link of one tag from one antenna pose, without fading (for tests and plots).
struct LinkBudget {
  double distance_m = 0.0;
  double path_gain_db = 0.0;      // one way, antenna port excluded (direct + diffuse)
  double direct_gain_db = 0.0;    // one way, the direct path alone (before obstacles)
  double direct_obstructed_db = 0.0;  // one way, the direct path after obstacles
  double diffuse_db = -400.0;     // one way, the diffuse field (with the tag's mounting loss)
  double tag_power_dbm = 0.0;     // incident at the chip
  double reply_power_dbm = 0.0;   // at the reader's receiver
};

class UhfReader {
 public:
  using AntennaPose = std::function<Eigen::Isometry3d(int antenna, double time)>;

  // environment_seed fixes the world's radio properties (shadowing, tag orientation and mounting);
  // run_seed the per-read randomness.
  UhfReader(UhfReaderParams params, const World& world, std::uint64_t environment_seed, std::uint64_t run_seed);

  // Runs one inventory round over `antennas` starting at `start`; antenna_pose(a, t) is map->antenna a.
  SimInventory inventoryRound(double start, const std::vector<int>& antennas, const AntennaPose& antenna_pose);

  LinkBudget link(std::size_t tag, const Eigen::Isometry3d& antenna, double frequency_hz, bool with_shadowing = true) const;
  // Largest distance at which any tag could still power up (3 sigma of shadowing and fading).
  double maxRange() const { return max_range_; }
  const UhfReaderParams& params() const { return params_; }
  const Eigen::Vector3d& dipoleAxis(std::size_t tag) const { return axis_[tag]; }
  // The noiseless reported phase before the modulo (rad): 4 pi f d / c, bent by the diffuse field when
  // phase_multipath is on, plus the tag's and the (antenna, channel) offsets.
  double meanPhase(std::size_t tag, int antenna, const Eigen::Isometry3d& pose, double frequency_hz) const;
  // One way channel of the tag seen from the antenna position: direct path + diffuse plane waves
  // (amplitudes from the RSS model's direct and diffuse gains; no offsets).
  std::complex<double> channelPhasor(std::size_t tag, const Eigen::Isometry3d& pose, double frequency_hz) const;
  // The phase offset of one antenna port on one channel (cables, filters, the receiver's chain):
  // fixed per environment seed, uniform in [0, 2 pi).
  double antennaChannelOffset(int antenna, double frequency_hz) const;
  double tagPhaseOffset(std::size_t tag) const { return phase_offset_[tag]; }
  const ChannelHopper& hopper() const { return hopper_; }

 private:
  void dwell(int antenna, const Eigen::Isometry3d& pose, double t0, double duration, double frequency,
             SimInventory& out);
  double diffuseGainDb(double distance) const;
  double obstacleLossDb(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // Antenna and tag patterns, losses and path loss (no obstacles, no shadowing; powers not set).
  LinkBudget freeLink(std::size_t tag, const Eigen::Isometry3d& antenna, double frequency) const;
  // Adds obstacles and shadowing and sets the powers.
  void completeLink(std::size_t tag, const Eigen::Isometry3d& antenna, bool with_shadowing, LinkBudget& b) const;

  UhfReaderParams params_;
  const World& world_;
  PatchAntennaPattern pattern_;
  ShadowingField shadowing_;
  std::vector<Eigen::Vector3d> axis_;
  std::vector<double> mounting_loss_;
  std::vector<double> phase_offset_;
  // Diffuse field per tag: kMultipathWaves plane waves (unit direction, phase), tags one after the other.
  std::vector<Eigen::Vector4d> multipath_waves_;
  std::uint64_t environment_seed_;
  mutable std::map<std::pair<int, long long>, double> channel_offsets_;
  ChannelHopper hopper_;
  std::unique_ptr<TagGrid> grid_;
  Random rng_;
  double max_range_ = 0.0;
  std::vector<std::size_t> candidates_;
};

}  // namespace rfid_sim_reader
