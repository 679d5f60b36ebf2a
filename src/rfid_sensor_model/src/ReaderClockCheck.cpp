#include "rfid_sensor_model/ReaderClockCheck.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_sensor_model {

namespace {
// Weight of one accepted read in the usual offset: follows drift (ppm, i.e. ms per many reads) but not the
// latency jitter of single reads.
constexpr double kDriftGain = 0.02;
}  // namespace

ReaderClockCheck::ReaderClockCheck(double tolerance, int reanchor_after)
    : tolerance_(tolerance), reanchor_after_(reanchor_after) {
  if (!(tolerance_ > 0.0) || !std::isfinite(tolerance_)) {
    throw std::invalid_argument("ReaderClockCheck: tolerance = " + std::to_string(tolerance_) + " must be finite and > 0 s");
  }
  if (reanchor_after_ < 1) {
    throw std::invalid_argument("ReaderClockCheck: reanchor_after = " + std::to_string(reanchor_after_) + " must be >= 1");
  }
}

void ReaderClockCheck::reset() {
  anchored_ = false;
  candidate_count_ = 0;
}

ReaderClockCheck::Result ReaderClockCheck::check(double arrival, double reader_time) {
  const double offset = arrival - reader_time;
  if (!std::isfinite(offset)) return Result::kFromFuture;
  if (!anchored_) {
    anchored_ = true;
    anchor_ = offset;
    candidate_count_ = 0;
    return Result::kOk;
  }
  const double d = offset - anchor_;
  if (std::abs(d) <= tolerance_) {
    anchor_ += kDriftGain * d;
    candidate_count_ = 0;
    return Result::kOk;
  }
  // Refused; does it agree with the previous refused reads on a new offset?
  if (candidate_count_ > 0 && std::abs(offset - candidate_) <= tolerance_) {
    ++candidate_count_;
  } else {
    candidate_ = offset;
    candidate_count_ = 1;
  }
  if (candidate_count_ >= reanchor_after_) {
    anchor_ = offset;
    candidate_count_ = 0;
    ++reanchors_;
    return Result::kOk;
  }
  return d > 0.0 ? Result::kFromPast : Result::kFromFuture;
}

}  // namespace rfid_sensor_model
