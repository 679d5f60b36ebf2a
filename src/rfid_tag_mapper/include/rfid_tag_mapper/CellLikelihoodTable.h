// Per-cell log-likelihoods of one antenna model, so that a measurement update costs a cell lookup per
// particle instead of an exp: log p(m | cell) for each RSS value seen (readers report quantised RSS, so few
// distinct values occur) and log p(m- | cell). Values come from AntennaModel's own lookups, index = cell + 1
// (slot 0: outside the grid). Thread-safe: tables are built once under a lock and never change.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <rfid_sensor_model/AntennaModel.h>

namespace rfid_tag_mapper {

class CellLikelihoodTable {
 public:
  using Table = std::vector<float>;
  // max_cached: distinct RSS values kept; beyond it, detection() computes tables without caching them.
  // exponent: every log-likelihood is multiplied by it (1: the paper's Bayes update; < 1 tempers the
  // updates, because successive reads of a tag are not independent as Eq. 3 assumes).
  explicit CellLikelihoodTable(std::shared_ptr<const rfid_sensor_model::AntennaModel> model,
                               std::size_t max_cached = 512, double exponent = 1.0);

  const rfid_sensor_model::AntennaModel& model() const { return *model_; }
  // log p(m | cell) for a detection with `rssi` dBm (NaN: detection rate only).
  std::shared_ptr<const Table> detection(double rssi) const;
  // log p(m- | cell).
  const Table& miss() const { return *miss_; }
  std::size_t cachedTables() const;

 private:
  std::shared_ptr<const Table> build(double rssi) const;

  std::shared_ptr<const rfid_sensor_model::AntennaModel> model_;
  std::size_t max_cached_;
  double exponent_;
  std::shared_ptr<const Table> miss_;
  mutable std::mutex mutex_;
  mutable std::map<std::uint64_t, std::shared_ptr<const Table>> by_rssi_;
};

}  // namespace rfid_tag_mapper
