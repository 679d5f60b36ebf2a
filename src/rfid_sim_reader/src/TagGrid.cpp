#include "rfid_sim_reader/TagGrid.h"

#include <cmath>

namespace rfid_sim_reader {

TagGrid::TagGrid(const std::vector<Eigen::Vector3d>& positions, double cell_size)
    : cell_(cell_size), positions_(positions) {
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const auto ix = static_cast<long long>(std::floor(positions_[i].x() / cell_));
    const auto iy = static_cast<long long>(std::floor(positions_[i].y() / cell_));
    cells_[key(ix, iy)].push_back(i);
  }
}

void TagGrid::query(const Eigen::Vector2d& c, double radius, std::vector<std::size_t>& out) const {
  const auto x0 = static_cast<long long>(std::floor((c.x() - radius) / cell_));
  const auto x1 = static_cast<long long>(std::floor((c.x() + radius) / cell_));
  const auto y0 = static_cast<long long>(std::floor((c.y() - radius) / cell_));
  const auto y1 = static_cast<long long>(std::floor((c.y() + radius) / cell_));
  const double r2 = radius * radius;
  for (long long ix = x0; ix <= x1; ++ix)
    for (long long iy = y0; iy <= y1; ++iy) {
      auto it = cells_.find(key(ix, iy));
      if (it == cells_.end()) continue;
      for (std::size_t i : it->second) {
        const double dx = positions_[i].x() - c.x(), dy = positions_[i].y() - c.y();
        // Cells of different (ix, iy) may share a hash bucket: the distance test also filters those.
        if (dx * dx + dy * dy <= r2 && std::floor(positions_[i].x() / cell_) == ix &&
            std::floor(positions_[i].y() / cell_) == iy)
          out.push_back(i);
      }
    }
}

}  // namespace rfid_sim_reader
