#include "rfid_sensor_model/AntennaModelFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "rfid_core/AtomicFile.h"
#include "rfid_core/YamlMap.h"

namespace rfid_sensor_model {

namespace {

constexpr const char* kFormat = "rfid_sensor_model/antenna_model";

std::vector<float> toFloats(const rfid_core::YamlMap& map, const std::string& key, const std::vector<double>& v) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::abs(v[i]) > std::numeric_limits<float>::max()) {
      map.fail(map.node()[key], key + "[" + std::to_string(i) + "] does not fit a float");
    }
    out[i] = static_cast<float>(v[i]);
  }
  return out;
}

std::vector<long long> toCounts(const rfid_core::YamlMap& map, const std::string& key, const std::vector<double>& v) {
  std::vector<long long> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < 0.0 || v[i] != std::floor(v[i]) || v[i] > 9.0e15) {
      map.fail(map.node()[key], key + "[" + std::to_string(i) + "] must be a count >= 0");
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
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  const std::string format = root.text("format");
  if (format != kFormat) root.fail(root.node()["format"], "format is '" + format + "', expected '" + kFormat + "'");
  const long long version = root.integer("version", 0, std::numeric_limits<long long>::max());
  if (version != kAntennaModelFileVersion) {
    root.fail(root.node()["version"], "unsupported version " + std::to_string(version) + " (this build reads " +
                                          std::to_string(kAntennaModelFileVersion) + ")");
  }
  const ModelDims dims = root.integer("dims", 2, 3) == 2 ? ModelDims::k2D : ModelDims::k3D;
  const std::string type_name = root.text("type");
  if (type_name != "detection" && type_name != "combined") {
    root.fail(root.node()["type"], "type must be 'detection' or 'combined', got '" + type_name + "'");
  }
  const ModelType type = type_name == "combined" ? ModelType::kCombined : ModelType::kDetection;
  const double floor_probability = root.number("floor_probability", AntennaModel::kDefaultFloorProbability);

  rfid_core::YamlMap grid_map = root.map("grid");
  AntennaGrid grid;
  const auto min_corner = grid_map.numbers("min_corner", 3);
  const auto cell_size = grid_map.numbers("cell_size", 3);
  const auto cells = grid_map.numbers("cells", 3);
  grid_map.finish();
  long long cell_count = 1;
  for (int a = 0; a < 3; ++a) {
    grid.min_corner[a] = min_corner[a];
    grid.cell_size[a] = cell_size[a];
    if (!(cell_size[a] > 0.0)) grid_map.fail(grid_map.node()["cell_size"], "cell_size must be > 0 on every axis");
    if (cells[a] < 1 || cells[a] > 100000 || cells[a] != std::floor(cells[a])) {
      grid_map.fail(grid_map.node()["cells"], "cells must be integers in [1, 100000]");
    }
    grid.cells[a] = static_cast<int>(cells[a]);
    cell_count *= grid.cells[a];
  }
  if (cell_count > 100000000LL) grid_map.fail(grid_map.node()["cells"], "the grid has more than 1e8 cells");
  const int size = static_cast<int>(cell_count);

  AntennaModelInfo info;
  if (root.has("info")) {
    rfid_core::YamlMap i = root.map("info");
    info.source = i.text("source", info.source);
    info.created = i.text("created", info.created);
    info.antennas = i.text("antennas", info.antennas);
    info.smoothing = i.text("smoothing", info.smoothing);
    if (i.has("observations")) info.observations = i.integer("observations", 0, std::numeric_limits<long long>::max());
    i.finish();
  }

  auto p_detect = toFloats(root, "p_detect", root.numbers("p_detect", size));
  std::vector<float> rss_mean, rss_std;
  if (type == ModelType::kCombined && (!root.has("rss_mean") || !root.has("rss_std"))) {
    root.fail(root.node(), "a combined model needs rss_mean and rss_std");
  }
  if (root.has("rss_mean")) rss_mean = toFloats(root, "rss_mean", root.numbers("rss_mean", size));
  if (root.has("rss_std")) rss_std = toFloats(root, "rss_std", root.numbers("rss_std", size));
  AntennaModelCounts loaded_counts;
  if (root.has("detections")) loaded_counts.detections = toCounts(root, "detections", root.numbers("detections", size));
  if (root.has("observations")) {
    loaded_counts.observations = toCounts(root, "observations", root.numbers("observations", size));
  }
  root.finish();
  if (counts != nullptr) *counts = std::move(loaded_counts);
  try {
    return AntennaModel(dims, type, grid, std::move(p_detect), std::move(rss_mean), std::move(rss_std),
                        std::move(info), floor_probability);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace rfid_sensor_model
