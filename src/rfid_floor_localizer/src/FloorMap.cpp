#include "rfid_floor_localizer/FloorMap.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/YamlMap.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rfid_floor_localizer {
namespace {

std::string normalizeUid(const std::string& uid) {
  std::string out = uid;
  for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return out;
}

bool isHex(const std::string& s) {
  for (char ch : s) {
    if (!std::isxdigit(static_cast<unsigned char>(ch))) return false;
  }
  return true;
}

}  // namespace

std::string FloorMap::gridUid(const FloorGridDefinition& grid, int row, int column) {
  const std::uint64_t index =
      grid.uid_first + static_cast<std::uint64_t>(row) * static_cast<std::uint64_t>(grid.columns) + column;
  // By hand, not with a stream: a large floor has 10^5 tags and the stream dominated its loading time.
  static const char* kHex = "0123456789ABCDEF";
  char digits[16];
  int n = 0;
  for (std::uint64_t v = index; n < 16 && (v != 0 || n < grid.uid_digits); v >>= 4) digits[n++] = kHex[v & 15u];
  std::string uid = normalizeUid(grid.uid_prefix);
  uid.reserve(uid.size() + static_cast<std::size_t>(n));
  while (n > 0) uid += digits[--n];
  return uid;
}

FloorMap FloorMap::fromGrid(const FloorGridDefinition& grid) { return fromTags(gridTags(grid)); }

std::vector<FloorTag> FloorMap::gridTags(const FloorGridDefinition& grid) {
  if (!grid.origin.allFinite()) throw std::invalid_argument("grid.origin must be finite");
  if (!(grid.pitch > 0.0) || !std::isfinite(grid.pitch)) {
    throw std::invalid_argument("grid.pitch must be finite and > 0 m, got " + std::to_string(grid.pitch));
  }
  if (grid.rows < 1 || grid.columns < 1) {
    throw std::invalid_argument("grid.rows and grid.columns must be >= 1, got " + std::to_string(grid.rows) +
                                " x " + std::to_string(grid.columns));
  }
  const std::uint64_t count = static_cast<std::uint64_t>(grid.rows) * static_cast<std::uint64_t>(grid.columns);
  if (count > static_cast<std::uint64_t>(kMaxTags)) {
    throw std::invalid_argument("grid has more than " + std::to_string(kMaxTags) + " tags");
  }
  const Eigen::Vector2d far = grid.origin.cwiseAbs() + grid.pitch * Eigen::Vector2d(grid.columns, grid.rows);
  if (!(far.maxCoeff() <= kMaxCoordinate)) {
    throw std::invalid_argument("grid reaches beyond +-10^6 m");
  }
  if (grid.uid_digits < 1 || grid.uid_digits > 16) {
    throw std::invalid_argument("grid.uid_digits must be in [1, 16], got " + std::to_string(grid.uid_digits));
  }
  if (!isHex(grid.uid_prefix)) throw std::invalid_argument("grid.uid_prefix must be hex, got '" + grid.uid_prefix + "'");
  const std::uint64_t last = grid.uid_first + count - 1;
  if (last < grid.uid_first ||
      (grid.uid_digits < 16 && last >= (std::uint64_t{1} << (4 * grid.uid_digits)))) {
    throw std::invalid_argument("grid.uid_digits = " + std::to_string(grid.uid_digits) +
                                " hex digits cannot hold the last tag index " + std::to_string(last));
  }
  std::vector<FloorTag> tags;
  tags.reserve(count);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.columns; ++c) {
      tags.push_back({gridUid(grid, r, c), grid.origin + grid.pitch * Eigen::Vector2d(c, r)});
    }
  }
  return tags;
}

FloorMap FloorMap::fromTags(std::vector<FloorTag> tags, const std::vector<std::string>* places) {
  auto where = [&](std::size_t i) {
    return places != nullptr && i < places->size() ? (*places)[i] : "tag " + std::to_string(i);
  };
  if (tags.size() > static_cast<std::size_t>(kMaxTags)) {
    throw std::invalid_argument("more than " + std::to_string(kMaxTags) + " tags");
  }
  FloorMap map;
  map.by_uid_.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) {
    FloorTag& t = tags[i];
    t.uid = normalizeUid(t.uid);
    if (t.uid.empty() || !isHex(t.uid)) {
      throw std::invalid_argument(where(i) + ": UID must be non-empty hex, got '" + t.uid + "'");
    }
    if (!t.position.allFinite()) throw std::invalid_argument(where(i) + ": tag " + t.uid + ": position is not finite");
    // Far beyond any floor; keeps the bucket index arithmetic finite.
    if (!(t.position.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      throw std::invalid_argument(where(i) + ": tag " + t.uid + ": position beyond +-10^6 m");
    }
    const auto [it, inserted] = map.by_uid_.emplace(t.uid, i);
    if (!inserted) throw std::invalid_argument(where(i) + ": duplicate tag UID " + t.uid + " (also " + where(it->second) + ")");
  }
  map.tags_ = std::move(tags);
  map.buildIndex();
  // Two tags in one place would make every read of there ambiguous: a copy-paste error in the file.
  if (map.min_spacing_ < kMinSpacing) {
    for (std::size_t i = 0; i < map.tags_.size(); ++i) {
      map.forEachTagNear(map.tags_[i].position, kMinSpacing, [&](const FloorTag& o) {
        const std::size_t j = static_cast<std::size_t>(&o - map.tags_.data());
        if (j > i && (o.position - map.tags_[i].position).norm() < kMinSpacing) {
          throw std::invalid_argument(where(j) + ": tag " + o.uid + " lies within 1 mm of tag " + map.tags_[i].uid +
                                      " (" + where(i) + "): duplicate position");
        }
      });
    }
  }
  return map;
}

void FloorMap::buildIndex() {
  min_spacing_ = std::numeric_limits<double>::infinity();
  if (tags_.empty()) return;
  Eigen::Vector2d lo = tags_.front().position, hi = lo;
  for (const auto& t : tags_) {
    lo = lo.cwiseMin(t.position);
    hi = hi.cwiseMax(t.position);
  }
  // Cells of about one tag each keep the bucket lists short on grids and sparse lists alike.
  const double extent = std::max((hi - lo).maxCoeff(), 1e-3);
  cell_size_ = std::max(extent / std::sqrt(static_cast<double>(tags_.size())), 0.05);
  lo_ = lo;
  cells_x_ = static_cast<int>((hi.x() - lo.x()) / cell_size_) + 1;
  cells_y_ = static_cast<int>((hi.y() - lo.y()) / cell_size_) + 1;
  const std::size_t cells = static_cast<std::size_t>(cells_x_) * cells_y_;
  std::vector<std::uint32_t> cell_of(tags_.size());
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < tags_.size(); ++i) {
    const int c = std::min(cellFloor(tags_[i].position.x(), lo_.x()), cells_x_ - 1);
    const int r = std::min(cellFloor(tags_[i].position.y(), lo_.y()), cells_y_ - 1);
    cell_of[i] = static_cast<std::uint32_t>(static_cast<std::size_t>(r) * cells_x_ + c);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_tags_.assign(tags_.size(), 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < tags_.size(); ++i) cell_tags_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);

  // Nearest neighbour of each tag through the index (neighbouring cells first, widening until found).
  for (std::size_t i = 0; i < tags_.size() && tags_.size() > 1; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (double radius = cell_size_; best == std::numeric_limits<double>::infinity(); radius *= 2.0) {
      forEachTagNear(tags_[i].position, radius, [&](const FloorTag& o) {
        if (&o != &tags_[i]) best = std::min(best, (o.position - tags_[i].position).norm());
      });
      if (radius > 2.0 * extent + 1.0) break;
    }
    min_spacing_ = std::min(min_spacing_, best);
  }
}

const FloorTag* FloorMap::find(const std::string& uid) const {
  auto it = by_uid_.find(uid);
  if (it == by_uid_.end()) {
    bool lower = false;
    for (char ch : uid) lower |= std::islower(static_cast<unsigned char>(ch)) != 0;
    if (!lower) return nullptr;
    it = by_uid_.find(normalizeUid(uid));
    if (it == by_uid_.end()) return nullptr;
  }
  return &tags_[it->second];
}

FloorMap FloorMap::loadYaml(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  // The world file schema (doc/CONTRACTS.md) is accepted as it is: its simulator-only keys are ignored.
  for (const char* ignored : {"name", "bounds", "obstacles"}) {
    if (root.has(ignored)) root.take(ignored);
  }
  if (root.has("frame") && root.text("frame") != "map") {
    root.fail(root.node()["frame"], "'frame' must be 'map', got '" + root.node()["frame"].Scalar() + "'");
  }
  if (!root.has("grid") && !root.has("tags")) root.fail(root.node(), "neither 'grid' nor 'tags' given");
  std::vector<FloorTag> tags;
  std::vector<std::string> places;  // where each tag came from, for the messages of fromTags
  if (root.has("grid")) {
    const YAML::Node grid_node = root.node()["grid"];
    rfid_core::YamlMap g = root.map("grid");
    FloorGridDefinition def;
    const std::vector<double> o = g.numbers("origin", 2);
    def.origin = Eigen::Vector2d(o[0], o[1]);
    def.pitch = g.number("pitch");
    def.rows = static_cast<int>(g.integer("rows", 1, kMaxTags));
    def.columns = static_cast<int>(g.integer("columns", 1, kMaxTags));
    def.uid_prefix = g.text("uid_prefix");
    def.uid_first = g.unsignedInteger("uid_first", def.uid_first);
    if (g.has("uid_digits")) def.uid_digits = static_cast<int>(g.integer("uid_digits", 1, 16));
    g.finish();
    try {
      tags = gridTags(def);
    } catch (const std::invalid_argument& e) {
      root.fail(grid_node, std::string("grid: ") + e.what());
    }
    places.assign(tags.size(), "grid");
  }
  if (root.has("tags")) {
    const YAML::Node list = root.sequence("tags");
    if (tags.size() + list.size() > static_cast<std::size_t>(kMaxTags)) {
      root.fail(list, "more than " + std::to_string(kMaxTags) + " tags");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      rfid_core::YamlMap t = root.element(list[i], i, "tags");
      // `normal` (tag orientation) belongs to the world schema; the floor localizer does not use it.
      if (t.has("normal")) t.take("normal");
      const YAML::Node position = t.has("position") ? t.node()["position"] : YAML::Node();
      if (position && position.IsSequence() && (position.size() < 2 || position.size() > 3)) {
        t.fail(position, "'position' must have 2 or 3 numbers, has " + std::to_string(position.size()));
      }
      const std::vector<double> p = t.numbers("position", -1);
      tags.push_back({t.text("epc"), Eigen::Vector2d(p[0], p[1])});
      t.finish();
      places.push_back("tags[" + std::to_string(i) + "] (line " + std::to_string(list[i].Mark().line + 1) + ")");
    }
  }
  root.finish();
  try {
    return fromTags(std::move(tags), &places);
  } catch (const std::invalid_argument& e) {
    throw rfid_core::ConfigError(path + ": " + e.what());
  }
}

}  // namespace rfid_floor_localizer
