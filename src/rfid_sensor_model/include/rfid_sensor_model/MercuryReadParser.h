// The single-read string of the Mercury API ROS drivers (e.g. LibMercuryRFID, ThingMagic readers) on a
// std_msgs/String: "<f>:<EPC>:<RSSI dBm>:<phase deg>:<freq kHz>:<tsHigh>:<tsLow>", for example
// "0:390000010000000000000015:-75:101:865700:342:3772555736". The reader's clock in ms is
// (tsHigh << 32) | tsLow. The first field is an integer whose meaning the driver defines (0 in every
// recording we have); the adapter maps it to an antenna frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rfid_sensor_model/InventoryRound.h"

namespace rfid_sensor_model {

struct MercuryRead {
  long field = 0;             // the leading integer
  std::string epc;            // upper-case hex
  double rssi = 0.0;          // dBm
  double phase = 0.0;         // rad in [0, 2 pi)
  double frequency = 0.0;     // Hz
  std::uint64_t reader_ms = 0;
};

// Why a string was refused: the adapter counts a bad RSSI apart from a malformed string.
enum class MercuryReadProblem { kNone, kMalformed, kBadRssi };

// False (and *error, *problem set) on anything but 7 ':'-separated fields of the right kinds: a non-negative
// integer, a non-empty hex EPC, a finite RSSI (else kBadRssi), a finite phase, a frequency >= 0 whose Hz
// value is finite, and two unsigned 32-bit integers.
bool parseMercuryRead(const std::string& text, MercuryRead& out, std::string* error = nullptr,
                      MercuryReadProblem* problem = nullptr);

// The read as one TagReadData stamped `stamp`: with one antenna frame every read is its; with several the
// leading field is the port index. False when the field names no configured frame (or none is configured).
bool toTagRead(const MercuryRead& read, const std::vector<std::string>& antenna_frames, double stamp,
               TagReadData& out);

}  // namespace rfid_sensor_model
