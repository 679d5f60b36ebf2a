// The carrier a UHF reader transmits on at a given time: a named hop table (the regulatory channel plan),
// the order the reader visits its channels in, and how long it stays on one. Phase is comparable only
// within one channel (the unknown per-channel offsets differ), so the hop pattern decides which reads an
// estimator may pair. No estimator's model is involved.
//   fcc:  FCC part 15.247, 902.75 ... 927.25 MHz, 50 channels 500 kHz apart; the rule requires
//         pseudo-random hopping (and at most 0.4 s on a channel within 20 s).
//   etsi: ETSI EN 302 208 (v2/v3), the 4 high-power channels 865.7, 866.3, 866.9, 867.5 MHz.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rfid_sim_reader {

// Frequencies in Hz of a named table ("fcc", "etsi"); throws ConfigError for other names.
std::vector<double> hopTableFrequencies(const std::string& name);
const std::vector<std::string>& hopTableNames();

class ChannelHopper {
 public:
  // pseudo_random: the channels in a fixed permutation drawn from `sequence_seed` (a reader repeats its
  // hop sequence), else in table order. channel_dwell_s > 0: the reader changes channel every that many
  // seconds of reader time; 0: on every antenna dwell (one channel per dwell, the reader's inventory
  // cycle).
  ChannelHopper(std::vector<double> channels_hz, bool pseudo_random, double channel_dwell_s,
                std::uint64_t sequence_seed);
  // The channel of the antenna dwell starting at `time` (calls must come in time order).
  double channelFor(double time);
  // The hop sequence (channels in the order visited, one period).
  const std::vector<double>& sequence() const { return sequence_; }

 private:
  std::vector<double> sequence_;
  double channel_dwell_s_;
  std::size_t next_ = 0;
};

}  // namespace rfid_sim_reader
