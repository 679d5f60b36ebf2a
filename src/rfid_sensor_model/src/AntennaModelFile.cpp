#include "rfid_sensor_model/AntennaModelFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "rfid_core/AtomicFile.h"
#include "YamlChecks.h"

namespace rfid_sensor_model {

namespace {

constexpr const char* kFormat = "rfid_sensor_model/antenna_model";

std::vector<float> toFloats(const std::string& path, const YAML::Node& node, const std::vector<double>& v,
                            const std::string& what) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::abs(v[i]) > std::numeric_limits<float>::max()) {
      yaml_checks::fail(path, node, what + "[" + std::to_string(i) + "] does not fit a float");
    }
    out[i] = static_cast<float>(v[i]);
  }
  return out;
}

std::vector<long long> toCounts(const std::string& path, const YAML::Node& node, const std::vector<double>& v,
                                const std::string& what) {
  std::vector<long long> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < 0.0 || v[i] != std::floor(v[i]) || v[i] > 9.0e15) {
      yaml_checks::fail(path, node, what + "[" + std::to_string(i) + "] must be a count >= 0");
    }
    out[i] = static_cast<long long>(v[i]);
  }
  return out;
}

}  // namespace

void saveAntennaModel(const std::string& path, const AntennaModel& model, const AntennaModelCounts& counts) {
  const std::size_t cells = static_cast<std::size_t>(model.cellCount());
  for (const auto* c : {&counts.detections, &counts.observations}) {
    if (!c->empty() && c->size() != cells) {
      throw std::invalid_argument(path + ": counts have " + std::to_string(c->size()) +
                                  " values, the model has " + std::to_string(cells) + " cells");
    }
  }
  const AntennaGrid& g = model.grid();
  const AntennaModelInfo& info = model.info();
  YAML::Emitter out;
  out.SetFloatPrecision(9);    // enough digits for an exact float round trip
  out.SetDoublePrecision(17);  // and for a double
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kAntennaModelFileVersion;
  out << YAML::Key << "dims" << YAML::Value << (model.dims() == ModelDims::k2D ? 2 : 3);
  out << YAML::Key << "type" << YAML::Value
      << (model.type() == ModelType::kCombined ? "combined" : "detection");
  out << YAML::Key << "floor_probability" << YAML::Value << model.floorProbability();
  out << YAML::Key << "grid" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min_corner" << YAML::Value << YAML::Flow
      << std::vector<double>{g.min_corner.x(), g.min_corner.y(), g.min_corner.z()};
  out << YAML::Key << "cell_size" << YAML::Value << YAML::Flow
      << std::vector<double>{g.cell_size.x(), g.cell_size.y(), g.cell_size.z()};
  out << YAML::Key << "cells" << YAML::Value << YAML::Flow
      << std::vector<int>{g.cells.x(), g.cells.y(), g.cells.z()};
  out << YAML::EndMap;
  out << YAML::Key << "info" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << YAML::DoubleQuoted << info.source;
  out << YAML::Key << "created" << YAML::Value << YAML::DoubleQuoted << info.created;
  out << YAML::Key << "antennas" << YAML::Value << YAML::DoubleQuoted << info.antennas;
  out << YAML::Key << "smoothing" << YAML::Value << YAML::DoubleQuoted << info.smoothing;
  out << YAML::Key << "observations" << YAML::Value << info.observations;
  out << YAML::EndMap;
  out << YAML::Key << "p_detect" << YAML::Value << YAML::Flow << model.pDetect();
  if (!model.rssMean().empty()) out << YAML::Key << "rss_mean" << YAML::Value << YAML::Flow << model.rssMean();
  if (!model.rssStd().empty()) out << YAML::Key << "rss_std" << YAML::Value << YAML::Flow << model.rssStd();
  if (!counts.detections.empty()) {
    out << YAML::Key << "detections" << YAML::Value << YAML::Flow << counts.detections;
  }
  if (!counts.observations.empty()) {
    out << YAML::Key << "observations" << YAML::Value << YAML::Flow << counts.observations;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(path + ": YAML emitter failed: " + out.GetLastError());
  rfid_core::writeFileAtomically(path, std::string(out.c_str()) + "\n");
}

AntennaModel loadAntennaModel(const std::string& path, AntennaModelCounts* counts) {
  using namespace yaml_checks;
  const YAML::Node root = loadFile(path);
  checkKeys(path, root, "the antenna model",
            {"format", "version", "dims", "type", "floor_probability", "grid", "info", "p_detect",
             "rss_mean", "rss_std", "detections", "observations"},
            {"format", "version", "dims", "type", "grid", "p_detect"});
  const std::string format = readString(path, root["format"], "format");
  if (format != kFormat) fail(path, root["format"], "format is '" + format + "', expected '" + kFormat + "'");
  const long long version = readInteger(path, root["version"], "version");
  if (version != kAntennaModelFileVersion) {
    fail(path, root["version"], "unsupported version " + std::to_string(version) + " (this build reads " +
                                    std::to_string(kAntennaModelFileVersion) + ")");
  }
  const long long dims_value = readInteger(path, root["dims"], "dims");
  if (dims_value != 2 && dims_value != 3) fail(path, root["dims"], "dims must be 2 or 3");
  const ModelDims dims = dims_value == 2 ? ModelDims::k2D : ModelDims::k3D;
  const std::string type_name = readString(path, root["type"], "type");
  if (type_name != "detection" && type_name != "combined") {
    fail(path, root["type"], "type must be 'detection' or 'combined', got '" + type_name + "'");
  }
  const ModelType type = type_name == "combined" ? ModelType::kCombined : ModelType::kDetection;
  double floor_probability = AntennaModel::kDefaultFloorProbability;
  if (root["floor_probability"]) {
    floor_probability = readFinite(path, root["floor_probability"], "floor_probability");
  }

  const YAML::Node grid_node = root["grid"];
  checkKeys(path, grid_node, "grid", {"min_corner", "cell_size", "cells"}, {"min_corner", "cell_size", "cells"});
  AntennaGrid grid;
  const auto min_corner = readFiniteSequence(path, grid_node["min_corner"], "grid.min_corner", 3);
  const auto cell_size = readFiniteSequence(path, grid_node["cell_size"], "grid.cell_size", 3);
  const auto cells = readFiniteSequence(path, grid_node["cells"], "grid.cells", 3);
  long long cell_count = 1;
  for (int a = 0; a < 3; ++a) {
    grid.min_corner[a] = min_corner[a];
    grid.cell_size[a] = cell_size[a];
    if (!(cell_size[a] > 0.0)) fail(path, grid_node["cell_size"], "grid.cell_size must be > 0 on every axis");
    if (cells[a] < 1 || cells[a] > 100000 || cells[a] != std::floor(cells[a])) {
      fail(path, grid_node["cells"], "grid.cells must be integers in [1, 100000]");
    }
    grid.cells[a] = static_cast<int>(cells[a]);
    cell_count *= grid.cells[a];
  }
  if (cell_count > 100000000LL) fail(path, grid_node["cells"], "grid has more than 1e8 cells");

  AntennaModelInfo info;
  if (root["info"]) {
    const YAML::Node i = root["info"];
    checkKeys(path, i, "info", {"source", "created", "antennas", "smoothing", "observations"}, {});
    if (i["source"]) info.source = readString(path, i["source"], "info.source");
    if (i["created"]) info.created = readString(path, i["created"], "info.created");
    if (i["antennas"]) info.antennas = readString(path, i["antennas"], "info.antennas");
    if (i["smoothing"]) info.smoothing = readString(path, i["smoothing"], "info.smoothing");
    if (i["observations"]) info.observations = readInteger(path, i["observations"], "info.observations");
  }

  auto p_detect = toFloats(path, root["p_detect"],
                           readFiniteSequence(path, root["p_detect"], "p_detect", cell_count), "p_detect");
  std::vector<float> rss_mean, rss_std;
  if (type == ModelType::kCombined && (!root["rss_mean"] || !root["rss_std"])) {
    fail(path, root, "a combined model needs rss_mean and rss_std");
  }
  if (root["rss_mean"]) {
    rss_mean = toFloats(path, root["rss_mean"],
                        readFiniteSequence(path, root["rss_mean"], "rss_mean", cell_count), "rss_mean");
  }
  if (root["rss_std"]) {
    rss_std = toFloats(path, root["rss_std"],
                       readFiniteSequence(path, root["rss_std"], "rss_std", cell_count), "rss_std");
  }
  AntennaModelCounts loaded_counts;
  if (root["detections"]) {
    loaded_counts.detections = toCounts(path, root["detections"],
        readFiniteSequence(path, root["detections"], "detections", cell_count), "detections");
  }
  if (root["observations"]) {
    loaded_counts.observations = toCounts(path, root["observations"],
        readFiniteSequence(path, root["observations"], "observations", cell_count), "observations");
  }
  if (counts != nullptr) *counts = std::move(loaded_counts);
  try {
    return AntennaModel(dims, type, grid, std::move(p_detect), std::move(rss_mean), std::move(rss_std),
                        std::move(info), floor_probability);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace rfid_sensor_model
