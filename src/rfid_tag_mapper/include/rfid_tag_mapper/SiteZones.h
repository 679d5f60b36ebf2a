// Named zones of a site (aisles, departments): axis-aligned boxes in the map frame, for the site summary's
// tags per zone. A zones file:
//   zones: [{name: aisle_01, min: [x, y, z], max: [x, y, z]}, ...]
// A position belongs to the first zone (in file order) whose box holds it (bounds inclusive), or to none.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rfid_tag_mapper {

struct SiteZone {
  std::string name;
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
};

class SiteZones {
 public:
  SiteZones() = default;
  // Throws std::invalid_argument for an empty name, a duplicate name or min > max on an axis.
  explicit SiteZones(std::vector<SiteZone> zones);
  // Throws std::runtime_error naming the file, the zone and the problem.
  static SiteZones load(const std::string& path);

  const std::vector<SiteZone>& zones() const { return zones_; }
  // Index into zones() of the first zone holding p, or -1.
  int zoneOf(const Eigen::Vector3d& p) const;

 private:
  std::vector<SiteZone> zones_;
};

}  // namespace rfid_tag_mapper
