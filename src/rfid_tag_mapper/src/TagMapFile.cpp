#include "rfid_tag_mapper/TagMapFile.h"

#include <rfid_core/AtomicFile.h>
#include <rfid_core/ConfigError.h>
#include <rfid_core/YamlMap.h>
#include <rfid_sensor_model/TagWorld.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace rfid_tag_mapper {

std::string tagMapToYaml(const std::vector<TagEstimate>& tags, const std::string& frame) {
  // The tag list is one flow sequence, one tag per line, closed by "]" on the last line: a file cut off
  // anywhere (a copy to a full disk, a torn download) is then not valid YAML and is refused, instead of
  // loading as a map that silently lacks its last tags or has a shortened number.
  YAML::Emitter head;
  head << YAML::BeginMap << YAML::Key << "frame" << YAML::Value << frame << YAML::EndMap;
  std::string out = std::string(head.c_str()) + "\ntags: [";
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const TagEstimate& t = tags[i];
    YAML::Emitter e;
    e.SetDoublePrecision(10);
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "epc" << YAML::Value << YAML::DoubleQuoted << t.epc;
    e << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.position.x()
      << t.position.y() << t.position.z() << YAML::EndSeq;
    e << YAML::Key << "covariance" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) e << t.covariance(r, c);
    }
    e << YAML::EndSeq;
    e << YAML::Key << "detections" << YAML::Value << t.detections;
    // Optional (only for tags found moved): older readers of the fixed four-key schema read every other tag.
    if (t.moves > 0) e << YAML::Key << "moves" << YAML::Value << t.moves;
    // Optional as well (stamps of the first and last detection, s): maps written before they were kept
    // still load, as tags with unknown times.
    if (t.first_seen >= 0.0) e << YAML::Key << "first_seen" << YAML::Value << t.first_seen;
    if (t.last_seen >= 0.0) e << YAML::Key << "last_seen" << YAML::Value << t.last_seen;
    e << YAML::EndMap;
    out += (i == 0 ? "\n  " : ",\n  ") + std::string(e.c_str());
  }
  out += tags.empty() ? "]\n" : "\n  ]\n";
  return out;
}

void saveTagMap(const std::string& path, const std::vector<TagEstimate>& tags, const std::string& frame) {
  rfid_core::writeFileAtomically(path, tagMapToYaml(tags, frame));
}

namespace {

// A count in the file: an integer >= 0.
long long countOf(rfid_core::YamlMap& map, const std::string& key) {
  return map.integer(key, 0, std::numeric_limits<long long>::max());
}

std::vector<TagEstimate> readTagMap(const std::string& path, std::string* frame) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  // An autosave cut off at its first byte: say so rather than "missing 'frame'".
  if (root.node().size() == 0) root.fail(root.node(), "the file is empty");
  const std::string map_frame = root.text("frame");
  if (map_frame.empty()) root.fail(root.node()["frame"], "'frame' must not be empty");
  const YAML::Node list = root.sequence("tags");
  root.finish();
  std::vector<TagEstimate> tags;
  tags.reserve(list.size());
  std::set<std::string> epcs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    // Fields are read in file order (epc, position, covariance, detections), so a truncated last entry
    // reports the first field it lost.
    rfid_core::YamlMap m = root.element(n, i, "tags");
    TagEstimate t;
    const std::string epc = m.text("epc");
    if (!rfid_sensor_model::normalizeEpc(epc, t.epc)) m.fail(n["epc"], "epc '" + epc + "' is not a hexadecimal EPC");
    if (!epcs.insert(t.epc).second) m.fail(n["epc"], "duplicate EPC " + t.epc);
    t.position = m.vector3("position");
    const auto c = m.numbers("covariance", 9);
    for (int k = 0; k < 9; ++k) t.covariance(k / 3, k % 3) = c[k];
    // The mapper writes symmetric covariances with variances >= 0 (up to rounding of E[x^2] - E[x]^2);
    // anything else is not a covariance and would make the resumed Gaussian meaningless.
    const double scale = std::max(1.0, t.covariance.cwiseAbs().maxCoeff());
    for (int a = 0; a < 3; ++a) {
      if (t.covariance(a, a) < -1e-9 * scale) {
        m.fail(n["covariance"], "covariance: variance " + std::to_string(t.covariance(a, a)) + " is negative");
      }
      for (int b = a + 1; b < 3; ++b) {
        if (std::abs(t.covariance(a, b) - t.covariance(b, a)) > 1e-9 * scale) {
          m.fail(n["covariance"], "covariance is not symmetric");
        }
      }
    }
    t.detections = countOf(m, "detections");
    if (m.has("moves")) t.moves = static_cast<int>(std::min<long long>(countOf(m, "moves"), 1000000000LL));
    for (const auto& [key, value] : {std::make_pair("first_seen", &t.first_seen), std::make_pair("last_seen", &t.last_seen)}) {
      if (!m.has(key)) continue;
      *value = m.number(key);
      if (*value < 0.0) m.fail(n[key], std::string(key) + " must be >= 0 s, got " + n[key].Scalar());
    }
    if (t.first_seen >= 0.0 && t.last_seen >= 0.0 && t.last_seen < t.first_seen) {
      m.fail(n, "last_seen is before first_seen");
    }
    // The schema is fixed (doc/CONTRACTS.md): an unknown key is a typo or another file type, not an extension.
    m.finish();
    t.converged = true;
    tags.push_back(std::move(t));
  }
  if (frame != nullptr) *frame = map_frame;
  return tags;
}

}  // namespace

std::vector<TagEstimate> loadTagMap(const std::string& path, std::string* frame) {
  try {
    return readTagMap(path, frame);
  } catch (const rfid_core::ConfigError& e) {
    // Named as a tag map: the node also reads a model and a config, and a torn map is the likely case here.
    throw std::runtime_error(std::string("tag map ") + e.what());
  }
}

}  // namespace rfid_tag_mapper
