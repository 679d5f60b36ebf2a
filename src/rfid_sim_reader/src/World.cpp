#include "rfid_sim_reader/World.h"

#include "rfid_core/YamlMap.h"

#include <algorithm>
#include <cctype>

namespace rfid_sim_reader {

const Tag* World::find(const std::string& epc) const {
  auto it = index_of_epc.find(epc);
  return it == index_of_epc.end() ? nullptr : &tags[it->second];
}

World loadWorld(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  World world;
  world.file = path;
  const std::string frame = root.text("frame");
  if (frame != "map") root.fail(root.node()["frame"], "'frame' must be 'map', got '" + frame + "'");
  world.name = root.text("name", "");
  root.text("description", "");
  root.text("source", "");
  if (root.has("bounds")) {
    rfid_core::YamlMap bounds = root.map("bounds");
    const auto lo = bounds.numbers("min", 2);
    const auto hi = bounds.numbers("max", 2);
    world.bounds_min = {lo[0], lo[1]};
    world.bounds_max = {hi[0], hi[1]};
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) bounds.fail(bounds.node(), "bounds.max must exceed bounds.min");
    bounds.finish();
  }
  const YAML::Node tags = root.sequence("tags");
  world.tags.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) {
    rfid_core::YamlMap t = root.element(tags[i], i, "tags");
    Tag tag;
    tag.epc = t.text("epc");
    if (tag.epc.empty() || !std::all_of(tag.epc.begin(), tag.epc.end(), [](unsigned char c) { return std::isxdigit(c); }))
      t.fail(tags[i]["epc"], "epc must be a non-empty hex string, got '" + tag.epc + "'");
    std::transform(tag.epc.begin(), tag.epc.end(), tag.epc.begin(), [](unsigned char c) { return std::toupper(c); });
    tag.position = t.vector3("position");
    if (t.has("normal")) {
      tag.normal = t.vector3("normal");
      if (tag.normal.norm() < 1e-9) t.fail(tags[i]["normal"], "normal must not be the zero vector");
      tag.normal.normalize();
    }
    if (t.has("axis")) {
      tag.axis = t.vector3("axis");
      if (tag.axis.norm() < 1e-9) t.fail(tags[i]["axis"], "axis must not be the zero vector");
      tag.axis.normalize();
    }
    if (t.has("mounting_loss_db")) {
      tag.mounting_loss_db = t.number("mounting_loss_db");
      if (tag.mounting_loss_db < 0.0 || tag.mounting_loss_db > 40.0)
        t.fail(tags[i]["mounting_loss_db"], "mounting_loss_db must be in [0, 40] dB");
    }
    t.finish();
    if (world.index_of_epc.count(tag.epc))
      t.fail(tags[i]["epc"], "duplicate epc '" + tag.epc + "' (first as tags[" +
                                 std::to_string(world.index_of_epc[tag.epc]) + "])");
    world.index_of_epc[tag.epc] = world.tags.size();
    world.tags.push_back(tag);
  }
  if (root.has("obstacles")) {
    const YAML::Node obstacles = root.sequence("obstacles");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      rfid_core::YamlMap o = root.element(obstacles[i], i, "obstacles");
      Obstacle box;
      box.name = o.text("name", "");
      box.min = o.vector3("min");
      box.max = o.vector3("max");
      box.attenuation_db = o.number("attenuation_db");
      if ((box.max - box.min).minCoeff() <= 0.0) o.fail(obstacles[i], "obstacle max must exceed min in x, y and z");
      if (box.attenuation_db < 0.0 || box.attenuation_db > 100.0)
        o.fail(obstacles[i]["attenuation_db"], "attenuation_db must be in [0, 100]");
      o.finish();
      world.obstacles.push_back(box);
    }
  }
  root.finish();
  return world;
}

}  // namespace rfid_sim_reader
