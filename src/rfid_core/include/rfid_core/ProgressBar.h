// A progress bar for the offline CLIs. It draws only when its stream is a terminal, so that logs, CI and
// tests stay clean, and it redraws at most every 0.2 s, so that calling update() per message costs nothing.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace rfid_core {

class ProgressBar {
 public:
  // `total` <= 0: unknown total (shows a count only). `stream` defaults to stderr.
  ProgressBar(std::string label, long long total, std::FILE* stream = stderr);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(long long done);
  // Draws the final state and ends the line (idempotent; also called by the destructor).
  void finish();
  bool enabled() const { return enabled_; }

 private:
  void draw();

  std::string label_;
  long long total_;
  long long done_ = 0;
  std::FILE* stream_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace rfid_core
