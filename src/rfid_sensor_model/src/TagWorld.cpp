#include "rfid_sensor_model/TagWorld.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "YamlChecks.h"

namespace rfid_sensor_model {

namespace {

// The simulator's own keys of the shared world schema (rfid_sim_reader/README.md "World files"): accepted,
// not interpreted here. Any other key is refused, so that a misspelt key (`tag:`, `positon:`) is an error
// instead of silently dropped tags.
const std::vector<std::string> kSimulatorWorldKeys{"name", "description", "source", "bounds", "obstacles"};
const std::vector<std::string> kSimulatorTagKeys{"normal", "axis", "mounting_loss_db"};

void acceptKeys(const std::string& path, const YAML::Node& map, const std::string& where,
                const std::vector<std::string>& used, const std::vector<std::string>& tolerated,
                const std::string& prefix, std::vector<std::string>& ignored) {
  std::vector<std::string> seen;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) yaml_checks::fail(path, entry.first, "a key in " + where + " is not a string");
    const std::string key = entry.first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      yaml_checks::fail(path, entry.first, "duplicate key '" + key + "' in " + where);
    }
    seen.push_back(key);
    if (std::find(used.begin(), used.end(), key) != used.end()) continue;
    if (std::find(tolerated.begin(), tolerated.end(), key) == tolerated.end()) {
      std::string list;
      for (const auto& k : used) list += (list.empty() ? "" : ", ") + k;
      for (const auto& k : tolerated) list += ", " + k;
      yaml_checks::fail(path, entry.first, "unknown key '" + key + "' in " + where + " (allowed: " + list + ")");
    }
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
  using namespace yaml_checks;
  const YAML::Node root = loadFile(path);
  if (!root.IsMap()) fail(path, root, "a world file must be a map with 'frame' and 'tags'");
  std::vector<std::string> ignored;
  acceptKeys(path, root, "the world", {"frame", "tags"}, kSimulatorWorldKeys, "", ignored);
  const std::string frame = readString(path, child(path, root, "frame", "the world"), "frame");
  const YAML::Node tags_node = child(path, root, "tags", "the world");
  if (!tags_node.IsSequence()) fail(path, tags_node, "tags must be a sequence of {epc, position}");
  std::vector<WorldTag> tags;
  tags.reserve(tags_node.size());
  std::size_t i = 0;
  for (const auto& t : tags_node) {
    const std::string where = "tags[" + std::to_string(i) + "]";
    if (!t.IsMap()) fail(path, t, where + " must be a map with epc and position");
    acceptKeys(path, t, where, {"epc", "position"}, kSimulatorTagKeys, "tags[].", ignored);
    WorldTag tag;
    tag.line = t.Mark().line + 1;
    tag.epc = readString(path, child(path, t, "epc", where), where + ".epc");
    const auto p = readFiniteSequence(path, child(path, t, "position", where), where + ".position", 3);
    tag.position = Eigen::Vector3d(p[0], p[1], p[2]);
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
