// The site's map from the maps of N shard mappers (each keeps the tags with fnv1a64(EPC) % N == its index,
// TagMapperParams::shard_count / shard_index). Shards own disjoint tags, so the union is the site map; an
// EPC reported by two shards (a shard restarted with another shard_count, a stale map file) is counted and
// resolved to the report with the later last detection, then the one with more detections.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rfid_tag_mapper/SiteZones.h"
#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

struct SiteSummary {
  std::size_t tags = 0;
  std::size_t converged = 0;
  std::size_t moved = 0;
  // Tags whose last detection is more than stale_after before `now`, and tags without a known last
  // detection (resumed from an old map file).
  std::size_t not_seen_recently = 0;
  std::size_t last_seen_unknown = 0;
  std::vector<std::string> not_seen_recently_epcs;  // the first max_listed, by EPC
  // Tags per zone, in the zones' order; outside_zones: estimates in no zone.
  std::vector<std::pair<std::string, std::size_t>> per_zone;
  std::size_t outside_zones = 0;
  std::size_t shards_reporting = 0, shards = 0;
  std::size_t duplicate_epcs = 0;
};

class TagMapMerger {
 public:
  explicit TagMapMerger(int shards);  // throws std::invalid_argument unless shards >= 1
  int shards() const { return static_cast<int>(maps_.size()); }

  // Replaces shard `index`'s map by `tags` (any order). Throws std::out_of_range for a bad index.
  void setShardMap(int index, std::vector<TagEstimate> tags, double stamp);
  bool hasShard(int index) const { return received_.at(index); }
  double shardStamp(int index) const { return stamps_.at(index); }
  double newestStamp() const;  // of all shards' maps (-1 before the first)

  // The union, sorted by EPC (recomputed when a shard's map changed).
  const std::vector<TagEstimate>& merged();
  std::size_t duplicateEpcs();  // EPCs in more than one shard's map at the last merge

  SiteSummary summarize(const SiteZones& zones, double now, double stale_after, std::size_t max_listed = 20);

 private:
  std::vector<std::vector<TagEstimate>> maps_;
  std::vector<bool> received_;
  std::vector<double> stamps_;
  std::vector<TagEstimate> merged_;
  std::size_t duplicates_ = 0;
  bool dirty_ = true;
};

}  // namespace rfid_tag_mapper
