// Walks the parameters of a message body or of an enclosing parameter. A TV parameter (first bit 1,
// 7-bit type) has the fixed size the standard gives its type; a TLV parameter (6 reserved bits, 10-bit
// type, 16-bit length including its 4-byte header) carries its length, which must be >= 4 and fit inside
// the enclosing data. A TV type the standard does not define is a DecodeError (its size is unknown); TLV
// parameters a decoder does not know are skipped by their length. ROS-free.
#pragma once

#include "rfid_llrp/ByteBuffer.h"

#include <cstdint>

namespace rfid_llrp {

struct Parameter {
  bool tv = false;
  std::uint16_t type = 0;
  const std::uint8_t* value = nullptr;  // after the type byte (TV) or the 4-byte header (TLV)
  std::size_t size = 0;                 // bytes of value
  ByteReader reader(const char* what) const { return ByteReader(value, size, what); }
  // Custom parameter (TLV 1023): vendor and subtype, and a reader positioned after them.
  bool isCustom(std::uint32_t vendor, std::uint32_t subtype) const;
};

class ParameterReader {
 public:
  ParameterReader(const std::uint8_t* data, std::size_t size, const char* what)
      : data_(data), size_(size), what_(what) {}
  explicit ParameterReader(const Parameter& p, const char* what) : ParameterReader(p.value, p.size, what) {}
  // Starts after `offset` bytes of fixed fields.
  ParameterReader(const Parameter& p, std::size_t offset, const char* what);

  // The next parameter; false at the end. Throws DecodeError on a bad length or an unknown TV type.
  bool next(Parameter& out);
  // Peeks: is the next parameter present and of `type`?
  bool peekIs(std::uint16_t type, bool tv) const;

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const char* what_;
};

}  // namespace rfid_llrp
