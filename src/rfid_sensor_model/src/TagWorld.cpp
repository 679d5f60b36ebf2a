#include "rfid_sensor_model/TagWorld.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "rfid_core/YamlMap.h"

namespace rfid_sensor_model {

namespace {

// The simulator's own keys of the shared world schema (rfid_sim_reader/README.md "World files"): accepted,
// not interpreted here. Any other key is refused, so that a misspelt key (`tag:`, `positon:`) is an error
// instead of silently dropped tags.
const std::vector<std::string> kSimulatorWorldKeys{"name", "description", "source", "bounds", "obstacles"};
const std::vector<std::string> kSimulatorTagKeys{"normal", "axis", "mounting_loss_db"};

// Marks the simulator's keys present in `map` as read and records them (with `prefix`) as ignored.
void tolerate(rfid_core::YamlMap& map, const std::vector<std::string>& keys, const std::string& prefix,
              std::vector<std::string>& ignored) {
  for (const auto& key : keys) {
    if (!map.has(key)) continue;
    map.take(key);
    ignored.push_back(prefix + key);
  }
}

}  // namespace

bool normalizeEpc(const std::string& epc, std::string& out) {
  if (epc.empty()) return false;
  out.resize(epc.size());
  for (std::size_t i = 0; i < epc.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(epc[i]);
    if (!std::isxdigit(c)) return false;
    out[i] = static_cast<char>(std::toupper(c));
  }
  return true;
}

TagWorld::TagWorld(std::string frame, std::vector<WorldTag> tags) : frame_(std::move(frame)), tags_(std::move(tags)) {
  if (frame_.empty()) throw std::invalid_argument("TagWorld: frame must not be empty");
  for (std::size_t i = 0; i < tags_.size(); ++i) {
    WorldTag& t = tags_[i];
    const std::string where = t.line > 0 ? "line " + std::to_string(t.line) : "tag " + std::to_string(i);
    std::string normal;
    if (!normalizeEpc(t.epc, normal)) {
      throw std::invalid_argument(where + ": epc '" + t.epc + "' is not a non-empty hex string");
    }
    t.epc = normal;
    if (!t.position.allFinite()) throw std::invalid_argument(where + ": position of " + t.epc + " is not finite");
    const auto [it, inserted] = index_.emplace(t.epc, i);
    if (!inserted) {
      const WorldTag& first = tags_[it->second];
      throw std::invalid_argument(where + ": duplicate epc " + t.epc + " (first at " +
                                  (first.line > 0 ? "line " + std::to_string(first.line)
                                                  : "tag " + std::to_string(it->second)) + ")");
    }
  }
}

const WorldTag* TagWorld::find(const std::string& epc) const {
  std::string normal;
  if (!normalizeEpc(epc, normal)) return nullptr;
  const auto it = index_.find(normal);
  return it == index_.end() ? nullptr : &tags_[it->second];
}

TagWorld TagWorld::read(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  std::vector<std::string> ignored;
  const std::string frame = root.text("frame");
  const YAML::Node tags_node = root.sequence("tags");
  tolerate(root, kSimulatorWorldKeys, "", ignored);
  root.finish();
  std::vector<WorldTag> tags;
  tags.reserve(tags_node.size());
  std::size_t i = 0;
  for (const auto& t : tags_node) {
    rfid_core::YamlMap tag_map = root.element(t, i, "tags");
    WorldTag tag;
    tag.line = t.Mark().line + 1;
    tag.epc = tag_map.text("epc");
    tag.position = tag_map.vector3("position");
    tolerate(tag_map, kSimulatorTagKeys, "tags[].", ignored);
    tag_map.finish();
    tags.push_back(std::move(tag));
    ++i;
  }
  std::sort(ignored.begin(), ignored.end());
  ignored.erase(std::unique(ignored.begin(), ignored.end()), ignored.end());
  try {
    TagWorld world(frame, std::move(tags));
    world.ignored_keys_ = std::move(ignored);
    return world;
  } catch (const std::invalid_argument& e) {
    // The constructor names the line as "line N: ..."; turn it into "<file>:N: ...".
    std::string what = e.what();
    if (what.rfind("line ", 0) == 0) {
      const auto colon = what.find(':');
      throw std::runtime_error(path + ":" + what.substr(5, colon - 5) + what.substr(colon));
    }
    throw std::runtime_error(path + ": " + what);
  }
}

}  // namespace rfid_sensor_model
