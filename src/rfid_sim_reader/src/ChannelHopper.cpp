#include "rfid_sim_reader/ChannelHopper.h"

#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/Random.h"

#include <algorithm>
#include <cmath>

namespace rfid_sim_reader {

const std::vector<std::string>& hopTableNames() {
  static const std::vector<std::string> names = {"fcc", "etsi"};
  return names;
}

std::vector<double> hopTableFrequencies(const std::string& name) {
  if (name == "fcc") {
    std::vector<double> f;
    for (int i = 0; i < 50; ++i) f.push_back(902.75e6 + 0.5e6 * i);
    return f;
  }
  if (name == "etsi") return {865.7e6, 866.3e6, 866.9e6, 867.5e6};
  throw rfid_core::ConfigError("unknown hop table '" + name + "' (known: fcc, etsi)");
}

ChannelHopper::ChannelHopper(std::vector<double> channels_hz, bool pseudo_random, double channel_dwell_s,
                             std::uint64_t sequence_seed)
    : sequence_(std::move(channels_hz)), channel_dwell_s_(channel_dwell_s) {
  if (sequence_.empty()) throw rfid_core::ConfigError("ChannelHopper: no channels");
  if (pseudo_random) {
    // Fisher-Yates with the project's generator (std::shuffle's algorithm is not fixed by the standard).
    Random rng(sequence_seed);
    for (std::size_t i = sequence_.size() - 1; i > 0; --i) std::swap(sequence_[i], sequence_[rng.index(i + 1)]);
  }
}

double ChannelHopper::channelFor(double time) {
  if (channel_dwell_s_ <= 0.0) return sequence_[next_++ % sequence_.size()];
  const double slot = std::floor(time / channel_dwell_s_);
  const double n = static_cast<double>(sequence_.size());
  return sequence_[static_cast<std::size_t>(slot - n * std::floor(slot / n))];
}

}  // namespace rfid_sim_reader
