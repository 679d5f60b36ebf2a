#include "rfid_llrp/Message.h"

#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Parameter.h"

#include <string>

namespace rfid_llrp {

void ByteWriter::utf8(const std::string& s) {
  const std::size_t n = s.size() > 0xFFFF ? 0xFFFF : s.size();
  u16(static_cast<std::uint16_t>(n));
  out_.insert(out_.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
}

std::size_t ByteWriter::beginTlv(std::uint16_t type) {
  const std::size_t start = out_.size();
  u16(static_cast<std::uint16_t>(type & 0x03FF));
  u16(0);
  return start;
}

void ByteWriter::endTlv(std::size_t start) {
  const std::size_t length = out_.size() - start;
  if (length > 0xFFFF) throw std::length_error("LLRP parameter longer than 65535 bytes");
  out_[start + 2] = static_cast<std::uint8_t>(length >> 8);
  out_[start + 3] = static_cast<std::uint8_t>(length);
}

std::vector<std::uint8_t> encodeMessage(std::uint16_t type, std::uint32_t id, const std::vector<std::uint8_t>& body,
                                        std::uint8_t version) {
  ByteWriter w;
  w.u16(static_cast<std::uint16_t>(((version & 0x7) << 10) | (type & 0x03FF)));
  w.u32(static_cast<std::uint32_t>(kHeaderSize + body.size()));
  w.u32(id);
  w.bytes(body);
  return w.take();
}

Message decodeMessage(const std::uint8_t* data, std::size_t size) {
  ByteReader r(data, size, "message header");
  const std::uint16_t word = r.u16();
  const std::uint32_t length = r.u32();
  Message m;
  m.id = r.u32();
  m.version = static_cast<std::uint8_t>((word >> 10) & 0x7);
  m.type = static_cast<std::uint16_t>(word & 0x03FF);
  if (length != size) {
    throw DecodeError("message type " + std::to_string(m.type) + ": header length " + std::to_string(length) +
                      " != " + std::to_string(size) + " bytes received");
  }
  m.body.assign(data + kHeaderSize, data + size);
  return m;
}

void MessageFramer::append(const std::uint8_t* data, std::size_t size) {
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

bool MessageFramer::next(Message& out) {
  const std::size_t avail = buffer_.size() - start_;
  if (avail < kHeaderSize) return false;
  const std::uint8_t* p = buffer_.data() + start_;
  const std::uint32_t length = (std::uint32_t(p[2]) << 24) | (std::uint32_t(p[3]) << 16) |
                               (std::uint32_t(p[4]) << 8) | std::uint32_t(p[5]);
  if (length < kHeaderSize || length > kMaxMessageSize) {
    throw DecodeError("message header length " + std::to_string(length) + " outside [10, " +
                      std::to_string(kMaxMessageSize) + "]: stream out of sync");
  }
  if (avail < length) return false;
  out = decodeMessage(p, length);
  start_ += length;
  if (start_ > 65536 && start_ * 2 > buffer_.size()) {  // compact now and then, not per message
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  return true;
}

// --- parameters ---

bool Parameter::isCustom(std::uint32_t vendor, std::uint32_t subtype) const {
  if (tv || type != param::kCustom || size < 8) return false;
  ByteReader r(value, size, "Custom");
  return r.u32() == vendor && r.u32() == subtype;
}

ParameterReader::ParameterReader(const Parameter& p, std::size_t offset, const char* what)
    : data_(p.value), size_(p.size), what_(what) {
  if (offset > p.size) throw DecodeError(std::string(what) + ": truncated (fixed fields)");
  pos_ = offset;
}

bool ParameterReader::peekIs(std::uint16_t type, bool tv) const {
  if (pos_ >= size_) return false;
  const std::uint8_t first = data_[pos_];
  if (first & 0x80) return tv && (first & 0x7F) == type;
  if (pos_ + 2 > size_) return false;
  return !tv && (((std::uint16_t(first) << 8) | data_[pos_ + 1]) & 0x03FF) == type;
}

bool ParameterReader::next(Parameter& out) {
  if (pos_ >= size_) return false;
  const std::uint8_t first = data_[pos_];
  if (first & 0x80) {
    out.tv = true;
    out.type = first & 0x7F;
    const std::size_t n = param::tvValueSize(static_cast<std::uint8_t>(out.type));
    if (n == 0) throw DecodeError(std::string(what_) + ": unknown TV parameter type " + std::to_string(out.type));
    if (1 + n > size_ - pos_) {
      throw DecodeError(std::string(what_) + ": TV parameter " + std::to_string(out.type) + " truncated");
    }
    out.value = data_ + pos_ + 1;
    out.size = n;
    pos_ += 1 + n;
    return true;
  }
  if (size_ - pos_ < 4) throw DecodeError(std::string(what_) + ": truncated parameter header");
  const std::uint16_t word = static_cast<std::uint16_t>((first << 8) | data_[pos_ + 1]);
  const std::uint16_t length = static_cast<std::uint16_t>((data_[pos_ + 2] << 8) | data_[pos_ + 3]);
  out.tv = false;
  out.type = word & 0x03FF;
  if (length < 4 || length > size_ - pos_) {
    throw DecodeError(std::string(what_) + ": parameter " + std::to_string(out.type) + " length " +
                      std::to_string(length) + " does not fit (" + std::to_string(size_ - pos_) + " bytes left)");
  }
  out.value = data_ + pos_ + 4;
  out.size = length - 4u;
  pos_ += length;
  return true;
}

namespace param {
std::size_t tvValueSize(std::uint8_t type) {
  switch (type) {
    case kAntennaId: case kChannelIndex: case kTagSeenCount: case kInventoryParameterSpecId: case kC1G2Crc:
    case kC1G2Pc: case kSpecIndex: case kClientRequestOpSpecResult: case kOpSpecId: case kC1G2XpcW1:
    case kC1G2XpcW2:
      return 2;
    case kFirstSeenTimestampUtc: case kFirstSeenTimestampUptime: case kLastSeenTimestampUtc:
    case kLastSeenTimestampUptime:
      return 8;
    case kPeakRssi: return 1;
    case kRoSpecId: case kAccessSpecId: case kC1G2SingulationDetails: return 4;
    case kEpc96: return 12;
    default: return 0;
  }
}
}  // namespace param

namespace status {
const char* name(std::uint16_t code) {
  switch (code) {
    case 0: return "M_Success";
    case 100: return "M_ParameterError";
    case 101: return "M_FieldError";
    case 102: return "M_UnexpectedParameter";
    case 103: return "M_MissingParameter";
    case 104: return "M_DuplicateParameter";
    case 105: return "M_OverflowParameter";
    case 106: return "M_OverflowField";
    case 107: return "M_UnknownParameter";
    case 108: return "M_UnknownField";
    case 109: return "M_UnsupportedMessage";
    case 110: return "M_UnsupportedVersion";
    case 111: return "M_UnsupportedParameter";
    case 200: return "P_ParameterError";
    case 201: return "P_FieldError";
    case 202: return "P_UnexpectedParameter";
    case 203: return "P_MissingParameter";
    case 204: return "P_DuplicateParameter";
    case 205: return "P_OverflowParameter";
    case 206: return "P_OverflowField";
    case 207: return "P_UnknownParameter";
    case 208: return "P_UnknownField";
    case 209: return "P_UnsupportedParameter";
    case 300: return "A_Invalid";
    case 301: return "A_OutOfRange";
    case 401: return "R_DeviceError";
    default: return "unknown status code";
  }
}
}  // namespace status

}  // namespace rfid_llrp
