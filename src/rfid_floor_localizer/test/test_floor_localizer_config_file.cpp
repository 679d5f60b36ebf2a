// loadFloorLocalizerConfig refuses every kind of bad file with "<file>:<line>: <parameter> <problem>".
#include <gtest/gtest.h>

#include "rfid_core/TestParameterTable.h"

#include <fstream>

#include "rfid_floor_localizer/FloorLocalizerConfig.h"

using namespace rfid_floor_localizer;

namespace {

int counter = 0;

std::string write(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/floor_config_file_" + std::to_string(++counter) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void expectRefused(const std::string& text, const std::string& place, const std::string& problem) {
  const std::string path = write(text);
  try {
    loadFloorLocalizerConfig(path);
    ADD_FAILURE() << "loaded: " << text;
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
    EXPECT_NE(m.find(place), std::string::npos) << "place '" << place << "' not in: " << m;
    EXPECT_NE(m.find(problem), std::string::npos) << "problem '" << problem << "' not in: " << m;
  }
}

}  // namespace

TEST(FloorLocalizerConfigFile, LoadsValuesOfEveryType) {
  const FloorLocalizerConfig c = loadFloorLocalizerConfig(
      write("estimators: \"qekf, qefir\"\nprimary: qekf\nseed: 7\nreorder_delay: 0.25\npublish_tf: false\n"
            "detection_polygon: [[0.1, 0.1], [-0.1, 0.1], [-0.1, -0.1]]\nqefir_horizon: 50\n"));
  EXPECT_EQ(c.localizer.estimators, (std::vector<std::string>{"qekf", "qefir"}));
  EXPECT_EQ(c.localizer.mcpf.seed, 7u);
  EXPECT_DOUBLE_EQ(c.pipeline.reorder_delay, 0.25);
  EXPECT_FALSE(c.publish_tf);
  EXPECT_EQ(c.detection_polygon.size(), 3u);
  EXPECT_EQ(c.localizer.qefir.horizon, 50);
  const FloorLocalizerConfig empty = loadFloorLocalizerConfig(write(""));
  EXPECT_EQ(empty.localizer.qefir.horizon, 200);
}

TEST(FloorLocalizerConfigFile, RefusesUnknownAndDuplicateKeys) {
  expectRefused("qefir_horizn: 100\n", ":1:", "unknown key 'qefir_horizn'");
  expectRefused("seed: 1\nseed: 2\n", ":2:", "duplicate key 'seed' (first at line 1)");
  expectRefused("- 1\n- 2\n", ":1:", "expected a mapping");
}

TEST(FloorLocalizerConfigFile, RefusesWrongTypes) {
  expectRefused("latency: fast\n", ":1:", "parameter 'latency' must be a number, got 'fast'");
  expectRefused("qefir_horizon: 1.5\n", ":1:", "parameter 'qefir_horizon' must be an integer, got '1.5'");
  expectRefused("seed: -3\n", ":1:", "parameter 'seed' value -3 is outside the allowed range [0, 2147483647]");
  expectRefused("publish_tf: maybe\n", ":1:", "parameter 'publish_tf' must be true or false");
  expectRefused("antenna_frame: [a, b]\n", ":1:", "parameter 'antenna_frame' must be a text");
  expectRefused("estimators: [qekf, [mcpf]]\n", ":1:", "parameter 'estimators' must be a list of texts");
  expectRefused("detection_polygon: 0.1\n", ":1:", "parameter 'detection_polygon' must be [] or a list");
}

TEST(FloorLocalizerConfigFile, RefusesNonFiniteNumbersWrongSizesAndRanges) {
  expectRefused("detection_radius: .nan\n", ":1:", "'detection_radius' must be a finite number, got '.nan'");
  expectRefused("motion_alpha: [1, 2, 3]\n", ":1:", "'motion_alpha' must have 12 numbers, has 3");
  expectRefused("motion_sigma_min: [1.0e-5, .inf, 1.0e-5]\n", ":1:", "'motion_sigma_min' must be a finite number, got '.inf'");
  expectRefused("detection_polygon: [[0.1, 0.1], [0.1]]\n", ":1:", "'detection_polygon' must have 2 numbers, has 1");
  expectRefused("qefir_horizon: 1\n", ":1:", "'qefir_horizon' value 1 is outside the allowed range [2, 100000]");
  expectRefused("reorder_delay: 11\n", ":1:", "'reorder_delay' value 11 is outside the allowed range [0, 10]");
  expectRefused("estimators: [qekf]\nprimary: mcpf\n", "", "'primary' value 'mcpf' is not one of the running estimators");
  expectRefused("estimators: [qekf, ukf]\n", "", "'estimators' names an unknown estimator 'ukf'");
}

TEST(FloorLocalizerConfigFile, RefusesTruncatedAndMissingFiles) {
  expectRefused("motion_alpha: [0.3, 0.1, 0.05,\n", ":2:", "malformed YAML");
  expectRefused("latency: 0.02\nprimary: \"qe", ":2:", "malformed YAML");
  expectRefused("latency:", ":1:", "'latency' must be a number");
  const std::string path = ::testing::TempDir() + "/no_such_config.yaml";
  try {
    loadFloorLocalizerConfig(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
  }
}

TEST(FloorLocalizerConfigFile, ShippedConfigEqualsTheTable) {
  // Node (rosparam load) and offline twin (--config) start from the table's defaults: the shipped file
  // (written by scripts/param_tables.py) may not hold another value.
  FloorLocalizerConfig c = loadFloorLocalizerConfig(TEST_CONFIG_FILE);
  FloorLocalizerConfig d;
  const rfid_core::ParameterTable defaults = d.table();
  rfid_core_test::expectValuesAreDefaults(c.table(), defaults);
}
