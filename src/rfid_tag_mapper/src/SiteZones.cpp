#include "rfid_tag_mapper/SiteZones.h"

#include <rfid_core/ConfigError.h>
#include <rfid_core/YamlMap.h>

#include <set>
#include <stdexcept>

namespace rfid_tag_mapper {

SiteZones::SiteZones(std::vector<SiteZone> zones) : zones_(std::move(zones)) {
  std::set<std::string> names;
  for (const auto& z : zones_) {
    if (z.name.empty()) throw std::invalid_argument("a zone needs a non-empty name");
    if (!names.insert(z.name).second) throw std::invalid_argument("zone '" + z.name + "' appears twice");
    if (!(z.min.array() <= z.max.array()).all() || !z.min.allFinite() || !z.max.allFinite()) {
      throw std::invalid_argument("zone '" + z.name + "': min must be finite and <= max on every axis");
    }
  }
}

SiteZones SiteZones::load(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  const YAML::Node list = root.sequence("zones");
  root.finish();
  std::vector<SiteZone> zones;
  for (std::size_t i = 0; i < list.size(); ++i) {
    rfid_core::YamlMap m = root.element(list[i], i, "zones");
    SiteZone z;
    z.name = m.text("name");
    z.min = m.vector3("min");
    z.max = m.vector3("max");
    m.finish();
    zones.push_back(std::move(z));
  }
  try {
    return SiteZones(std::move(zones));
  } catch (const std::invalid_argument& e) {
    throw rfid_core::ConfigError(path + ": " + e.what());
  }
}

int SiteZones::zoneOf(const Eigen::Vector3d& p) const {
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    if ((p.array() >= zones_[i].min.array()).all() && (p.array() <= zones_[i].max.array()).all()) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace rfid_tag_mapper
