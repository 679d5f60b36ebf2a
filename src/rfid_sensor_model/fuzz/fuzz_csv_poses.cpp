// libFuzzer target: CsvPoseLog::read on arbitrary bytes (see FuzzInputFile.h). A loaded
// log must have finite values and strictly increasing stamps.
#include <cmath>
#include <cstdlib>

#include "rfid_core/CsvPoseLog.h"
#include "rfid_core/FuzzInputFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rfid_core::CsvPose;
  using rfid_core::CsvPoseLog;
  rfid_core::fuzzLoader(".csv", data, size, [](const std::string& path) {
               const CsvPoseLog log = CsvPoseLog::read(path);
               double previous = 0.0;
               for (const CsvPose& p : log.poses()) {
                 if (!(p.stamp > previous) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
                   std::abort();
                 }
                 previous = p.stamp;
               }
             });
  return 0;
}
