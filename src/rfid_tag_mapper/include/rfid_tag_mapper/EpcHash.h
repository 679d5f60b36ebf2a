// A hash of an EPC that is the same on every machine and build (FNV-1a, 64 bit): it assigns tags to mapper
// shards across processes and seeds each tag's random generator, so std::hash will not do.
#pragma once

#include <cstdint>
#include <string>

namespace rfid_tag_mapper {

inline std::uint64_t epcHash(const std::string& epc) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : epc) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return h;
}

}  // namespace rfid_tag_mapper
