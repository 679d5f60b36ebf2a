// Tag reads logged outside ROS, one read per line (issue #8): `time, epc, antenna, rssi[, phase, frequency]`.
//   time       s (e.g. Unix time), > 0 and < 2^32 (it becomes a ros::Time), never decreasing
//   epc        hex (upper-cased here)
//   antenna    the reader's name for the antenna (a port number or a name); mapped to a frame by the importer
//   rssi       dBm; an empty field = not reported (NaN)
//   phase      rad; an empty field = not reported (NaN)
//   frequency  Hz, >= 0; an empty field = unknown (0)
// Comma-separated; blank lines and '#' lines are skipped; a header row is optional but, if present, must be
// exactly one of the two column lists; every row has the same column count. Anything else is refused with
// "<file>:<line>: <problem>" (std::runtime_error): no reads at all, wrong column counts, non-numbers,
// non-finite values ("nan", "inf" included), a bad EPC, an empty antenna, time going backwards.
#pragma once

#include <string>
#include <vector>

namespace rfid_sensor_model {

struct CsvRead {
  double stamp = 0.0;
  std::string epc;
  std::string antenna;
  double rssi = 0.0;
  double phase = 0.0;
  double frequency = 0.0;
  int line = 0;  // 1-based line in the file
};

class CsvReadLog {
 public:
  static CsvReadLog read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<CsvRead>& reads() const { return reads_; }
  // Antenna names in the order of their first read.
  const std::vector<std::string>& antennas() const { return antennas_; }
  // True if the file has the phase and frequency columns.
  bool hasPhaseAndFrequency() const { return six_columns_; }

 private:
  std::string path_;
  std::vector<CsvRead> reads_;
  std::vector<std::string> antennas_;
  bool six_columns_ = false;
};

}  // namespace rfid_sensor_model
