// loadFloorLocalizerConfig refuses every kind of bad file with "<file>: <key> (line n): <problem>".
#include <gtest/gtest.h>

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
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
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
  expectRefused("qefir_horizn: 100\n", "qefir_horizn (line 1)", "unknown key");
  expectRefused("seed: 1\nseed: 2\n", "seed (line 2)", "duplicate key");
  expectRefused("- 1\n- 2\n", "", "must be a mapping");
}

TEST(FloorLocalizerConfigFile, RefusesWrongTypes) {
  expectRefused("latency: fast\n", "latency (line 1)", "must be a number, got 'fast'");
  expectRefused("qefir_horizon: 1.5\n", "qefir_horizon (line 1)", "must be an integer in [2, 100000], got '1.5'");
  expectRefused("seed: -3\n", "seed (line 1)", "must be an integer in [0, 2147483647]");
  expectRefused("publish_tf: maybe\n", "publish_tf (line 1)", "must be true or false");
  expectRefused("antenna_frame: [a, b]\n", "antenna_frame (line 1)", "must be a string");
  expectRefused("estimators: [qekf, [mcpf]]\n", "estimators[1] (line 1)", "must be a string");
  expectRefused("detection_polygon: 0.1\n", "detection_polygon (line 1)", "must be [] or a list");
}

TEST(FloorLocalizerConfigFile, RefusesNonFiniteNumbersWrongSizesAndRanges) {
  expectRefused("detection_radius: .nan\n", "detection_radius (line 1)", "must be finite");
  expectRefused("motion_alpha: [1, 2, 3]\n", "motion_alpha (line 1)", "must be a list of 12 numbers");
  expectRefused("motion_sigma_min: [1.0e-5, .inf, 1.0e-5]\n", "motion_sigma_min[1]", "must be finite");
  expectRefused("detection_polygon: [[0.1, 0.1], [0.1]]\n", "detection_polygon[1]", "must be a list of 2 numbers");
  expectRefused("qefir_horizon: 1\n", "qefir_horizon (line 1)", "must be an integer in [2, 100000], got '1'");
  expectRefused("reorder_delay: 11\n", "", "reorder_delay must be in [0, 10] s");
  expectRefused("estimators: [qekf]\nprimary: mcpf\n", "", "primary 'mcpf' must be one of the running estimators");
  expectRefused("estimators: [qekf, ukf]\n", "", "unknown estimator 'ukf'");
}

TEST(FloorLocalizerConfigFile, RefusesTruncatedAndMissingFiles) {
  expectRefused("motion_alpha: [0.3, 0.1, 0.05,\n", "line 2", "not valid YAML (truncated?)");
  expectRefused("latency: 0.02\nprimary: \"qe", "line 2", "not valid YAML (truncated?)");
  expectRefused("latency:", "latency (line 1)", "must be a number");
  const std::string path = ::testing::TempDir() + "/no_such_config.yaml";
  try {
    loadFloorLocalizerConfig(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the file");
  }
}
