// libFuzzer target: parseMercuryRead on arbitrary strings (a driver may publish anything). Refusal is a
// false return; a crash, a sanitizer report or an accepted read that breaks the documented ranges (hex
// upper-case EPC, finite RSSI, phase in [0, 2 pi), finite frequency >= 0) is a finding.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "rfid_sensor_model/MercuryReadParser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rfid_sensor_model;
  const std::string text(reinterpret_cast<const char*>(data), size);
  MercuryRead r;
  std::string error;
  MercuryReadProblem problem = MercuryReadProblem::kNone;
  if (!parseMercuryRead(text, r, &error, &problem)) {
    if (error.empty() || problem == MercuryReadProblem::kNone) std::abort();
    return 0;
  }
  if (problem != MercuryReadProblem::kNone || r.epc.empty()) std::abort();
  for (const char c : r.epc) {
    if (!std::isxdigit(static_cast<unsigned char>(c)) || std::islower(static_cast<unsigned char>(c))) std::abort();
  }
  if (!std::isfinite(r.rssi) || !(r.phase >= 0.0 && r.phase < 6.283185307179586)) std::abort();
  if (!std::isfinite(r.frequency) || r.frequency < 0.0 || r.field < 0) std::abort();
  TagReadData d;
  const bool one = toTagRead(r, {"rfid_antenna"}, 1.0, d);
  if (!one || d.antenna != "rfid_antenna") std::abort();
  const bool three = toTagRead(r, {"a", "b", "c"}, 1.0, d);
  if (three != (r.field < 3)) std::abort();
  return 0;
}
