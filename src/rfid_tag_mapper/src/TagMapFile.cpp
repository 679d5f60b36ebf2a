#include "rfid_tag_mapper/TagMapFile.h"

#include "rfid_sensor_model/AtomicFile.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rfid_tag_mapper {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("tag map " + path + ": " + what);
}

}  // namespace

std::string tagMapToYaml(const std::vector<TagEstimate>& tags, const std::string& frame) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap << YAML::Key << "frame" << YAML::Value << frame;
  out << YAML::Key << "tags" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : tags) {
    out << YAML::BeginMap;
    out << YAML::Key << "epc" << YAML::Value << YAML::DoubleQuoted << t.epc;
    out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.position.x()
        << t.position.y() << t.position.z() << YAML::EndSeq;
    out << YAML::Key << "covariance" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out << t.covariance(r, c);
    }
    out << YAML::EndSeq;
    out << YAML::Key << "detections" << YAML::Value << t.detections;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveTagMap(const std::string& path, const std::vector<TagEstimate>& tags, const std::string& frame) {
  rfid_sensor_model::writeFileAtomically(path, tagMapToYaml(tags, frame));
}

std::vector<TagEstimate> loadTagMap(const std::string& path, std::string* frame) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    fail(path, e.what());
  }
  if (!root.IsMap()) fail(path, "top level is not a map");
  if (frame != nullptr) *frame = root["frame"] ? root["frame"].as<std::string>() : "map";
  std::vector<TagEstimate> tags;
  const YAML::Node list = root["tags"];
  if (!list) return tags;
  if (!list.IsSequence()) fail(path, "'tags' is not a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string where = "tags[" + std::to_string(i) + "]";
    try {
      TagEstimate t;
      if (!n["epc"]) fail(path, where + ": no 'epc'");
      t.epc = n["epc"].as<std::string>();
      const YAML::Node p = n["position"];
      if (!p || !p.IsSequence() || p.size() != 3) fail(path, where + ".position: need 3 numbers");
      for (int k = 0; k < 3; ++k) t.position[k] = p[k].as<double>();
      const YAML::Node c = n["covariance"];
      if (c) {
        if (!c.IsSequence() || c.size() != 9) fail(path, where + ".covariance: need 9 numbers");
        for (int k = 0; k < 9; ++k) t.covariance(k / 3, k % 3) = c[k].as<double>();
      }
      t.detections = n["detections"] ? n["detections"].as<long long>() : 0;
      if (!t.position.allFinite() || !t.covariance.allFinite()) fail(path, where + ": non-finite value");
      t.converged = true;
      tags.push_back(std::move(t));
    } catch (const YAML::Exception& e) {
      fail(path, where + ": " + e.what());
    }
  }
  return tags;
}

}  // namespace rfid_tag_mapper
