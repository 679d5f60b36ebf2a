#include "rfid_tag_mapper/TagMapFile.h"

#include <fcntl.h>
#include <unistd.h>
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

// Temporary file, fsync, rename, fsync of the folder.
void writeAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create " + tmp + ": " + std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, "write failed: " + err);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, "fsync/close failed: " + err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, "rename failed: " + err);
  }
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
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
  writeAtomically(path, tagMapToYaml(tags, frame));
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
