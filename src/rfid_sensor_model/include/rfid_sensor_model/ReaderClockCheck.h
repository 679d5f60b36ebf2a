// Tells reads from the past or the future apart from ordinary ones, for adapters that stamp reads with the
// host's arrival time (the driver's message has no header) while the read itself carries the reader's own
// clock (Mercury API: ms). The offset arrival − reader time is constant up to latency and clock drift; a read
// whose offset lies more than `tolerance` s above the usual one was taken long before it arrived (a buffer
// flushed after a disconnect: stamping it "now" would place it at the wrong robot pose), one below it claims
// a reader time ahead of the host. The usual offset follows slow drift, and `reanchor_after` consecutive
// reads that agree on a new offset re-anchor it (the reader was rebooted or its clock was set), so a clock
// change costs that many reads instead of every read from then on. The clocks need not be synchronized:
// only the offset's constancy is checked. ROS-free.
#pragma once

#include <cstdint>

namespace rfid_sensor_model {

class ReaderClockCheck {
 public:
  // tolerance in s, > 0; reanchor_after >= 1. Throws std::invalid_argument otherwise.
  explicit ReaderClockCheck(double tolerance = 5.0, int reanchor_after = 20);

  enum class Result { kOk, kFromPast, kFromFuture };

  // arrival: host time (s); reader_time: the read's reader clock (s). Non-finite input is kFromFuture
  // (cannot be placed) and does not change the state.
  Result check(double arrival, double reader_time);
  void reset();

  bool anchored() const { return anchored_; }
  double offset() const { return anchor_; }  // usual arrival − reader time, s
  std::uint64_t reanchors() const { return reanchors_; }

 private:
  double tolerance_;
  int reanchor_after_;
  bool anchored_ = false;
  double anchor_ = 0.0;
  double candidate_ = 0.0;  // the new offset that the recent refused reads agree on
  int candidate_count_ = 0;
  std::uint64_t reanchors_ = 0;
};

}  // namespace rfid_sensor_model
