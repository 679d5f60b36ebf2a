#include "rfid_tag_mapper/TagMapFile.h"

#include <rfid_core/AtomicFile.h>
#include <rfid_sensor_model/TagWorld.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

namespace rfid_tag_mapper {

namespace {

// Every refusal names the file, the line (when the YAML node has one) and the key path, so that a user
// can open the file at the problem; only std::runtime_error leaves the loader.
class MapReader {
 public:
  explicit MapReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& where, const std::string& what) const {
    std::string place = path_;
    if (at.IsDefined() && at.Mark().line >= 0) place += ":" + std::to_string(at.Mark().line + 1);
    throw std::runtime_error("tag map " + place + ": " + where + ": " + what);
  }

  YAML::Node load() const {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error("tag map " + path_ + ": cannot open the file");
    try {
      return YAML::Load(in);
    } catch (const YAML::Exception& e) {
      // A file cut off mid-write ends inside a flow list or a quoted string: this is where it shows.
      throw std::runtime_error("tag map " + path_ + ":" + std::to_string(e.mark.line + 1) +
                               ": not valid YAML (truncated or corrupt?): " + e.msg);
    }
  }

  // The map's keys must all be in `allowed` (each once) and `allowed` must all be present: the schema is
  // fixed (doc/CONTRACTS.md), so an unknown key is a typo or another file type, not an extension.
  void checkKeys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, where, "must be a map");
    std::set<std::string> seen;
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) fail(entry.first, where, "has a key that is not a string");
      const std::string& key = entry.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, where, "unknown key '" + key + "' (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(entry.first, where, "key '" + key + "' appears twice");
    }
    for (const auto& a : allowed) {
      if (seen.count(a) == 0) fail(map, where, "missing key '" + a + "'");
    }
  }

  double finite(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(n, where, "must be a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, where, "must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, where, "must be finite, got '" + n.Scalar() + "'");
    return v;
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& where, std::size_t size) const {
    if (!n.IsSequence()) fail(n, where, "must be a list of " + std::to_string(size) + " numbers");
    if (n.size() != size) {
      fail(n, where, "has " + std::to_string(n.size()) + " values, expected " + std::to_string(size));
    }
    std::vector<double> out;
    for (std::size_t k = 0; k < size; ++k) out.push_back(finite(n[k], where + "[" + std::to_string(k) + "]"));
    return out;
  }

  long long count(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(n, where, "must be an integer");
    long long v = 0;
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(n, where, "must be an integer, got '" + n.Scalar() + "'");
    }
    if (v < 0) fail(n, where, "must be >= 0, got " + std::to_string(v));
    return v;
  }

  std::string text(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, where, "must be a non-empty string");
    return n.Scalar();
  }

 private:
  std::string path_;
};

}  // namespace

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
    e << YAML::EndMap;
    out += (i == 0 ? "\n  " : ",\n  ") + std::string(e.c_str());
  }
  out += tags.empty() ? "]\n" : "\n  ]\n";
  return out;
}

void saveTagMap(const std::string& path, const std::vector<TagEstimate>& tags, const std::string& frame) {
  rfid_core::writeFileAtomically(path, tagMapToYaml(tags, frame));
}

std::vector<TagEstimate> loadTagMap(const std::string& path, std::string* frame) {
  const MapReader r(path);
  const YAML::Node root = r.load();
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "file", "is empty");
  r.checkKeys(root, "top level", {"frame", "tags"});
  const std::string map_frame = r.text(root["frame"], "frame");
  const YAML::Node list = root["tags"];
  if (!list.IsSequence()) r.fail(list, "tags", "must be a list");
  std::vector<TagEstimate> tags;
  tags.reserve(list.size());
  std::set<std::string> epcs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string where = "tags[" + std::to_string(i) + "]";
    // Fields are checked in file order (epc, position, covariance, detections) before the key set, so a
    // truncated last entry reports the first field it lost.
    if (!n.IsMap()) r.fail(n, where, "must be a map with epc, position, covariance, detections");
    TagEstimate t;
    const YAML::Node epc = n["epc"];
    if (!epc) r.fail(n, where, "missing key 'epc'");
    if (!rfid_sensor_model::normalizeEpc(r.text(epc, where + ".epc"), t.epc)) {
      r.fail(epc, where + ".epc", "'" + epc.Scalar() + "' is not a hexadecimal EPC");
    }
    if (!epcs.insert(t.epc).second) r.fail(epc, where + ".epc", "duplicate EPC " + t.epc);
    const YAML::Node position = n["position"];
    if (!position) r.fail(n, where + ".position", "missing (need 3 numbers)");
    const auto p = r.numbers(position, where + ".position", 3);
    t.position = Eigen::Vector3d(p[0], p[1], p[2]);
    const YAML::Node covariance = n["covariance"];
    if (!covariance) r.fail(n, where + ".covariance", "missing (need 9 numbers, row-major)");
    const auto c = r.numbers(covariance, where + ".covariance", 9);
    for (int k = 0; k < 9; ++k) t.covariance(k / 3, k % 3) = c[k];
    // The mapper writes symmetric covariances with variances >= 0 (up to rounding of E[x^2] - E[x]^2);
    // anything else is not a covariance and would make the resumed Gaussian meaningless.
    const double scale = std::max(1.0, t.covariance.cwiseAbs().maxCoeff());
    for (int a = 0; a < 3; ++a) {
      if (t.covariance(a, a) < -1e-9 * scale) {
        r.fail(covariance, where + ".covariance", "variance " + std::to_string(t.covariance(a, a)) + " is negative");
      }
      for (int b = a + 1; b < 3; ++b) {
        if (std::abs(t.covariance(a, b) - t.covariance(b, a)) > 1e-9 * scale) {
          r.fail(covariance, where + ".covariance", "is not symmetric");
        }
      }
    }
    const YAML::Node detections = n["detections"];
    if (!detections) r.fail(n, where + ".detections", "missing");
    t.detections = r.count(detections, where + ".detections");
    const YAML::Node moves = n["moves"];
    if (moves) {
      t.moves = static_cast<int>(std::min<long long>(r.count(moves, where + ".moves"), 1000000000LL));
      r.checkKeys(n, where, {"epc", "position", "covariance", "detections", "moves"});
    } else {
      r.checkKeys(n, where, {"epc", "position", "covariance", "detections"});
    }
    t.converged = true;
    tags.push_back(std::move(t));
  }
  if (frame != nullptr) *frame = map_frame;
  return tags;
}

}  // namespace rfid_tag_mapper
