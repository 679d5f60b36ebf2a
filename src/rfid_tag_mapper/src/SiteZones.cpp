#include "rfid_tag_mapper/SiteZones.h"

#include <yaml-cpp/yaml.h>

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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("zones " + path + ": " + e.what());
  }
  const auto fail = [&](const std::string& what) { throw std::runtime_error("zones " + path + ": " + what); };
  if (!root.IsMap() || !root["zones"] || !root["zones"].IsSequence()) fail("needs a list 'zones'");
  for (const auto& entry : root) {
    if (entry.first.Scalar() != "zones") fail("unknown key '" + entry.first.Scalar() + "' (allowed: zones)");
  }
  std::vector<SiteZone> zones;
  for (std::size_t i = 0; i < root["zones"].size(); ++i) {
    const YAML::Node n = root["zones"][i];
    const std::string where = "zones[" + std::to_string(i) + "]";
    if (!n.IsMap()) fail(where + " must be a map with name, min, max");
    SiteZone z;
    try {
      for (const auto& entry : n) {
        const std::string key = entry.first.Scalar();
        if (key != "name" && key != "min" && key != "max") fail(where + ": unknown key '" + key + "' (allowed: name, min, max)");
      }
      if (!n["name"] || !n["min"] || !n["max"]) fail(where + ": needs name, min and max");
      z.name = n["name"].as<std::string>();
      for (const auto& [key, v] : {std::make_pair("min", &z.min), std::make_pair("max", &z.max)}) {
        const YAML::Node xyz = n[key];
        if (!xyz.IsSequence() || xyz.size() != 3) fail(where + "." + key + ": must be 3 numbers [x, y, z]");
        for (int k = 0; k < 3; ++k) (*v)[k] = xyz[k].as<double>();
      }
    } catch (const YAML::Exception& e) {
      fail(where + ": " + e.what());
    }
    zones.push_back(std::move(z));
  }
  try {
    return SiteZones(std::move(zones));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return {};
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
