#include <gtest/gtest.h>

#include <cmath>

#include "rfid_core/TestTempDir.h"
#include "rfid_sensor_model/AntennaModelFile.h"
#include "rfid_sensor_model/FingerprintModelFile.h"

using namespace rfid_sensor_model;
using rfid_core_test::readText;
using rfid_core_test::tempPath;
using rfid_core_test::writeText;

namespace {

AntennaModel combinedModel() {
  AntennaGrid g;
  g.min_corner = {-1.0, -0.75, -0.5};
  g.cell_size = {0.5, 0.25, 0.5};
  g.cells = {3, 4, 2};
  std::vector<float> p(24), mu(24), sd(24);
  for (int i = 0; i < 24; ++i) {
    p[i] = static_cast<float>(i) / 23.0f;  // includes 0 and 1, and values like 1/23 with no short decimal
    mu[i] = -80.0f + 1.7f * i;
    sd[i] = 0.3f + 0.11f * i;
  }
  AntennaModelInfo info;
  info.source = "lab: run #1.bag";  // characters YAML would otherwise interpret
  info.created = "2026-12-13T08:00:00Z";
  info.antennas = "rfid_antenna_top,rfid_antenna_bottom";
  info.smoothing = "beta prior";
  info.observations = 12345;
  return AntennaModel(ModelDims::k3D, ModelType::kCombined, g, p, mu, sd, info, 0.002);
}

// `text` with the first occurrence of `from` replaced by `to` (unchanged if absent).
std::string replaceFirst(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// `text` without the line starting with `prefix`.
std::string dropLine(const std::string& text, const std::string& prefix) {
  const auto at = text.find("\n" + prefix);
  if (at == std::string::npos) return text;
  return text.substr(0, at) + text.substr(text.find('\n', at + 1));
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(AntennaModelFile, RoundTripIsExact) {
  const AntennaModel m = combinedModel();
  const std::string path = tempPath("antenna.yaml");
  AntennaModelCounts counts;
  for (int i = 0; i < 24; ++i) {
    counts.detections.push_back(i);
    counts.observations.push_back(2 * i + 1);
  }
  saveAntennaModel(path, m, counts);
  AntennaModelCounts loaded_counts;
  const AntennaModel l = loadAntennaModel(path, &loaded_counts);
  EXPECT_EQ(l.dims(), ModelDims::k3D);
  EXPECT_EQ(l.type(), ModelType::kCombined);
  EXPECT_EQ(l.grid().cells, m.grid().cells);
  EXPECT_EQ(l.grid().min_corner, m.grid().min_corner);
  EXPECT_EQ(l.grid().cell_size, m.grid().cell_size);
  EXPECT_EQ(l.pDetect(), m.pDetect());
  EXPECT_EQ(l.rssMean(), m.rssMean());
  EXPECT_EQ(l.rssStd(), m.rssStd());
  EXPECT_EQ(l.floorProbability(), 0.002);
  EXPECT_EQ(l.maxRange(), m.maxRange());
  EXPECT_EQ(l.info().source, "lab: run #1.bag");
  EXPECT_EQ(l.info().antennas, m.info().antennas);
  EXPECT_EQ(l.info().observations, 12345);
  EXPECT_EQ(loaded_counts.detections, counts.detections);
  EXPECT_EQ(loaded_counts.observations, counts.observations);
  EXPECT_EQ(l.detectionLikelihood(7, -61.3), m.detectionLikelihood(7, -61.3));
}

TEST(AntennaModelFile, DetectionModel2DRoundTrip) {
  AntennaGrid g;
  g.cells = {2, 3, 1};
  const AntennaModel m(ModelDims::k2D, ModelType::kDetection, g, {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, {}, {});
  const std::string path = tempPath("antenna2d.yaml");
  saveAntennaModel(path, m);
  const AntennaModel l = loadAntennaModel(path);
  EXPECT_EQ(l.dims(), ModelDims::k2D);
  EXPECT_EQ(l.type(), ModelType::kDetection);
  EXPECT_EQ(l.pDetect(), m.pDetect());
  EXPECT_TRUE(l.rssMean().empty());
}

TEST(AntennaModelFile, RefusesCorruptFiles) {
  const std::string good = tempPath("good.yaml");
  saveAntennaModel(good, combinedModel());
  const std::string text = readText(good);
  const std::string bad = tempPath("bad.yaml");
  auto corrupt = [&](const std::string& from, const std::string& to) {
    const std::string changed = to == "<drop line>" ? dropLine(text, from) : replaceFirst(text, from, to);
    EXPECT_NE(changed, text) << "pattern " << from << " did not match";
    writeText(bad, changed);
    return errorOf([&] { loadAntennaModel(bad); });
  };
  std::string e = corrupt("version: 1", "version: 2");
  EXPECT_NE(e.find(bad), std::string::npos) << e;
  EXPECT_NE(e.find("unsupported version 2"), std::string::npos) << e;
  e = corrupt("p_detect: [0, ", "p_detect: [");
  EXPECT_NE(e.find("'p_detect' must have 24 numbers, has 23"), std::string::npos) << e;
  e = corrupt("rss_mean: [-80, ", "rss_mean: [.nan, ");
  EXPECT_NE(e.find("'rss_mean' must be finite, got '.nan' (element 0)"), std::string::npos) << e;
  e = corrupt("dims: 3", "dims: 3\ncolour: blue");
  EXPECT_NE(e.find("unknown key 'colour'"), std::string::npos) << e;
  e = corrupt("type: combined", "type: fancy");
  EXPECT_NE(e.find("type must be"), std::string::npos) << e;
  e = corrupt("format: rfid_sensor_model/antenna_model", "format: something_else");
  EXPECT_NE(e.find("format is 'something_else'"), std::string::npos) << e;
  e = corrupt("cells: [3, 4, 2]", "cells: [3, 4, 3]");
  EXPECT_NE(e.find("must have 36 numbers, has 24"), std::string::npos) << e;
  e = corrupt("rss_std: [0.300000012", "rss_std: [-1");
  EXPECT_NE(e.find("rss_std[0]"), std::string::npos) << e;
  e = corrupt("rss_std:", "<drop line>");
  EXPECT_NE(e.find("needs rss_mean and rss_std"), std::string::npos) << e;
  e = corrupt("p_detect: [0, ", "p_detect: [0, 0, [");
  EXPECT_NE(e.find(bad), std::string::npos) << e;  // YAML syntax error still names the file
  e = errorOf([&] { loadAntennaModel(tempPath("does_not_exist.yaml")); });
  EXPECT_NE(e.find("does_not_exist.yaml: cannot open"), std::string::npos) << e;
  // Wrong types, duplicate keys, a missing required key, truncation.
  e = corrupt("dims: 3", "dims: three");
  EXPECT_NE(e.find(bad + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("'dims' must be an integer in [2, 3], got 'three'"), std::string::npos) << e;
  e = corrupt("cells: [3, 4, 2]", "cells: {x: 3}");
  EXPECT_NE(e.find("grid: 'cells' must be a list of numbers"), std::string::npos) << e;
  e = corrupt("dims: 3", "dims: 3\ndims: 3");
  EXPECT_NE(e.find("duplicate key 'dims'"), std::string::npos) << e;
  e = corrupt("p_detect:", "<drop line>");
  EXPECT_NE(e.find("missing required field 'p_detect'"), std::string::npos) << e;
  writeText(bad, text.substr(0, text.find("p_detect:") + 20));
  e = errorOf([&] { loadAntennaModel(bad); });
  EXPECT_NE(e.find(bad + ":"), std::string::npos) << e;
}

TEST(AntennaModelFile, SaveLeavesNoTemporaryFile) {
  const std::string path = tempPath("atomic.yaml");
  saveAntennaModel(path, combinedModel());
  EXPECT_TRUE(readText(path + ".tmp." + std::to_string(::getpid())).empty());
  EXPECT_FALSE(readText(path).empty());
}

namespace {
FingerprintModel fingerprintModel() {
  std::vector<double> t;
  for (int k = 0; k <= 3; ++k) {
    for (int b = 0; b < 5; ++b) t.push_back(1.0 / 3.0 + 0.01 * k + 1e-17 * b + (k == 3 && b == 4 ? -1.0 / 3.0 - 0.03 : 0.0));
  }
  FingerprintModelInfo info{"corridor.bag", "2026-12-13", 3000000, 0.123456789, 45.125};
  return FingerprintModel(3, 0.25, 5, t, info);
}
}  // namespace

TEST(FingerprintModelFile, RoundTripIsExact) {
  const FingerprintModel m = fingerprintModel();
  const std::string path = tempPath("fp.yaml");
  const std::vector<double> prior{0.7, 0.2, 0.05, 0.05};
  saveFingerprintModel(path, m, prior);
  std::vector<double> loaded_prior;
  const FingerprintModel l = loadFingerprintModel(path, &loaded_prior);
  EXPECT_EQ(l.kMax(), 3);
  EXPECT_EQ(l.distanceStep(), 0.25);
  EXPECT_EQ(l.distanceBins(), 5);
  EXPECT_EQ(l.table(), m.table());
  EXPECT_EQ(l.info().pairs, 3000000);
  EXPECT_EQ(l.info().bandwidth, 0.123456789);
  EXPECT_EQ(l.info().source, "corridor.bag");
  EXPECT_EQ(l.info().keys_per_round, 45.125);
  EXPECT_EQ(loaded_prior, prior);
  // Files from before keys_per_round was written still load; the value is then unknown (0).
  const std::string with = readText(path), without = dropLine(with, "  keys_per_round:");
  ASSERT_NE(without, with);
  writeText(path, without);
  EXPECT_EQ(loadFingerprintModel(path).info().keys_per_round, 0.0);
}

TEST(FingerprintModelFile, JaccardTablesAndOdometryNoiseRoundTripAndAreOptional) {
  FingerprintModel m = fingerprintModel();
  // Jaccard tables with 2 bins (rows J = 0, (0, 1/2], (1/2, 1]) on the EQU table's 5 distances.
  const std::vector<double> j{0.1, 0.5, 0.9, 1.0, 1.0, 0.3, 0.3, 0.1, 0.0, 0.0, 0.6, 0.2, 0.0, 0.0, 0.0};
  const std::vector<double> tj{0.2, 0.4, 0.8, 0.9, 1.0, 0.3, 0.4, 0.1, 0.1, 0.0, 0.5, 0.2, 0.1, 0.0, 0.0};
  m.setJaccard(std::make_shared<FingerprintModel>(2, 0.25, 5, j));
  m.setTagJaccard(std::make_shared<FingerprintModel>(2, 0.25, 5, tj));
  OdometryNoise noise;
  noise.known = true;
  noise.rot_per_rot = 0.031;
  noise.rot_per_trans = 0.0042;
  noise.trans_per_trans = 0.0125;
  noise.trans_per_rot = 0.0;
  noise.steps = 2500;
  noise.horizon_steps = 64;
  m.setOdometryNoise(noise);
  const std::string path = tempPath("fp_jaccard.yaml");
  saveFingerprintModel(path, m);
  const FingerprintModel l = loadFingerprintModel(path);
  ASSERT_TRUE(l.jaccard() && l.tagJaccard());
  EXPECT_EQ(l.jaccard()->kMax(), 2);
  EXPECT_EQ(l.jaccard()->table(), j);
  EXPECT_EQ(l.tagJaccard()->table(), tj);
  EXPECT_DOUBLE_EQ(l.tagJaccard()->likelihood(1, 0.125), 0.35);  // halfway between 0.3 and 0.4
  EXPECT_TRUE(l.odometryNoise().known);
  EXPECT_EQ(l.odometryNoise().rot_per_rot, 0.031);
  EXPECT_EQ(l.odometryNoise().rot_per_trans, 0.0042);
  EXPECT_EQ(l.odometryNoise().trans_per_trans, 0.0125);
  EXPECT_EQ(l.odometryNoise().steps, 2500);
  EXPECT_EQ(l.odometryNoise().horizon_steps, 64);
  // A file of the paper's model alone (as written before these keys existed) loads without either.
  saveFingerprintModel(path, fingerprintModel());
  const FingerprintModel old = loadFingerprintModel(path);
  EXPECT_FALSE(old.jaccard());
  EXPECT_FALSE(old.tagJaccard());
  EXPECT_FALSE(old.odometryNoise().known);
  // The three Jaccard keys come together; a table of the wrong height or a negative coefficient is refused.
  saveFingerprintModel(path, m);
  const std::string good = readText(path);
  std::string partial = good;
  partial.replace(partial.find("tag_jaccard_table:"), 18, "unused_jaccard_tbl:");
  writeText(path, partial);
  EXPECT_THROW(loadFingerprintModel(path), std::runtime_error);  // an unknown key, and a table missing
  writeText(path, good.substr(0, good.find("tag_jaccard_table:")));
  EXPECT_NE(errorOf([&] { loadFingerprintModel(path); }).find("come together"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("jaccard_bins: 2"), 15, "jaccard_bins: 3");
  writeText(path, bad);
  EXPECT_THROW(loadFingerprintModel(path), std::runtime_error);
  bad = good;
  const auto at = bad.find("rot_per_rot: ") + 13;
  bad.replace(at, bad.find(',', at) - at, "-0.03");
  writeText(path, bad);
  EXPECT_THROW(loadFingerprintModel(path), std::runtime_error);
}

TEST(FingerprintModelFile, RefusesCorruptFiles) {
  const std::string good = tempPath("fp_good.yaml");
  saveFingerprintModel(good, fingerprintModel(), {0.7, 0.2, 0.05, 0.05});
  const std::string text = readText(good);
  const std::string bad = tempPath("fp_bad.yaml");
  auto corrupt = [&](const std::string& from, const std::string& to) {
    const std::string changed = to == "<drop line>" ? dropLine(text, from) : replaceFirst(text, from, to);
    EXPECT_NE(changed, text) << "pattern " << from << " did not match";
    writeText(bad, changed);
    return errorOf([&] { loadFingerprintModel(bad); });
  };
  std::string e = corrupt("version: 1", "version: 0");
  EXPECT_NE(e.find(bad + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("unsupported version 0"), std::string::npos) << e;
  e = corrupt("k_max: 3", "k_max: 4");
  EXPECT_NE(e.find("k_max + 1 = 5 rows"), std::string::npos) << e;
  e = corrupt("distance_bins: 5", "distance_bins: 6");
  EXPECT_NE(e.find("'table row 0' must have 6 numbers, has 5"), std::string::npos) << e;
  e = corrupt("[0.33333333333333331", "[-0.5");
  EXPECT_NE(e.find("table row 0 value 0 = -0.500000 is not a probability in [0, 1]"), std::string::npos) << e;
  e = corrupt("[0.33333333333333331", "[1.5");
  EXPECT_NE(e.find("table row 0 value 0 = 1.500000 is not a probability in [0, 1]"), std::string::npos) << e;
  // A header claiming huge rows must be refused by the size check, not by an allocation.
  e = corrupt("distance_bins: 5", "distance_bins: 10000000");
  EXPECT_NE(e.find("'table row 0' must have 10000000 numbers, has 5"), std::string::npos) << e;
  e = corrupt("k_max: 3", "k_max: three");
  EXPECT_NE(e.find(bad + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("'k_max' must be an integer in [0, 100000], got 'three'"), std::string::npos) << e;
  e = corrupt("k_max: 3", "k_max: 3\nk_max: 3");
  EXPECT_NE(e.find("duplicate key 'k_max'"), std::string::npos) << e;
  e = corrupt("distance_step: 0.25", "distance_step: 1e308");
  EXPECT_NE(e.find("distance_step * (distance_bins - 1) is not finite"), std::string::npos) << e;
  e = corrupt("prior: [0.69999999999999996", "prior: [1.5");
  EXPECT_NE(e.find("prior values must be in [0, 1]"), std::string::npos) << e;
  e = corrupt("prior: [", "prior: [0.5, ");
  EXPECT_NE(e.find("'prior' must have 4 numbers, has 5"), std::string::npos) << e;
  // Truncated in the middle of the table.
  writeText(bad, text.substr(0, text.find("table:") + 30));
  e = errorOf([&] { loadFingerprintModel(bad); });
  EXPECT_NE(e.find(bad + ":"), std::string::npos) << e;
  e = corrupt("[0.33333333333333331", "[.inf");
  EXPECT_NE(e.find("must be finite"), std::string::npos) << e;
  e = corrupt("k_max: 3", "k_max: 3\nkmax: 3");
  EXPECT_NE(e.find("unknown key 'kmax'"), std::string::npos) << e;
  e = corrupt("distance_step:", "<drop line>");
  EXPECT_NE(e.find("missing required field 'distance_step'"), std::string::npos) << e;
  e = corrupt("keys_per_round: 45.125", "keys_per_round: -3");
  EXPECT_NE(e.find("info: keys_per_round must be in [0, 1e6]"), std::string::npos) << e;
}

TEST(ShippedModels, LoadAndAnswerPlausibly) {
  const std::string dir = std::string(RFID_SENSOR_MODEL_SOURCE_DIR) + "/models/";
  for (const char* name : {"liu_3d_combined.yaml", "liu_3d_detection.yaml", "liu_2d_combined.yaml",
                           "liu_2d_detection.yaml"}) {
    AntennaModelCounts counts;
    const AntennaModel m = loadAntennaModel(dir + name, &counts);
    EXPECT_EQ(counts.observations.size(), static_cast<std::size_t>(m.cellCount())) << name;
    // Learned on the calibrated simulator, whose diffuse multipath reads tags behind the antenna too (as the
    // real L-CAS reader does): 1 m behind, a tag is still read nearly always (0.93 against 0.96 in front), but
    // 3 m behind far less often than 3 m in front (0.19 against 0.84 in the 3D model).
    EXPECT_GT(m.detectionProbability(m.cellIndex({3.0, 0.1, 0.1})),
              2.0 * m.detectionProbability(m.cellIndex({-3.0, 0.1, 0.1}))) << name;
    if (m.type() == ModelType::kCombined) {
      // and from behind it is weaker: -63 against -47 dBm at 1 m in the 3D model.
      EXPECT_GT(m.rssMean()[m.cellIndex({1.0, 0.1, 0.1})], m.rssMean()[m.cellIndex({-1.0, 0.1, 0.1})] + 6.0) << name;
    }
    EXPECT_GT(m.maxRange(), 3.0) << name;
  }
  std::vector<double> prior;
  const FingerprintModel f = loadFingerprintModel(dir + "vorst_corridor_fingerprint.yaml", &prior);
  ASSERT_EQ(prior.size(), static_cast<std::size_t>(f.kMax() + 1));
  // Sharing k >= k_max keys is likely close by and all but impossible 10 m apart.
  EXPECT_GT(f.likelihood(f.kMax(), 0.2), 100.0 * f.likelihood(f.kMax(), 10.0));
  EXPECT_GT(f.likelihood(0, 15.0), 0.9);
}
