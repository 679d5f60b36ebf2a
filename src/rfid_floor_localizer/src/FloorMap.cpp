#include "rfid_floor_localizer/FloorMap.h"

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
  std::ostringstream s;
  s << std::uppercase << std::hex;
  s.width(grid.uid_digits);
  s.fill('0');
  s << index;
  return normalizeUid(grid.uid_prefix) + s.str();
}

FloorMap FloorMap::fromGrid(const FloorGridDefinition& grid) {
  if (!grid.origin.allFinite()) throw std::invalid_argument("grid.origin must be finite");
  if (!(grid.pitch > 0.0) || !std::isfinite(grid.pitch)) {
    throw std::invalid_argument("grid.pitch must be finite and > 0 m, got " + std::to_string(grid.pitch));
  }
  if (grid.rows < 1 || grid.columns < 1) {
    throw std::invalid_argument("grid.rows and grid.columns must be >= 1, got " + std::to_string(grid.rows) +
                                " x " + std::to_string(grid.columns));
  }
  const std::uint64_t count = static_cast<std::uint64_t>(grid.rows) * static_cast<std::uint64_t>(grid.columns);
  if (count > 10000000u) throw std::invalid_argument("grid has more than 10^7 tags");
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
  return fromTags(std::move(tags));
}

FloorMap FloorMap::fromTags(std::vector<FloorTag> tags) {
  FloorMap map;
  map.by_uid_.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) {
    FloorTag& t = tags[i];
    t.uid = normalizeUid(t.uid);
    if (t.uid.empty() || !isHex(t.uid)) {
      throw std::invalid_argument("tag " + std::to_string(i) + ": UID must be non-empty hex, got '" + t.uid + "'");
    }
    if (!t.position.allFinite()) throw std::invalid_argument("tag " + t.uid + ": position is not finite");
    if (!map.by_uid_.emplace(t.uid, i).second) throw std::invalid_argument("duplicate tag UID " + t.uid);
  }
  map.tags_ = std::move(tags);
  map.buildIndex();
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
  auto fail = [&](const std::string& problem) -> std::runtime_error {
    return std::runtime_error("floor map " + path + ": " + problem);
  };
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw fail(std::string("cannot read: ") + e.what());
  }
  if (!root.IsMap()) throw fail("top level must be a mapping with 'grid' and/or 'tags'");
  if (root["frame"] && root["frame"].as<std::string>("") != "map") {
    throw fail("frame must be 'map', got '" + root["frame"].as<std::string>("") + "'");
  }
  if (!root["grid"] && !root["tags"]) throw fail("neither 'grid' nor 'tags' given");
  std::vector<FloorTag> tags;
  try {
    if (const YAML::Node g = root["grid"]) {
      if (!g.IsMap()) throw fail("'grid' must be a mapping");
      for (const char* key : {"origin", "pitch", "rows", "columns", "uid_prefix"}) {
        if (!g[key]) throw fail(std::string("grid.") + key + " is missing");
      }
      FloorGridDefinition def;
      const YAML::Node o = g["origin"];
      if (!o.IsSequence() || o.size() != 2) throw fail("grid.origin must be [x, y]");
      def.origin = Eigen::Vector2d(o[0].as<double>(), o[1].as<double>());
      def.pitch = g["pitch"].as<double>();
      def.rows = g["rows"].as<int>();
      def.columns = g["columns"].as<int>();
      def.uid_prefix = g["uid_prefix"].as<std::string>();
      if (g["uid_first"]) def.uid_first = g["uid_first"].as<std::uint64_t>();
      if (g["uid_digits"]) def.uid_digits = g["uid_digits"].as<int>();
      const FloorMap grid = fromGrid(def);
      tags = grid.tags();
    }
    if (const YAML::Node list = root["tags"]) {
      if (!list.IsSequence()) throw fail("'tags' must be a list");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node t = list[i];
        if (!t.IsMap() || !t["epc"] || !t["position"]) {
          throw fail("tags[" + std::to_string(i) + "] needs 'epc' and 'position'");
        }
        const YAML::Node p = t["position"];
        if (!p.IsSequence() || p.size() < 2 || p.size() > 3) {
          throw fail("tags[" + std::to_string(i) + "].position must be [x, y] or [x, y, z]");
        }
        tags.push_back({t["epc"].as<std::string>(), Eigen::Vector2d(p[0].as<double>(), p[1].as<double>())});
      }
    }
    return fromTags(std::move(tags));
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  } catch (const YAML::Exception& e) {
    throw fail(std::string("bad value: ") + e.what());
  }
}

}  // namespace rfid_floor_localizer
