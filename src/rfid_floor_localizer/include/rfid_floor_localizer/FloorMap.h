// The known floor: HF tags with their UIDs and positions in the map frame (Heß & Röhrig, Sect. 2 and 5.1).
// A NaviFloor roll ships with a map, either as a regular grid or as an explicit list; both are accepted.
//
// YAML (either or both of `grid` and `tags`; a UID may appear only once):
//   frame: map
//   grid:
//     origin: [x0, y0]      # position of the tag in row 0, column 0 (m)
//     pitch: 0.25           # distance between neighbouring tags (m)
//     rows: 20              # along +y
//     columns: 30           # along +x
//     uid_prefix: "E0040150"  # upper-case hex, prepended to every UID
//     uid_first: 0            # index of tag (0, 0); tag (r, c) has index uid_first + r * columns + c
//     uid_digits: 8           # index written as upper-case hex, zero-padded to this many digits
//   tags:                   # the world file schema of doc/CONTRACTS.md; z is ignored
//     - {epc: "E004015000000000", position: [0.0, 0.0, 0.0]}
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace rfid_floor_localizer {

struct FloorTag {
  std::string uid;             // upper-case hex
  Eigen::Vector2d position;    // map frame, m
};

struct FloorGridDefinition {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double pitch = 0.25;
  int rows = 1;
  int columns = 1;
  std::string uid_prefix;
  std::uint64_t uid_first = 0;
  int uid_digits = 8;
};

class FloorMap {
 public:
  FloorMap() = default;
  // Throws std::invalid_argument on an invalid definition, empty or non-hex UIDs, duplicates, NaN.
  static FloorMap fromGrid(const FloorGridDefinition& grid);
  // `places` (optional, one per tag) names where each tag came from in the messages.
  static FloorMap fromTags(std::vector<FloorTag> tags, const std::vector<std::string>* places = nullptr);
  // Throws std::runtime_error "<path>: <place> (line n): <problem>" on unreadable or invalid
  // files: unknown or duplicate keys, missing fields, wrong types, non-finite numbers, wrong sizes,
  // duplicate UIDs or positions (within 1 mm), more than kMaxTags tags, YAML syntax errors (truncation).
  static FloorMap loadYaml(const std::string& path);

  // A 125 m x 125 m floor at 250 mm; bounds the loading time (about 1 s with sanitizers) and memory.
  static constexpr long long kMaxTags = 250000;
  static constexpr double kMaxCoordinate = 1.0e6;     // m
  static constexpr double kMinSpacing = 1.0e-3;       // m: closer tags are duplicates

  // UID of the grid tag (row, column) under `grid`'s scheme.
  static std::string gridUid(const FloorGridDefinition& grid, int row, int column);

  // nullptr for a UID that is not on the floor. Case-insensitive on hex digits.
  const FloorTag* find(const std::string& uid) const;
  const std::vector<FloorTag>& tags() const { return tags_; }
  std::size_t size() const { return tags_.size(); }
  bool empty() const { return tags_.empty(); }
  // Smallest distance between two tags (m); infinity with fewer than two tags. Two tags in one read of an
  // antenna whose area is smaller than this are impossible.
  double minimumSpacing() const { return min_spacing_; }

  // Calls f(const FloorTag&) for every tag within `radius` of `p` (and possibly a few more within the
  // same index cells: callers test the distance themselves). O(1) for bounded radius.
  template <class F>
  void forEachTagNear(const Eigen::Vector2d& p, double radius, F&& f) const {
    if (tags_.empty()) return;
    const int c0 = std::max(cellFloor(p.x() - radius, lo_.x()), 0);
    const int c1 = std::min(cellFloor(p.x() + radius, lo_.x()), cells_x_ - 1);
    const int r0 = std::max(cellFloor(p.y() - radius, lo_.y()), 0);
    const int r1 = std::min(cellFloor(p.y() + radius, lo_.y()), cells_y_ - 1);
    if (c0 > c1 || r0 > r1) return;
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const std::size_t cell = static_cast<std::size_t>(r) * cells_x_ + c;
        for (std::uint32_t i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) f(tags_[cell_tags_[i]]);
      }
    }
  }

 private:
  // The grid's tags (validated definition), without building a map.
  static std::vector<FloorTag> gridTags(const FloorGridDefinition& grid);
  void buildIndex();
  // Cell containing coordinate v, saturated far outside the index so that int conversion stays defined.
  int cellFloor(double v, double lo) const {
    const double f = std::floor((v - lo) / cell_size_);
    if (!std::isfinite(f)) return -1;
    return static_cast<int>(std::clamp(f, -1.0, 1.0e9));
  }

  std::vector<FloorTag> tags_;
  std::unordered_map<std::string, std::size_t> by_uid_;
  double min_spacing_ = 0.0;
  // Bucket grid over the tags' bounding box (compressed rows: cell_start_ indexes cell_tags_).
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  double cell_size_ = 0.25;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_tags_;
};

}  // namespace rfid_floor_localizer
