#include <gtest/gtest.h>

#include "rfid_core/TestParameterTable.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "rfid_trajectory_pf/TrajectoryConfigFile.h"

using namespace rfid_trajectory_pf;

namespace {
std::string writeFile(const std::string& text) {
  const std::string path = testing::TempDir() + "trajectory_config_test.yaml";
  std::ofstream(path) << text;
  return path;
}
std::string errorOf(const std::string& text) {
  try {
    loadTrajectoryConfig(writeFile(text));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TrajectoryConfigFile, ShippedConfigEqualsTheTable) {
  // Node (rosparam load) and offline twin (--config) start from the table's defaults: the shipped file may
  // not hold another value, and every parameter of the table is in it (scripts/param_tables.py writes it).
  TrajectoryConfig c = loadTrajectoryConfig(RFID_TRAJECTORY_PF_CONFIG_DIR "/trajectory_pf.yaml");
  TrajectoryConfig d;
  const rfid_core::ParameterTable defaults = d.table();
  rfid_core_test::expectValuesAreDefaults(c.table(), defaults);
  EXPECT_TRUE(c.model.empty());  // the model is per robot, not a default
  const YAML::Node file = YAML::LoadFile(RFID_TRAJECTORY_PF_CONFIG_DIR "/trajectory_pf.yaml");
  for (const auto& e : defaults.entries()) {
    if (e.name == "model") continue;  // commented out: per robot
    YAML::Node n = file;
    std::string rest = e.name;
    for (auto slash = rest.find('/'); slash != std::string::npos; slash = rest.find('/')) {
      n.reset(n[rest.substr(0, slash)]);
      rest = rest.substr(slash + 1);
    }
    EXPECT_TRUE(n[rest].IsDefined()) << e.name << " is missing from config/trajectory_pf.yaml";
  }
}

TEST(TrajectoryConfigFile, ValuesOverrideTheBase) {
  TrajectoryConfig base;
  base.estimator.filter.particles = 77;
  const auto c = loadTrajectoryConfig(
      writeFile("e_min: 8\nmotion:\n  rot_per_trans: 0.03\nodometry:\n  max_gap: 2.5\nantennas: [a, b]\n"
                "model: m.yaml\nmap_frame: world\npublish_tf: true\n"),
      base);
  EXPECT_EQ(c.estimator.filter.particles, 77);  // absent: kept
  EXPECT_EQ(c.estimator.filter.e_min, 8);
  EXPECT_EQ(c.estimator.filter.motion.rot_per_trans, 0.03);
  EXPECT_EQ(c.estimator.odometry.max_gap, 2.5);
  ASSERT_EQ(c.estimator.antennas.size(), 2u);
  EXPECT_EQ(c.estimator.antennas[1], "b");
  EXPECT_EQ(c.model, "m.yaml");
}

TEST(TrajectoryConfigFile, BadFilesAreRefusedWithFileKeyAndProblem) {
  const std::string file = testing::TempDir() + "trajectory_config_test.yaml";
  std::string e = errorOf("particles: many\n");
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("'particles'"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
  e = errorOf("e_min: 5.5\n");
  EXPECT_NE(e.find("'e_min'"), std::string::npos) << e;
  EXPECT_NE(e.find("integer"), std::string::npos) << e;
  e = errorOf("s_max: 0\n");
  EXPECT_NE(e.find("[1, 10000]"), std::string::npos) << e;
  e = errorOf("motion:\n  rot_per_rotation: 0.1\n");  // typo
  EXPECT_NE(e.find("motion: unknown key 'rot_per_rotation'"), std::string::npos) << e;
  e = errorOf("resample_threshold: 1.5\n");  // range checked by the parameters themselves
  EXPECT_NE(e.find("resample_threshold"), std::string::npos) << e;
  EXPECT_NE(e.find(file), std::string::npos) << e;
  e = errorOf("odometry: 3\n");
  EXPECT_NE(e.find("odometry: expected a mapping"), std::string::npos) << e;
  e = errorOf("publish_tf: maybe\n");
  EXPECT_NE(e.find("true or false"), std::string::npos) << e;
  e = errorOf("oblivion_age: .nan\n");
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  e = errorOf("particles: [1\n");
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  EXPECT_THROW(loadTrajectoryConfig("/nonexistent/trajectory.yaml"), std::runtime_error);
  e = errorOf("similarity: cosine\n");
  EXPECT_NE(e.find("'similarity'"), std::string::npos) << e;
  EXPECT_NE(e.find("tag_jaccard"), std::string::npos) << e;  // names the allowed values
  e = errorOf("estimate: median\n");
  EXPECT_NE(e.find("'estimate'"), std::string::npos) << e;
  e = errorOf("min_ess_ratio: 1.0\n");
  EXPECT_NE(e.find("min_ess_ratio"), std::string::npos) << e;
  e = errorOf("motion:\n  from_model: sometimes\n");
  EXPECT_NE(e.find("'motion/from_model'"), std::string::npos) << e;
  const auto c = loadTrajectoryConfig(writeFile("similarity: jaccard\nestimate: smoothed\nmotion:\n  from_model: false\n"));
  EXPECT_EQ(c.estimator.filter.similarity, Similarity::kJaccard);
  EXPECT_EQ(c.estimator.estimate, TrajectoryEstimate::kSmoothed);
  EXPECT_FALSE(c.estimator.motion_from_model);
  EXPECT_EQ(errorOf(""), "");  // empty file: all defaults
}
