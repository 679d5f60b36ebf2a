// A 64-bit random bit generator with 8 bytes of state (SplitMix64, Steele, Lea & Flood 2014). Every tag owns
// one: with std::mt19937_64 (2.5 KB of state) 2000 tags would spend 5 MB on generators alone.
#pragma once

#include <cstdint>
#include <limits>

namespace rfid_tag_mapper {

class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64(std::uint64_t seed = 0) : state_(seed) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

}  // namespace rfid_tag_mapper
