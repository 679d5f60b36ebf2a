#include "rfid_sensor_model/InventoryGrouper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_sensor_model {

void InventoryGrouperParams::addParameters(rfid_core::ParameterTable& t) {
  t.add("window", window, 0.001, 3600.0, "s; reads within one window form one inventory round");
  t.addText("base_frame", base_frame, false, "frame of the published inventories (the antennas' parent)");
  t.addText("reader", reader, false, "reader id in the inventories and on /diagnostics");
  t.addTexts("antenna_frames", antennas, "tf frame of antenna port 1, 2, ... (every round queries all)");
  t.add("emit_empty_rounds", emit_empty_rounds, "publish rounds without reads (negative information)");
  t.add("max_empty_rounds", max_empty_rounds, 0, 1000000, "empty rounds per gap at most");
}

void InventoryGrouperParams::validate() const {
  InventoryGrouperParams copy = *this;
  rfid_core::ParameterTable t("InventoryGrouper");
  copy.addParameters(t);
  t.validate();
  if (antennas.empty()) throw std::invalid_argument("InventoryGrouper: antennas must name at least one frame");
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
