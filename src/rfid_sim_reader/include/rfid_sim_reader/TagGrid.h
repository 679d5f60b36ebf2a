// Uniform 2D bucket grid over the tags' x/y positions: the readers only evaluate tags that can possibly
// be in range, which keeps a 10,000-tag warehouse as fast as a 65-tag lab.
#pragma once

#include <Eigen/Core>

#include <unordered_map>
#include <vector>

namespace rfid_sim_reader {

class TagGrid {
 public:
  TagGrid(const std::vector<Eigen::Vector3d>& positions, double cell_size);
  // Indices of all tags whose x/y lies within `radius` of `center` (x/y), appended to `out`.
  void query(const Eigen::Vector2d& center, double radius, std::vector<std::size_t>& out) const;

 private:
  long long key(long long ix, long long iy) const { return ix * 73856093LL ^ iy * 19349663LL; }
  double cell_;
  std::vector<Eigen::Vector3d> positions_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace rfid_sim_reader
