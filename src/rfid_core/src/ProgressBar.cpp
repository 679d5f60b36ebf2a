#include "rfid_core/ProgressBar.h"

#include <unistd.h>

#include <algorithm>

namespace rfid_core {

ProgressBar::ProgressBar(std::string label, long long total, std::FILE* stream)
    : label_(std::move(label)),
      total_(total),
      stream_(stream),
      enabled_(stream != nullptr && ::isatty(::fileno(stream)) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long long done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  draw();
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  draw();
  std::fputc('\n', stream_);
  std::fflush(stream_);
}

void ProgressBar::draw() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (total_ > 0) {
    const double fraction = std::clamp(static_cast<double>(done_) / total_, 0.0, 1.0);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stream_, "\r%s [%.*s%*s] %5.1f%% %lld/%lld %.1fs", label_.c_str(), filled,
                 "##############################", kWidth - filled, "", 100.0 * fraction, done_, total_, elapsed);
  } else {
    std::fprintf(stream_, "\r%s %lld %.1fs", label_.c_str(), done_, elapsed);
  }
  std::fflush(stream_);
}

}  // namespace rfid_core
