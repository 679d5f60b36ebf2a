// One LLRP message: the 10-byte header (3 reserved bits, 3-bit version, 10-bit type, 32-bit length of the
// whole message, 32-bit message ID) and its body, and the framer that cuts a TCP byte stream into messages.
// ROS-free.
#pragma once

#include "rfid_llrp/ByteBuffer.h"

#include <cstdint>
#include <vector>

namespace rfid_llrp {

constexpr std::size_t kHeaderSize = 10;
// Largest message accepted (a reader's report of thousands of tags is a few hundred kB; anything near
// 2^32 is a corrupt length that would otherwise make the framer wait forever or allocate gigabytes).
constexpr std::uint32_t kMaxMessageSize = 16u * 1024u * 1024u;

struct Message {
  std::uint8_t version = 1;
  std::uint16_t type = 0;
  std::uint32_t id = 0;
  std::vector<std::uint8_t> body;  // without the header
};

// Header + body, reserved bits 0.
std::vector<std::uint8_t> encodeMessage(std::uint16_t type, std::uint32_t id, const std::vector<std::uint8_t>& body,
                                        std::uint8_t version = 1);
// Exactly one message: the header's length must equal `size`. Throws DecodeError.
Message decodeMessage(const std::uint8_t* data, std::size_t size);

// Accumulates received bytes and hands out complete messages in order. A header whose length is below 10
// or above kMaxMessageSize is a DecodeError (the stream cannot be resynchronized: the caller drops the
// connection).
class MessageFramer {
 public:
  void append(const std::uint8_t* data, std::size_t size);
  // Moves the next complete message into `out`; false if none is complete yet.
  bool next(Message& out);
  std::size_t buffered() const { return buffer_.size() - start_; }
  void clear() { buffer_.clear(); start_ = 0; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
};

}  // namespace rfid_llrp
