#include "rfid_sensor_model/InventoryGrouper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_sensor_model {

void InventoryGrouperParams::validate() const {
  if (!(window >= 0.001 && window <= 3600.0)) {
    throw std::invalid_argument("InventoryGrouper: window = " + std::to_string(window) + " must be in [0.001, 3600] s");
  }
  if (antennas.empty()) throw std::invalid_argument("InventoryGrouper: antennas must name at least one frame");
  for (const auto& a : antennas) {
    if (a.empty()) throw std::invalid_argument("InventoryGrouper: antennas must not contain an empty name");
  }
  if (max_empty_rounds < 0 || max_empty_rounds > 1000000) {
    throw std::invalid_argument("InventoryGrouper: max_empty_rounds = " + std::to_string(max_empty_rounds) +
                                " must be in [0, 1000000]");
  }
}

InventoryGrouper::InventoryGrouper(const InventoryGrouperParams& params) : params_(params) { params_.validate(); }

long long InventoryGrouper::windowIndex(double t) const {
  return static_cast<long long>(std::floor((t - origin_) / params_.window));
}

void InventoryGrouper::emit(long long index, std::vector<TagReadData> reads, std::vector<InventoryRound>& out) {
  InventoryRound round;
  round.stamp = origin_ + (index + 1) * params_.window;
  round.base_frame = params_.base_frame;
  round.reader = params_.reader;
  round.antennas = params_.antennas;
  round.reads = std::move(reads);
  out.push_back(std::move(round));
  ++emitted_;
}

void InventoryGrouper::closeUpTo(long long index, std::vector<InventoryRound>& out) {
  if (index <= current_) return;
  if (!open_.empty() || params_.emit_empty_rounds) emit(current_, std::move(open_), out);
  open_.clear();
  if (params_.emit_empty_rounds) {
    const long long last = std::min(index - 1, current_ + params_.max_empty_rounds);
    for (long long w = current_ + 1; w <= last; ++w) emit(w, {}, out);
  }
  current_ = index;
}

void InventoryGrouper::add(const TagReadData& read, std::vector<InventoryRound>& out) {
  if (!std::isfinite(read.stamp)) throw std::invalid_argument("InventoryGrouper: read stamp is not finite");
  if (std::find(params_.antennas.begin(), params_.antennas.end(), read.antenna) == params_.antennas.end()) {
    throw std::invalid_argument("InventoryGrouper: read from antenna '" + read.antenna +
                                "', which is not among the configured antennas");
  }
  if (!started_) {
    started_ = true;
    origin_ = read.stamp;
    current_ = 0;
  }
  const long long index = windowIndex(read.stamp);
  if (index < current_) ++late_;
  closeUpTo(index, out);
  open_.push_back(read);
}

void InventoryGrouper::advanceTo(double t, std::vector<InventoryRound>& out) {
  if (!started_ || !std::isfinite(t)) return;
  closeUpTo(windowIndex(t), out);
}

void InventoryGrouper::flush(std::vector<InventoryRound>& out) {
  if (!started_) return;
  if (!open_.empty() || params_.emit_empty_rounds) emit(current_, std::move(open_), out);
  open_.clear();
  ++current_;
}

}  // namespace rfid_sensor_model
