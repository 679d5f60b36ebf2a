#include "rfid_tag_mapper/TagMapMerger.h"

#include <algorithm>
#include <stdexcept>

namespace rfid_tag_mapper {

TagMapMerger::TagMapMerger(int shards) {
  if (shards < 1) throw std::invalid_argument("shards must be >= 1, got " + std::to_string(shards));
  maps_.resize(shards);
  received_.assign(shards, false);
  stamps_.assign(shards, -1.0);
}

void TagMapMerger::setShardMap(int index, std::vector<TagEstimate> tags, double stamp) {
  if (index < 0 || index >= shards()) {
    throw std::out_of_range("shard index " + std::to_string(index) + " outside [0, " + std::to_string(shards() - 1) + "]");
  }
  maps_[index] = std::move(tags);
  received_[index] = true;
  stamps_[index] = stamp;
  dirty_ = true;
}

double TagMapMerger::newestStamp() const { return *std::max_element(stamps_.begin(), stamps_.end()); }

const std::vector<TagEstimate>& TagMapMerger::merged() {
  if (!dirty_) return merged_;
  merged_.clear();
  std::size_t total = 0;
  for (const auto& m : maps_) total += m.size();
  merged_.reserve(total);
  for (const auto& m : maps_) merged_.insert(merged_.end(), m.begin(), m.end());
  // By EPC; equal EPCs: the preferred report first (later last detection, then more detections).
  std::sort(merged_.begin(), merged_.end(), [](const TagEstimate& a, const TagEstimate& b) {
    if (a.epc != b.epc) return a.epc < b.epc;
    if (a.last_seen != b.last_seen) return a.last_seen > b.last_seen;
    return a.detections > b.detections;
  });
  const auto end = std::unique(merged_.begin(), merged_.end(),
                               [](const TagEstimate& a, const TagEstimate& b) { return a.epc == b.epc; });
  duplicates_ = static_cast<std::size_t>(merged_.end() - end);
  merged_.erase(end, merged_.end());
  dirty_ = false;
  return merged_;
}

std::size_t TagMapMerger::duplicateEpcs() {
  merged();
  return duplicates_;
}

SiteSummary TagMapMerger::summarize(const SiteZones& zones, double now, double stale_after, std::size_t max_listed) {
  SiteSummary s;
  const auto& tags = merged();
  s.tags = tags.size();
  s.shards = maps_.size();
  s.shards_reporting = static_cast<std::size_t>(std::count(received_.begin(), received_.end(), true));
  s.duplicate_epcs = duplicates_;
  std::vector<std::size_t> per_zone(zones.zones().size(), 0);
  for (const auto& t : tags) {
    if (t.converged) ++s.converged;
    if (t.moves > 0) ++s.moved;
    if (t.last_seen < 0.0) {
      ++s.last_seen_unknown;
    } else if (now - t.last_seen > stale_after) {
      ++s.not_seen_recently;
      if (s.not_seen_recently_epcs.size() < max_listed) s.not_seen_recently_epcs.push_back(t.epc);
    }
    const int z = zones.zoneOf(t.position);
    if (z < 0) {
      ++s.outside_zones;
    } else {
      ++per_zone[z];
    }
  }
  for (std::size_t i = 0; i < per_zone.size(); ++i) s.per_zone.emplace_back(zones.zones()[i].name, per_zone[i]);
  return s;
}

}  // namespace rfid_tag_mapper
