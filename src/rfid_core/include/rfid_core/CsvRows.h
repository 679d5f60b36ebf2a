// The line-level rules shared by the CSV loaders (rfid_sensor_model's CsvReadLog, CsvPoseLog), so that both formats refuse the same things the same way, with "<file>:<line>: <problem>".
// Rules: comma-separated, spaces around a field ignored, '\r' line ends accepted, blank lines and lines
// starting with '#' skipped, an optional header row (the first data line whose first field is not a
// number) that must name exactly the expected columns.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace rfid_core {

class CsvRows {
 public:
  // `columns`: the accepted column lists (e.g. {"time","epc","antenna","rssi"} and the 6-column one); every
  // row of a file must have the column count of the first row (or of the header).
  CsvRows(const std::string& path, std::vector<std::vector<std::string>> columns);

  // Next data row split into trimmed fields; false at the end of the file.
  bool next(std::vector<std::string>& fields);

  int line() const { return line_; }
  std::size_t columnCount() const { return count_; }
  bool hadHeader() const { return header_; }
  [[noreturn]] void fail(const std::string& problem) const;

  // A finite number; `what` names the column for the message.
  double finite(const std::string& text, const std::string& what) const;
  // As finite(), but an empty field is `empty_value` (an optional value the device did not report).
  double finiteOrEmpty(const std::string& text, const std::string& what, double empty_value) const;

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<std::vector<std::string>> columns_;
  int line_ = 0;
  std::size_t count_ = 0;  // 0 until the first row or the header fixed it
  bool header_ = false;
};

}  // namespace rfid_core
