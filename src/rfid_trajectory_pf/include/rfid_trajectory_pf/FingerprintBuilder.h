// InventoryRound → Fingerprint: interns EPCs and antenna frames of one run to the integer keys EQU
// compares. Reads from an antenna the round did not query (or, if a list of antennas is configured, from
// one not on it) are dropped and counted: an unknown antenna cannot be compared with earlier rounds.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rfid_sensor_model/Fingerprint.h"
#include "rfid_sensor_model/InventoryRound.h"

namespace rfid_trajectory_pf {

class FingerprintBuilder {
 public:
  // `antennas` empty: every antenna the rounds query is accepted.
  explicit FingerprintBuilder(std::vector<std::string> antennas = {});
  // The normalized fingerprint of `round` (stamp = round.stamp); may be empty.
  rfid_sensor_model::Fingerprint build(const rfid_sensor_model::InventoryRound& round);
  // The antenna id of `frame` in the keys (interned now if new); throws beyond 65536 antennas.
  std::uint16_t antennaId(const std::string& frame);

  std::size_t unknownAntennaReads() const { return unknown_antenna_reads_; }
  const rfid_sensor_model::IdDictionary& tags() const { return tags_; }
  const rfid_sensor_model::IdDictionary& antennas() const { return antennas_; }

 private:
  std::vector<std::string> allowed_;
  rfid_sensor_model::IdDictionary tags_, antennas_;
  std::size_t unknown_antenna_reads_ = 0;
};

}  // namespace rfid_trajectory_pf
