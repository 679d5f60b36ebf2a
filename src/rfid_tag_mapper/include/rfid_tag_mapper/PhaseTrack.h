// The recent phase reads of one tag, per (antenna, channel), and the pairs they form (issue 16). Phase is only
// comparable between reads of the same antenna on the same channel (the offsets of cable, antenna and channel
// differ), and only over short baselines: the measurement on the L-CAS recording (AMCL poses) found
// the phase change matches 4 pi dd / lambda with a median residual of 0.44 rad at <= 0.5 s apart and 0.65 rad
// at <= 1 s (0.80 rad is chance), i.e. pose error takes over beyond about a second.
//
// A new read pairs with the OLDEST read of its (antenna, channel) within max_baseline_time whose antenna is at
// least min_baseline away (the widest baseline carries the most information: the predicted phase changes by
// about 4 pi / lambda * baseline * sin(angle) over the tag positions; a few centimetres of baseline tell almost
// nothing and are swamped by timing and pose jitter). The old antenna position is expressed in the map frame
// through the ODOMETRY motion between the two reads when odometry poses are given:
//   a_old(map) = T_map_antenna(new) * T_odom_antenna(new)^-1 * p_odom_antenna(old),
// so the absolute localisation error enters as a common shift of both antennas (small effect on a
// difference) and not as the jump of a localisation update between them; without odometry the two map
// poses are used as they are.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rfid_tag_mapper/PhaseLikelihood.h"

namespace rfid_tag_mapper {

struct PhaseTrackParams {
  double max_baseline_time = 1.2;  // s, (0, 60]: reads further apart are not paired
  double min_baseline = 0.05;      // m, [0, 10]: antenna travel a pair needs
  double period = 2.0 * M_PI;      // rad: the reported phase is modulo this (pi: readers with the pi ambiguity)
  void validate() const;           // throws std::invalid_argument naming the parameter and its range
};

struct PhaseRead {
  std::string antenna;
  double frequency = 0.0;  // Hz, > 0
  double phase = 0.0;      // rad, finite
  double stamp = 0.0;      // s
  Eigen::Isometry3d antenna_in_map = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> antenna_in_odom;  // odometry frame: the baseline's relative motion
  double rss = std::numeric_limits<double>::quiet_NaN();  // dBm (NaN: not reported): PhasePairInput::rss
};

class PhaseTrack {
 public:
  // Adds the read; returns the pair it forms with an older read, if any. Reads without a usable phase or
  // channel (NaN phase, frequency <= 0) are the caller's to skip.
  std::optional<PhasePairInput> add(const PhaseRead& read, const PhaseTrackParams& params);
  void clear() { channels_.clear(); }
  std::size_t reads() const;

 private:
  struct Stored {
    double stamp, phase, rss;
    Eigen::Vector3d in_map;
    bool has_odom;
    Eigen::Vector3d in_odom;
  };
  struct Channel {
    std::string antenna;
    double frequency;
    std::deque<Stored> reads;  // oldest first
  };
  std::vector<Channel> channels_;
};

}  // namespace rfid_tag_mapper
