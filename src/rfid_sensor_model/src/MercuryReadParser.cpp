#include "rfid_sensor_model/MercuryReadParser.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "rfid_sensor_model/TagWorld.h"

namespace rfid_sensor_model {

namespace {

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

bool parseUnsigned(const std::string& s, unsigned long long max, unsigned long long& out) {
  if (s.empty() || s[0] == '-' || s[0] == '+') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoull(s.c_str(), &end, 10);
  return *end == '\0' && errno == 0 && out <= max;
}

}  // namespace

bool parseMercuryRead(const std::string& text, MercuryRead& out, std::string* error, MercuryReadProblem* problem) {
  if (problem != nullptr) *problem = MercuryReadProblem::kNone;
  auto fail = [&](const std::string& what, MercuryReadProblem kind = MercuryReadProblem::kMalformed) {
    // A driver may send anything; the message quotes at most 200 bytes of it.
    if (error != nullptr) *error = "'" + text.substr(0, 200) + (text.size() > 200 ? "...'" : "'") + ": " + what;
    if (problem != nullptr) *problem = kind;
    return false;
  };
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto colon = text.find(':', start);
    fields.push_back(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (fields.size() != 7) return fail("expected 7 ':'-separated fields, got " + std::to_string(fields.size()));
  // Drivers often end the string with a newline or pad it.
  for (auto& f : fields) {
    const auto b = f.find_first_not_of(" \t\r\n"), e = f.find_last_not_of(" \t\r\n");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  MercuryRead r;
  unsigned long long field = 0, high = 0, low = 0;
  if (!parseUnsigned(fields[0], 0x7fffffffULL, field)) return fail("field 1 is not a non-negative integer");
  r.field = static_cast<long>(field);
  if (!normalizeEpc(fields[1], r.epc)) return fail("the EPC is not a non-empty hex string");
  if (!parseNumber(fields[2], r.rssi)) return fail("the RSSI is not a finite number", MercuryReadProblem::kBadRssi);
  double phase_deg = 0.0, frequency_khz = 0.0;
  if (!parseNumber(fields[3], phase_deg)) return fail("the phase is not a finite number");
  if (!parseNumber(fields[4], frequency_khz) || frequency_khz < 0.0) return fail("the frequency is not a number >= 0");
  if (!parseUnsigned(fields[5], 0xffffffffULL, high) || !parseUnsigned(fields[6], 0xffffffffULL, low)) {
    return fail("the timestamp fields are not unsigned 32-bit integers");
  }
  constexpr double kTwoPi = 6.283185307179586;
  r.phase = std::fmod(phase_deg / 360.0 * kTwoPi, kTwoPi);  // divided first: no overflow for 1e308 deg
  if (r.phase < 0.0) r.phase += kTwoPi;
  r.frequency = frequency_khz * 1e3;
  // Finite in kHz can still overflow in Hz (1e307).
  if (!std::isfinite(r.frequency)) return fail("the frequency is too large");
  r.reader_ms = (static_cast<std::uint64_t>(high) << 32) | low;
  out = std::move(r);
  return true;
}

bool toTagRead(const MercuryRead& read, const std::vector<std::string>& antenna_frames, double stamp,
               TagReadData& out) {
  std::size_t antenna = 0;
  if (antenna_frames.empty()) return false;
  if (antenna_frames.size() > 1) {
    if (read.field < 0 || static_cast<std::size_t>(read.field) >= antenna_frames.size()) return false;
    antenna = static_cast<std::size_t>(read.field);
  }
  out.epc = read.epc;
  out.antenna = antenna_frames[antenna];
  out.rssi = read.rssi;
  out.phase = read.phase;
  out.frequency = read.frequency;
  out.stamp = stamp;
  return true;
}

}  // namespace rfid_sensor_model
