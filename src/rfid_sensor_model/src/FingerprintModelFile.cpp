#include "rfid_sensor_model/FingerprintModelFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "rfid_core/AtomicFile.h"
#include "rfid_core/YamlMap.h"

namespace rfid_sensor_model {

namespace {
constexpr const char* kFormat = "rfid_sensor_model/fingerprint_model";
}  // namespace

void saveFingerprintModel(const std::string& path, const FingerprintModel& model,
                          const std::vector<double>& prior) {
  if (!prior.empty() && prior.size() != static_cast<std::size_t>(model.kMax() + 1)) {
    throw std::invalid_argument(path + ": prior has " + std::to_string(prior.size()) + " values, k_max + 1 = " +
                                std::to_string(model.kMax() + 1));
  }
  const FingerprintModelInfo& info = model.info();
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kFingerprintModelFileVersion;
  out << YAML::Key << "k_max" << YAML::Value << model.kMax();
  out << YAML::Key << "distance_step" << YAML::Value << model.distanceStep();
  out << YAML::Key << "distance_bins" << YAML::Value << model.distanceBins();
  out << YAML::Key << "info" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << YAML::DoubleQuoted << info.source;
  out << YAML::Key << "created" << YAML::Value << YAML::DoubleQuoted << info.created;
  out << YAML::Key << "pairs" << YAML::Value << info.pairs;
  out << YAML::Key << "bandwidth" << YAML::Value << info.bandwidth;
  if (info.keys_per_round > 0.0) out << YAML::Key << "keys_per_round" << YAML::Value << info.keys_per_round;
  out << YAML::EndMap;
  out << YAML::Key << "table" << YAML::Value << YAML::BeginSeq;
  const auto& table = model.table();
  for (int k = 0; k <= model.kMax(); ++k) {
    const auto first = table.begin() + static_cast<std::ptrdiff_t>(k) * model.distanceBins();
    out << YAML::Flow << std::vector<double>(first, first + model.distanceBins());
  }
  out << YAML::EndSeq;
  if (!prior.empty()) out << YAML::Key << "prior" << YAML::Value << YAML::Flow << prior;
  if (model.jaccard() && model.tagJaccard()) {
    out << YAML::Key << "jaccard_bins" << YAML::Value << model.jaccard()->kMax();
    for (const auto& [key, sub] : {std::make_pair("jaccard_table", model.jaccard()),
                                   std::make_pair("tag_jaccard_table", model.tagJaccard())}) {
      if (sub->distanceBins() != model.distanceBins() || sub->kMax() != model.jaccard()->kMax() ||
          sub->distanceStep() != model.distanceStep()) {
        throw std::invalid_argument(path + ": " + key + " does not share the EQU table's distance grid");
      }
      out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
      for (int k = 0; k <= sub->kMax(); ++k) {
        const auto first = sub->table().begin() + static_cast<std::ptrdiff_t>(k) * sub->distanceBins();
        out << YAML::Flow << std::vector<double>(first, first + sub->distanceBins());
      }
      out << YAML::EndSeq;
    }
  }
  const OdometryNoise& noise = model.odometryNoise();
  if (noise.known) {
    out << YAML::Key << "odometry_noise" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "rot_per_rot" << YAML::Value << noise.rot_per_rot;
    out << YAML::Key << "rot_per_trans" << YAML::Value << noise.rot_per_trans;
    out << YAML::Key << "trans_per_trans" << YAML::Value << noise.trans_per_trans;
    out << YAML::Key << "trans_per_rot" << YAML::Value << noise.trans_per_rot;
    out << YAML::Key << "steps" << YAML::Value << noise.steps;
    out << YAML::Key << "horizon_steps" << YAML::Value << noise.horizon_steps;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(path + ": YAML emitter failed: " + out.GetLastError());
  rfid_core::writeFileAtomically(path, std::string(out.c_str()) + "\n");
}

FingerprintModel loadFingerprintModel(const std::string& path, std::vector<double>* prior) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  const std::string format = root.text("format");
  if (format != kFormat) root.fail(root.node()["format"], "format is '" + format + "', expected '" + kFormat + "'");
  const long long version = root.integer("version", 0, std::numeric_limits<long long>::max());
  if (version != kFingerprintModelFileVersion) {
    root.fail(root.node()["version"], "unsupported version " + std::to_string(version) + " (this build reads " +
                                          std::to_string(kFingerprintModelFileVersion) + ")");
  }
  const long long k_max = root.integer("k_max", 0, 100000);
  const double step = root.number("distance_step");
  if (!(step > 0.0)) root.fail(root.node()["distance_step"], "distance_step must be > 0");
  const long long bins = root.integer("distance_bins", 2, 10000000);

  FingerprintModelInfo info;
  if (root.has("info")) {
    rfid_core::YamlMap i = root.map("info");
    info.source = i.text("source", info.source);
    info.created = i.text("created", info.created);
    if (i.has("pairs")) info.pairs = i.integer("pairs", 0, std::numeric_limits<long long>::max());
    info.bandwidth = i.number("bandwidth", info.bandwidth);
    info.keys_per_round = i.number("keys_per_round", info.keys_per_round);
    if (!(info.keys_per_round >= 0.0 && info.keys_per_round <= 1e6)) {
      i.fail(i.node()["keys_per_round"], "keys_per_round must be in [0, 1e6]");
    }
    i.finish();
  }

  if (!std::isfinite(step * static_cast<double>(bins - 1))) {
    root.fail(root.node()["distance_step"], "distance_step * (distance_bins - 1) is not finite");
  }
  // A table: `rows` rows of `bins` probabilities. No reserve from the header's numbers: a file claiming 1e7
  // bins but holding one row must be refused by the size check, not by a failed allocation first.
  const auto readTable = [&](const std::string& key, long long rows, const std::string& rows_text) {
    const YAML::Node node = root.sequence(key);
    if (static_cast<long long>(node.size()) != rows) {
      root.fail(node, key + " must be a list of " + rows_text + " = " + std::to_string(rows) + " rows");
    }
    std::vector<double> table;
    long long k = 0;
    for (const auto& row : node) {
      const std::string name = key + " row " + std::to_string(k);
      const auto values = root.numbersOf(row, static_cast<int>(bins), name);
      for (long long b = 0; b < bins; ++b) {
        if (values[b] < 0.0 || values[b] > 1.0) {
          root.fail(row, name + " value " + std::to_string(b) + " = " + std::to_string(values[b]) +
                             " is not a probability in [0, 1]");
        }
      }
      table.insert(table.end(), values.begin(), values.end());
      ++k;
    }
    return table;
  };
  std::vector<double> table = readTable("table", k_max + 1, "k_max + 1");
  if (root.has("prior")) {
    const auto p = root.numbers("prior", static_cast<int>(k_max + 1));
    for (double v : p) {
      if (v < 0.0 || v > 1.0) root.fail(root.node()["prior"], "prior values must be in [0, 1]");
    }
    if (prior != nullptr) *prior = p;
  } else if (prior != nullptr) {
    prior->clear();
  }
  try {
    FingerprintModel model(static_cast<int>(k_max), step, static_cast<int>(bins), std::move(table), info);
    const bool any_jaccard = root.has("jaccard_bins") || root.has("jaccard_table") || root.has("tag_jaccard_table");
    if (any_jaccard) {
      if (!(root.has("jaccard_bins") && root.has("jaccard_table") && root.has("tag_jaccard_table"))) {
        root.fail(root.node(), "jaccard_bins, jaccard_table and tag_jaccard_table come together");
      }
      const long long jbins = root.integer("jaccard_bins", 1, 1000);
      for (const char* key : {"jaccard_table", "tag_jaccard_table"}) {
        auto sub = std::make_shared<FingerprintModel>(static_cast<int>(jbins), step, static_cast<int>(bins),
                                                      readTable(key, jbins + 1, "jaccard_bins + 1"), info);
        if (std::string(key) == "jaccard_table") {
          model.setJaccard(std::move(sub));
        } else {
          model.setTagJaccard(std::move(sub));
        }
      }
    }
    if (root.has("odometry_noise")) {
      rfid_core::YamlMap n = root.map("odometry_noise");
      OdometryNoise noise;
      noise.known = true;
      const auto coefficient = [&](const char* key) {
        const double v = n.number(key);
        if (!(v >= 0.0 && v <= 10.0)) n.fail(n.node()[key], std::string(key) + " must be in [0, 10]");
        return v;
      };
      noise.rot_per_rot = coefficient("rot_per_rot");
      noise.rot_per_trans = coefficient("rot_per_trans");
      noise.trans_per_trans = coefficient("trans_per_trans");
      noise.trans_per_rot = coefficient("trans_per_rot");
      if (n.has("steps")) noise.steps = n.integer("steps", 0, std::numeric_limits<long long>::max());
      if (n.has("horizon_steps")) noise.horizon_steps = static_cast<int>(n.integer("horizon_steps", 0, 1000000));
      n.finish();
      model.setOdometryNoise(noise);
    }
    root.finish();
    return model;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace rfid_sensor_model
