#include "rfid_core/CsvRows.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rfid_core {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// strtod accepts "nan", "inf", hex floats and leading spaces; a CSV number is plain decimal.
bool plainNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  }
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0' && end != text.c_str();
}

}  // namespace

CsvRows::CsvRows(const std::string& path, std::vector<std::vector<std::string>> columns)
    : path_(path), in_(path, std::ios::binary), columns_(std::move(columns)) {
  if (!in_) throw std::runtime_error(path + ": cannot open file");
}

void CsvRows::fail(const std::string& problem) const {
  // Line 0: nothing was read (an empty file).
  throw std::runtime_error(path_ + (line_ > 0 ? ":" + std::to_string(line_) : std::string()) + ": " + problem);
}

bool CsvRows::next(std::vector<std::string>& fields) {
  std::string text;
  while (std::getline(in_, text)) {
    ++line_;
    if (text.find('\0') != std::string::npos) fail("NUL byte in the line (not a text file?)");
    const std::string t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    fields = split(t);
    double ignored = 0.0;
    const bool first_data_line = count_ == 0;
    if (first_data_line && !plainNumber(fields[0], ignored)) {
      // The header row: must be one of the accepted column lists, exactly.
      for (const auto& c : columns_) {
        if (fields == c) {
          count_ = c.size();
          header_ = true;
          break;
        }
      }
      if (!header_) {
        std::string accepted;
        for (const auto& c : columns_) accepted += (accepted.empty() ? "'" : " or '") + join(c) + "'";
        fail("header '" + join(fields) + "' is not " + accepted + " (or the time is not a number)");
      }
      continue;
    }
    if (first_data_line) {
      for (const auto& c : columns_) {
        if (c.size() == fields.size()) count_ = c.size();
      }
      if (count_ == 0) {
        std::string counts;
        for (const auto& c : columns_) counts += (counts.empty() ? "" : " or ") + std::to_string(c.size());
        fail(std::to_string(fields.size()) + " columns, expected " + counts);
      }
    } else if (fields.size() != count_) {
      fail(std::to_string(fields.size()) + " columns, expected " + std::to_string(count_) +
           (header_ ? " (as the header)" : " (as the first row)"));
    }
    return true;
  }
  if (in_.bad()) fail("read error");
  return false;
}

double CsvRows::finite(const std::string& text, const std::string& what) const {
  double v = 0.0;
  if (!plainNumber(text, v)) fail(what + " '" + text + "' is not a number");
  if (!std::isfinite(v)) fail(what + " '" + text + "' is not finite");
  return v;
}

double CsvRows::finiteOrEmpty(const std::string& text, const std::string& what, double empty_value) const {
  return text.empty() ? empty_value : finite(text, what);
}

}  // namespace rfid_core
