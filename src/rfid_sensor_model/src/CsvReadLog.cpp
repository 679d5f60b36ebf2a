#include "rfid_sensor_model/CsvReadLog.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rfid_core/CsvRows.h"
#include "rfid_sensor_model/TagWorld.h"

namespace rfid_sensor_model {

namespace {
// ros::Time holds unsigned 32-bit seconds; 0 is "no stamp".
constexpr double kMaxStamp = 4294967295.0;
}  // namespace

CsvReadLog CsvReadLog::read(const std::string& path) {
  rfid_core::CsvRows rows(path, {{"time", "epc", "antenna", "rssi"},
                                {"time", "epc", "antenna", "rssi", "phase", "frequency"}});
  CsvReadLog log;
  log.path_ = path;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> f;
  while (rows.next(f)) {
    CsvRead r;
    r.line = rows.line();
    r.stamp = rows.finite(f[0], "time");
    if (!(r.stamp > 0.0 && r.stamp < kMaxStamp)) rows.fail("time " + f[0] + " is outside (0, 2^32) s");
    if (!log.reads_.empty() && r.stamp < log.reads_.back().stamp) {
      rows.fail("time " + f[0] + " is earlier than the previous read's (line " +
                std::to_string(log.reads_.back().line) + "): the log must be in time order");
    }
    if (!normalizeEpc(f[1], r.epc)) rows.fail("epc '" + f[1] + "' is not a non-empty hex string");
    if (f[2].empty()) rows.fail("antenna is empty");
    r.antenna = f[2];
    r.rssi = rows.finiteOrEmpty(f[3], "rssi", nan);
    r.phase = nan;
    r.frequency = 0.0;
    if (f.size() == 6) {
      r.phase = rows.finiteOrEmpty(f[4], "phase", nan);
      r.frequency = rows.finiteOrEmpty(f[5], "frequency", 0.0);
      if (r.frequency < 0.0) rows.fail("frequency " + f[5] + " is negative");
    }
    if (std::find(log.antennas_.begin(), log.antennas_.end(), r.antenna) == log.antennas_.end()) {
      log.antennas_.push_back(r.antenna);
    }
    log.reads_.push_back(std::move(r));
  }
  if (log.reads_.empty()) rows.fail("no reads in the file");
  log.six_columns_ = rows.columnCount() == 6;
  return log;
}

}  // namespace rfid_sensor_model
