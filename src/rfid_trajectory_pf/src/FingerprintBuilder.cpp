#include "rfid_trajectory_pf/FingerprintBuilder.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rfid_trajectory_pf {

FingerprintBuilder::FingerprintBuilder(std::vector<std::string> antennas) : allowed_(std::move(antennas)) {}

rfid_sensor_model::Fingerprint FingerprintBuilder::build(const rfid_sensor_model::InventoryRound& round) {
  rfid_sensor_model::Fingerprint fp;
  fp.stamp = round.stamp;
  fp.keys.reserve(round.reads.size());
  const auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (const auto& read : round.reads) {
    if (read.epc.empty() || !contains(round.antennas, read.antenna) ||
        (!allowed_.empty() && !contains(allowed_, read.antenna))) {
      ++unknown_antenna_reads_;
      continue;
    }
    const auto antenna = antennaId(read.antenna);
    fp.keys.push_back(rfid_sensor_model::makeTagAntennaKey(tags_.intern(read.epc), antenna));
  }
  fp.normalize();
  return fp;
}

std::uint16_t FingerprintBuilder::antennaId(const std::string& frame) {
  const auto antenna = antennas_.intern(frame);
  if (antenna > std::numeric_limits<std::uint16_t>::max())
    throw std::length_error("FingerprintBuilder: more than 65536 antennas");
  return static_cast<std::uint16_t>(antenna);
}

}  // namespace rfid_trajectory_pf
