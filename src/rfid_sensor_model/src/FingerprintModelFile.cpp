#include "rfid_sensor_model/FingerprintModelFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "rfid_core/AtomicFile.h"
#include "YamlChecks.h"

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
  using namespace yaml_checks;
  const YAML::Node root = loadFile(path);
  checkKeys(path, root, "the fingerprint model",
            {"format", "version", "k_max", "distance_step", "distance_bins", "info", "table", "prior", "jaccard_bins",
             "jaccard_table", "tag_jaccard_table", "odometry_noise"},
            {"format", "version", "k_max", "distance_step", "distance_bins", "table"});
  const std::string format = readString(path, root["format"], "format");
  if (format != kFormat) fail(path, root["format"], "format is '" + format + "', expected '" + kFormat + "'");
  const long long version = readInteger(path, root["version"], "version");
  if (version != kFingerprintModelFileVersion) {
    fail(path, root["version"], "unsupported version " + std::to_string(version) + " (this build reads " +
                                    std::to_string(kFingerprintModelFileVersion) + ")");
  }
  const long long k_max = readInteger(path, root["k_max"], "k_max");
  if (k_max < 0 || k_max > 100000) fail(path, root["k_max"], "k_max must be in [0, 100000]");
  const double step = readFinite(path, root["distance_step"], "distance_step");
  if (!(step > 0.0)) fail(path, root["distance_step"], "distance_step must be > 0");
  const long long bins = readInteger(path, root["distance_bins"], "distance_bins");
  if (bins < 2 || bins > 10000000) fail(path, root["distance_bins"], "distance_bins must be in [2, 1e7]");

  FingerprintModelInfo info;
  if (root["info"]) {
    const YAML::Node i = root["info"];
    checkKeys(path, i, "info", {"source", "created", "pairs", "bandwidth", "keys_per_round"}, {});
    if (i["source"]) info.source = readString(path, i["source"], "info.source");
    if (i["created"]) info.created = readString(path, i["created"], "info.created");
    if (i["pairs"]) info.pairs = readInteger(path, i["pairs"], "info.pairs");
    if (i["bandwidth"]) info.bandwidth = readFinite(path, i["bandwidth"], "info.bandwidth");
    if (i["keys_per_round"]) {
      info.keys_per_round = readFinite(path, i["keys_per_round"], "info.keys_per_round");
      if (!(info.keys_per_round >= 0.0 && info.keys_per_round <= 1e6)) {
        fail(path, i["keys_per_round"], "info.keys_per_round must be in [0, 1e6]");
      }
    }
  }

  const YAML::Node table_node = root["table"];
  if (!table_node.IsSequence() || static_cast<long long>(table_node.size()) != k_max + 1) {
    fail(path, table_node, "table must be a sequence of k_max + 1 = " + std::to_string(k_max + 1) + " rows");
  }
  if (!std::isfinite(step * static_cast<double>(bins - 1))) {
    fail(path, root["distance_step"], "distance_step * (distance_bins - 1) is not finite");
  }
  // No reserve from the header's numbers: a file claiming 1e7 bins but holding one row must be refused by
  // the size check below, not by a failed allocation first.
  const auto readTable = [&](const YAML::Node& node, const std::string& name) {
    std::vector<double> table;
    long long k = 0;
    for (const auto& row : node) {
      const auto values = readFiniteSequence(path, row, name + " row " + std::to_string(k), bins);
      for (long long b = 0; b < bins; ++b) {
        if (values[b] < 0.0 || values[b] > 1.0) {
          fail(path, row, name + " row " + std::to_string(k) + " value " + std::to_string(b) + " = " +
                              std::to_string(values[b]) + " is not a probability in [0, 1]");
        }
      }
      table.insert(table.end(), values.begin(), values.end());
      ++k;
    }
    return table;
  };
  std::vector<double> table = readTable(table_node, "table");
  if (root["prior"]) {
    const auto p = readFiniteSequence(path, root["prior"], "prior", k_max + 1);
    for (double v : p) {
      if (v < 0.0 || v > 1.0) fail(path, root["prior"], "prior values must be in [0, 1]");
    }
    if (prior != nullptr) *prior = p;
  } else if (prior != nullptr) {
    prior->clear();
  }
  try {
    FingerprintModel model(static_cast<int>(k_max), step, static_cast<int>(bins), std::move(table), info);
    const bool any_jaccard = root["jaccard_bins"] || root["jaccard_table"] || root["tag_jaccard_table"];
    if (any_jaccard) {
      if (!(root["jaccard_bins"] && root["jaccard_table"] && root["tag_jaccard_table"])) {
        fail(path, root, "jaccard_bins, jaccard_table and tag_jaccard_table come together");
      }
      const long long jbins = readInteger(path, root["jaccard_bins"], "jaccard_bins");
      if (jbins < 1 || jbins > 1000) fail(path, root["jaccard_bins"], "jaccard_bins must be in [1, 1000]");
      for (const char* key : {"jaccard_table", "tag_jaccard_table"}) {
        const YAML::Node node = root[key];
        if (!node.IsSequence() || static_cast<long long>(node.size()) != jbins + 1) {
          fail(path, node, std::string(key) + " must be a sequence of jaccard_bins + 1 = " +
                               std::to_string(jbins + 1) + " rows");
        }
        auto sub = std::make_shared<FingerprintModel>(static_cast<int>(jbins), step, static_cast<int>(bins),
                                                      readTable(node, key), info);
        if (std::string(key) == "jaccard_table") {
          model.setJaccard(std::move(sub));
        } else {
          model.setTagJaccard(std::move(sub));
        }
      }
    }
    if (root["odometry_noise"]) {
      const YAML::Node n = root["odometry_noise"];
      checkKeys(path, n, "odometry_noise",
                {"rot_per_rot", "rot_per_trans", "trans_per_trans", "trans_per_rot", "steps", "horizon_steps"},
                {"rot_per_rot", "rot_per_trans", "trans_per_trans", "trans_per_rot"});
      OdometryNoise noise;
      noise.known = true;
      const auto coefficient = [&](const char* key) {
        const double v = readFinite(path, n[key], std::string("odometry_noise.") + key);
        if (!(v >= 0.0 && v <= 10.0)) fail(path, n[key], std::string("odometry_noise.") + key + " must be in [0, 10]");
        return v;
      };
      noise.rot_per_rot = coefficient("rot_per_rot");
      noise.rot_per_trans = coefficient("rot_per_trans");
      noise.trans_per_trans = coefficient("trans_per_trans");
      noise.trans_per_rot = coefficient("trans_per_rot");
      if (n["steps"]) noise.steps = readInteger(path, n["steps"], "odometry_noise.steps");
      if (n["horizon_steps"]) {
        const long long h = readInteger(path, n["horizon_steps"], "odometry_noise.horizon_steps");
        if (h < 0 || h > 1000000) fail(path, n["horizon_steps"], "odometry_noise.horizon_steps must be in [0, 1e6]");
        noise.horizon_steps = static_cast<int>(h);
      }
      model.setOdometryNoise(noise);
    }
    return model;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace rfid_sensor_model
