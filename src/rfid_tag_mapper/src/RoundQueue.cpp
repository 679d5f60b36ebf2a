#include "rfid_tag_mapper/RoundQueue.h"

#include <algorithm>

namespace rfid_tag_mapper {

std::uint64_t RoundQueue::push(rfid_sensor_model::InventoryRound round) {
  QueuedRound item;
  item.round = std::move(round);
  item.seq = next_seq_++;
  items_.push_back(std::move(item));
  ++rounds_;
  std::uint64_t overflow = 0;
  // Full: the oldest round goes (reset markers stay, they separate two time lines).
  while (rounds_ > capacity_) {
    auto it = std::find_if(items_.begin(), items_.end(), [](const QueuedRound& i) { return !i.reset; });
    items_.erase(it);
    --rounds_;
    ++overflow;
  }
  return overflow;
}

void RoundQueue::pushReset(std::string reason) {
  QueuedRound marker;
  marker.reset = true;
  marker.seq = next_seq_++;
  marker.reason = std::move(reason);
  items_.push_back(std::move(marker));
  ++markers_;
}

std::optional<QueuedRound> RoundQueue::pop() {
  if (items_.empty()) return std::nullopt;
  QueuedRound item = std::move(items_.front());
  items_.pop_front();
  if (item.reset) {
    --markers_;
  } else {
    --rounds_;
  }
  return item;
}

}  // namespace rfid_tag_mapper
