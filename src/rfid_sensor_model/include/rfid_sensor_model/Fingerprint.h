// An RFID fingerprint (Vorst & Zell): the set of (tag, antenna) pairs seen in one inventory round, and
// EQU, the number of pairs two fingerprints share. Tags and antennas are interned to integers so that EQU is
// a merge of two sorted arrays.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace rfid_sensor_model {

// A (tag, antenna) pair packed into one integer: tag id in the high 48 bits, antenna index in the low 16.
using TagAntennaKey = std::uint64_t;

inline TagAntennaKey makeTagAntennaKey(std::uint32_t tag_id, std::uint16_t antenna) {
  return (static_cast<TagAntennaKey>(tag_id) << 16) | antenna;
}

// Interns strings (EPCs, antenna frame ids) to dense integer ids, in order of first appearance.
class IdDictionary {
 public:
  std::uint32_t intern(const std::string& name);
  // -1 if unknown.
  long find(const std::string& name) const;
  const std::string& name(std::uint32_t id) const { return names_.at(id); }
  std::size_t size() const { return names_.size(); }

 private:
  std::unordered_map<std::string, std::uint32_t> ids_;
  std::vector<std::string> names_;
};

struct Fingerprint {
  double stamp = 0.0;                 // s
  std::vector<TagAntennaKey> keys;    // sorted, unique
  // Sorts and de-duplicates keys (a tag read twice by one antenna in a round counts once).
  void normalize();
};

// EQU(a, b): number of keys both fingerprints contain. Both must be normalized.
int equ(const Fingerprint& a, const Fingerprint& b);

}  // namespace rfid_sensor_model
