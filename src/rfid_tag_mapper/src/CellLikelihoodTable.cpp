#include "rfid_tag_mapper/CellLikelihoodTable.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rfid_tag_mapper {

namespace {
std::uint64_t rssiKey(double rssi) {
  if (std::isnan(rssi)) return ~std::uint64_t{0};
  std::uint64_t key;
  std::memcpy(&key, &rssi, sizeof key);
  return key;
}
}  // namespace

CellLikelihoodTable::CellLikelihoodTable(std::shared_ptr<const rfid_sensor_model::AntennaModel> model,
                                         std::size_t max_cached, double exponent)
    : model_(std::move(model)), max_cached_(max_cached), exponent_(exponent) {
  if (!model_) throw std::invalid_argument("CellLikelihoodTable: no model");
  if (!(exponent_ > 0.0 && exponent_ <= 1.0)) throw std::invalid_argument("likelihood_exponent must be in (0, 1]");
  const int cells = model_->cellCount();
  auto miss = std::make_shared<Table>(cells + 1);
  for (int c = -1; c < cells; ++c) (*miss)[c + 1] = static_cast<float>(exponent_ * std::log(model_->missLikelihood(c)));
  miss_ = std::move(miss);
}

std::shared_ptr<const CellLikelihoodTable::Table> CellLikelihoodTable::build(double rssi) const {
  const int cells = model_->cellCount();
  auto table = std::make_shared<Table>(cells + 1);
  for (int c = -1; c < cells; ++c) {
    (*table)[c + 1] = static_cast<float>(exponent_ * std::log(model_->detectionLikelihood(c, rssi)));
  }
  return table;
}

std::shared_ptr<const CellLikelihoodTable::Table> CellLikelihoodTable::detection(double rssi) const {
  const std::uint64_t key = rssiKey(rssi);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = by_rssi_.find(key);
    if (it != by_rssi_.end()) return it->second;
  }
  auto table = build(rssi);  // outside the lock: other threads keep reading
  std::lock_guard<std::mutex> lock(mutex_);
  if (by_rssi_.size() < max_cached_) by_rssi_.emplace(key, table);
  return table;
}

std::size_t CellLikelihoodTable::cachedTables() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return by_rssi_.size();
}

}  // namespace rfid_tag_mapper
