// Big-endian (network order, LLRP 1.0.1 Sect. 15) readers and writers of the bytes of LLRP messages. Every
// read is bounds-checked: a field that runs past the end of its message or parameter is a DecodeError, never
// a read beyond the buffer. ROS-free.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfid_llrp {

// A message or parameter the decoder refuses (truncated, a length that does not fit, a value outside its
// definition). The message says which field of which parameter.
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, const char* what = "message")
      : data_(data), size_(size), what_(what) {}

  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }
  bool empty() const { return pos_ == size_; }
  const std::uint8_t* current() const { return data_ + pos_; }

  std::uint8_t u8() { need(1); return data_[pos_++]; }
  std::uint16_t u16() {
    need(2);
    const std::uint16_t v = static_cast<std::uint16_t>((data_[pos_] << 8) | data_[pos_ + 1]);
    pos_ += 2;
    return v;
  }
  std::uint32_t u32() {
    const std::uint32_t hi = u16();
    return (hi << 16) | u16();
  }
  std::uint64_t u64() {
    const std::uint64_t hi = u32();
    return (hi << 32) | u32();
  }
  std::int8_t s8() { return static_cast<std::int8_t>(u8()); }
  std::int16_t s16() { return static_cast<std::int16_t>(u16()); }
  void bytes(std::size_t n, std::vector<std::uint8_t>& out) {
    need(n);
    out.assign(data_ + pos_, data_ + pos_ + n);
    pos_ += n;
  }
  void skip(std::size_t n) { need(n); pos_ += n; }
  // LLRP UTF-8 string: u16 byte count, then the bytes (no terminator).
  std::string utf8() {
    const std::size_t n = u16();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }

 private:
  void need(std::size_t n) const {
    if (n > size_ - pos_) {
      throw DecodeError(std::string(what_) + ": truncated (needs " + std::to_string(n) + " more bytes at offset " +
                        std::to_string(pos_) + ", has " + std::to_string(size_ - pos_) + ")");
    }
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const char* what_;
};

class ByteWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { u8(static_cast<std::uint8_t>(v >> 8)); u8(static_cast<std::uint8_t>(v)); }
  void u32(std::uint32_t v) { u16(static_cast<std::uint16_t>(v >> 16)); u16(static_cast<std::uint16_t>(v)); }
  void u64(std::uint64_t v) { u32(static_cast<std::uint32_t>(v >> 32)); u32(static_cast<std::uint32_t>(v)); }
  void s8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
  void s16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void bytes(const std::vector<std::uint8_t>& b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void utf8(const std::string& s);

  // A TLV parameter: 6 reserved bits (0) + 10-bit type, 16-bit length of the whole parameter. begin()
  // writes the header with a placeholder length; end() patches it. Nest freely.
  std::size_t beginTlv(std::uint16_t type);
  void endTlv(std::size_t start);
  // A TV parameter's type byte (1 + 7-bit type); the caller writes its fixed-size value.
  void tv(std::uint8_t type) { u8(static_cast<std::uint8_t>(0x80 | (type & 0x7F))); }
  // A custom parameter (type 1023) of `vendor` and `subtype`; close with endTlv().
  std::size_t beginCustom(std::uint32_t vendor, std::uint32_t subtype) {
    const std::size_t s = beginTlv(1023);
    u32(vendor);
    u32(subtype);
    return s;
  }

  const std::vector<std::uint8_t>& data() const { return out_; }
  std::vector<std::uint8_t> take() { return std::move(out_); }
  std::size_t size() const { return out_.size(); }

 private:
  std::vector<std::uint8_t> out_;
};

}  // namespace rfid_llrp
