#include "rfid_core/TimeJumpDetector.h"

#include <cmath>
#include <stdexcept>

namespace rfid_core {

TimeJumpDetector::TimeJumpDetector(double tolerance) : tolerance_(tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw std::invalid_argument("TimeJumpDetector: tolerance must be finite and >= 0");
  }
}

TimeJumpDetector::Result TimeJumpDetector::observe(double t) {
  if (!std::isfinite(t) || t <= 0.0) return Result::kInvalid;
  if (!started_) {
    started_ = true;
    latest_ = t;
    return Result::kFirst;
  }
  if (t >= latest_) {
    latest_ = t;
    return Result::kForward;
  }
  if (latest_ - t <= tolerance_) return Result::kSmallBackward;
  latest_ = t;
  ++jumps_;
  return Result::kJumpBack;
}

void TimeJumpDetector::reset() {
  started_ = false;
  latest_ = 0.0;
}

}  // namespace rfid_core
