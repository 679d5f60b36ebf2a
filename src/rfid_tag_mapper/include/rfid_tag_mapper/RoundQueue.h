// The bounded queue between the inventory intake and the filters: rounds in arrival order, and reset
// markers where the clock jumped back (rounds before a marker belong to the old time line and are
// processed, without waiting for poses, before the pose buffers are cleared). When more than `capacity`
// rounds wait, the oldest round is dropped and counted; markers are never dropped. Not synchronised: the
// node holds its queue lock around every call, the offline twin has one thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include <rfid_sensor_model/InventoryRound.h>

namespace rfid_tag_mapper {

struct QueuedRound {
  rfid_sensor_model::InventoryRound round;
  std::uint64_t seq = 0;  // 1, 2, ... in arrival order (markers too)
  bool reset = false;     // a reset marker, not a round
  std::string reason;     // of the reset
};

class RoundQueue {
 public:
  explicit RoundQueue(std::size_t capacity) : capacity_(capacity) {}

  // Returns how many rounds were dropped to make room (0 or 1).
  std::uint64_t push(rfid_sensor_model::InventoryRound round);
  void pushReset(std::string reason);
  // The oldest item, removed from the queue.
  std::optional<QueuedRound> pop();
  const QueuedRound* front() const { return items_.empty() ? nullptr : &items_.front(); }

  bool empty() const { return items_.empty(); }
  std::size_t rounds() const { return rounds_; }
  std::size_t markers() const { return markers_; }
  std::size_t capacity() const { return capacity_; }
  std::uint64_t lastSeq() const { return next_seq_ - 1; }
  // Items up to `seq` are processed without waiting for their poses (save_map, end of input).
  void flushUpTo(std::uint64_t seq) { flush_seq_ = std::max(flush_seq_, seq); }
  // Whether `item` must be processed now rather than wait for its poses: the input ends (`stopping`), a
  // flush covers it, or a reset marker waits behind it (its poses belong to the time line before the jump).
  bool mustProcessNow(const QueuedRound& item, bool stopping) const {
    return stopping || item.seq <= flush_seq_ || markers_ > 0;
  }

 private:
  std::size_t capacity_;
  std::deque<QueuedRound> items_;
  std::uint64_t next_seq_ = 1, flush_seq_ = 0;
  std::size_t rounds_ = 0, markers_ = 0;
};

}  // namespace rfid_tag_mapper
