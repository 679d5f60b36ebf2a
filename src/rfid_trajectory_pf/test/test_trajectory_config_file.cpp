#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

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

TEST(TrajectoryConfigFile, ShippedConfigEqualsTheCodeDefaults) {
  // Node (rosparam load) and offline twin (--config) must start from the same values as the code.
  const auto c = loadTrajectoryConfig(RFID_TRAJECTORY_PF_CONFIG_DIR "/trajectory_pf.yaml");
  const TrajectoryEstimatorParams d;
  const auto& f = c.estimator.filter;
  EXPECT_EQ(f.particles, d.filter.particles);
  EXPECT_EQ(f.e_min, d.filter.e_min);
  EXPECT_EQ(f.s_max, d.filter.s_max);
  EXPECT_EQ(f.resample_threshold, d.filter.resample_threshold);
  EXPECT_EQ(f.candidate_min_age, d.filter.candidate_min_age);
  EXPECT_EQ(f.oblivion_age, d.filter.oblivion_age);
  EXPECT_NEAR(f.candidate_axis_tolerance, d.filter.candidate_axis_tolerance, 1e-9);  // written with 9 digits
  EXPECT_EQ(f.seed, d.filter.seed);
  EXPECT_EQ(f.motion.rot_per_rot, d.filter.motion.rot_per_rot);
  EXPECT_EQ(f.motion.rot_per_trans, d.filter.motion.rot_per_trans);
  EXPECT_EQ(f.motion.trans_per_trans, d.filter.motion.trans_per_trans);
  EXPECT_EQ(f.motion.trans_per_rot, d.filter.motion.trans_per_rot);
  EXPECT_EQ(f.motion.min_rot_std, d.filter.motion.min_rot_std);
  EXPECT_EQ(f.motion.min_trans_std, d.filter.motion.min_trans_std);
  EXPECT_EQ(c.estimator.odometry.max_gap, d.odometry.max_gap);
  EXPECT_EQ(c.estimator.odometry.max_speed, d.odometry.max_speed);
  EXPECT_EQ(c.estimator.odometry.max_turn_rate, d.odometry.max_turn_rate);
  EXPECT_EQ(c.estimator.odometry.horizon, d.odometry.horizon);
  EXPECT_EQ(c.estimator.odometry_wait, d.odometry_wait);
  EXPECT_EQ(c.estimator.rot_noise_scale, d.rot_noise_scale);
  EXPECT_EQ(c.estimator.max_pending, d.max_pending);
  EXPECT_EQ(c.estimator.density_tolerance, d.density_tolerance);
  EXPECT_EQ(f.similarity, d.filter.similarity);
  EXPECT_EQ(f.min_ess_ratio, d.filter.min_ess_ratio);
  EXPECT_EQ(c.estimator.estimate, d.estimate);
  EXPECT_EQ(c.estimator.motion_from_model, d.motion_from_model);
  EXPECT_TRUE(c.estimator.antennas.empty());
  EXPECT_TRUE(c.model.empty());  // the model is per robot, not a default
}

TEST(TrajectoryConfigFile, ValuesOverrideTheBase) {
  TrajectoryEstimatorParams base;
  base.filter.particles = 77;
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
  EXPECT_NE(e.find("'motion/rot_per_rotation': unknown key"), std::string::npos) << e;
  e = errorOf("resample_threshold: 1.5\n");  // range checked by the parameters themselves
  EXPECT_NE(e.find("resample_threshold"), std::string::npos) << e;
  EXPECT_NE(e.find(file), std::string::npos) << e;
  e = errorOf("odometry: 3\n");
  EXPECT_NE(e.find("'odometry': expected a mapping"), std::string::npos) << e;
  e = errorOf("publish_tf: maybe\n");
  EXPECT_NE(e.find("true or false"), std::string::npos) << e;
  e = errorOf("oblivion_age: .nan\n");
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  e = errorOf("particles: [1\n");
  EXPECT_NE(e.find("not YAML"), std::string::npos) << e;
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
