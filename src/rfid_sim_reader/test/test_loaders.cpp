#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/World.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace rfid_sim_reader;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  const std::string path = writeTemp("world_under_test.yaml", text);
  try {
    loadWorld(path);
  } catch (const rfid_core::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(WorldLoader, ReadsTagsAndNormalisesEpc) {
  const std::string path = writeTemp("ok.yaml", "frame: map\ntags:\n  - {epc: \"e200ab\", position: [1, 2, 0.5]}\n");
  const World w = loadWorld(path);
  ASSERT_EQ(w.tags.size(), 1u);
  EXPECT_EQ(w.tags[0].epc, "E200AB");
  EXPECT_DOUBLE_EQ(w.tags[0].position.y(), 2.0);
  EXPECT_NE(w.find("E200AB"), nullptr);
}

TEST(WorldLoader, RefusesUnknownKeyWithLine) {
  const std::string m = refusal("frame: map\ntags:\n  - {epc: \"01\", position: [0, 0, 0]}\n  - {epc: \"02\", positon: [0, 0, 0]}\n");
  EXPECT_NE(m.find("world_under_test.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("tags[1]"), std::string::npos) << m;
  EXPECT_NE(m.find("missing required field 'position'"), std::string::npos) << m;
}

TEST(WorldLoader, RefusesDuplicateEpc) {
  const std::string m = refusal("frame: map\ntags:\n  - {epc: \"0A\", position: [0, 0, 0]}\n  - {epc: \"0a\", position: [1, 0, 0]}\n");
  EXPECT_NE(m.find(":4:"), std::string::npos) << m;
  EXPECT_NE(m.find("duplicate epc '0A'"), std::string::npos) << m;
}

TEST(WorldLoader, RefusesNonFiniteNumber) {
  const std::string m = refusal("frame: map\ntags:\n  - epc: \"0A\"\n    position: [0, .nan, 0]\n");
  EXPECT_NE(m.find(":4:"), std::string::npos) << m;
  EXPECT_NE(m.find("must be finite"), std::string::npos) << m;
}

TEST(WorldLoader, RefusesUnknownTopLevelKeyAndWrongFrame) {
  EXPECT_NE(refusal("frame: map\ntags: []\nobstacels: []\n").find(":3: unknown key 'obstacels'"), std::string::npos);
  EXPECT_NE(refusal("frame: odom\ntags: []\n").find("'frame' must be 'map'"), std::string::npos);
  EXPECT_NE(refusal("tags: []\n").find("missing required field 'frame'"), std::string::npos);
}

#include "rfid_sim_reader/DataPaths.h"
#include "rfid_sim_reader/Scenario.h"

namespace {
const char* kScenario = R"(name: t
world: liu_lab
robot:
  drive: differential
  start: [0, 0, 0]
  odometry: {distance_sigma: 0.01}
path:
  waypoints: [[1, 0]]
uhf_reader:
  preset: impinj_speedway_r1000
  antennas:
    - {frame: rfid_antenna_top, xyz: [0, 0, 1], rpy: [0, 0, 0]}
)";

std::string scenarioRefusal(const std::string& from, const std::string& to) {
  std::string text = kScenario;
  const auto at = text.find(from);
  if (at == std::string::npos) return "test error: '" + from + "' not in the scenario";
  text.replace(at, from.size(), to);
  const std::string path = writeTemp("scenario_under_test.yaml", text);
  try {
    loadScenario(path);
  } catch (const rfid_core::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioLoader, ReadsTheMinimalScenario) {
  const Scenario s = loadScenario(writeTemp("scenario_ok.yaml", kScenario));
  EXPECT_EQ(s.uhf_antennas.size(), 1u);
  EXPECT_DOUBLE_EQ(s.uhf_antennas[0].pose.translation().z(), 1.0);
  EXPECT_DOUBLE_EQ(s.diff_noise.distance_sigma, 0.01);
  EXPECT_EQ(s.uhf.model, "impinj_speedway_r1000");
}

TEST(ScenarioLoader, RefusesBadInputNamingLineAndProblem) {
  std::string m = scenarioRefusal("distance_sigma: 0.01", "distance_sigma: 0.01, wheel_slip: 2");
  EXPECT_NE(m.find("scenario_under_test.yaml:6: robot.odometry: unknown key 'wheel_slip'"), std::string::npos) << m;
  m = scenarioRefusal("distance_sigma: 0.01", "distance_sigma: 3");
  EXPECT_NE(m.find(":6:"), std::string::npos) << m;
  EXPECT_NE(m.find("'distance_sigma' value 3 is outside the allowed range [0, 1]"), std::string::npos) << m;
  m = scenarioRefusal("impinj_speedway_r1000", "impinj_speedway_r9");
  EXPECT_NE(m.find(":10: uhf_reader: unknown uhf reader preset 'impinj_speedway_r9'"), std::string::npos) << m;
  m = scenarioRefusal("  drive: differential\n", "");
  EXPECT_NE(m.find("missing required field 'drive'"), std::string::npos) << m;
  m = scenarioRefusal("start: [0, 0, 0]", "start: [0, .inf, 0]");
  EXPECT_NE(m.find(":5:"), std::string::npos) << m;
  EXPECT_NE(m.find("must be finite"), std::string::npos) << m;
  m = scenarioRefusal("    - {frame: rfid_antenna_top, xyz: [0, 0, 1], rpy: [0, 0, 0]}\n",
                      "    - {frame: rfid_antenna_top, xyz: [0, 0, 1], rpy: [0, 0, 0]}\n"
                      "    - {frame: rfid_antenna_top, xyz: [0, 0, 2], rpy: [0, 0, 0]}\n");
  EXPECT_NE(m.find(":13: uhf_reader: duplicate antenna frame 'rfid_antenna_top'"), std::string::npos) << m;
  m = scenarioRefusal("start: [0, 0, 0]", "start: [0, 0]");
  EXPECT_NE(m.find("'start' must have 3 numbers"), std::string::npos) << m;
}

TEST(ShippedData, EveryShippedWorldAndScenarioLoads) {
  for (const char* w : {"liu_lab", "vorst_corridor", "vorst_office", "navifloor"}) {
    const World world = loadWorld(resolveWorld(w));
    EXPECT_EQ(world.name, w);
  }
  EXPECT_EQ(loadWorld(resolveWorld("liu_lab")).tags.size(), 65u);
  EXPECT_EQ(loadWorld(resolveWorld("vorst_corridor")).tags.size(), 240u);
  EXPECT_GT(loadWorld(resolveWorld("vorst_office")).tags.size(), 400u);
  EXPECT_EQ(loadWorld(resolveWorld("navifloor")).tags.size(), 1000u);
  for (const char* s : {"liu_b110", "liu_b070", "liu_b030", "liu_training", "vorst_corridor_training",
                        "vorst_office_loop01", "vorst_office_loop13", "navifloor_square_cw5", "warehouse_inventory"})
    EXPECT_NO_THROW(loadScenario(resolveScenario(s))) << s;
  // Liu stereo baseline: top - bottom = 1.1 m.
  const Scenario liu = loadScenario(resolveScenario("liu_b110"));
  EXPECT_NEAR(liu.uhf_antennas[1].pose.translation().z() - liu.uhf_antennas[0].pose.translation().z(), 1.1, 1e-12);
  EXPECT_THROW(resolveWorld("no_such_world"), rfid_core::ConfigError);
}

TEST(WorldLoader, RefusesWrongTypesDuplicateKeysBadEpcAndTruncation) {
  EXPECT_NE(refusal("frame: map\ntags:\n  - {epc: \"0G\", position: [0, 0, 0]}\n")
                .find(":3: tags[0]: epc must be a non-empty hex string, got '0G'"), std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags:\n  - {epc: \"0A\", position: [0, x, 0]}\n")
                .find(":3: tags[0]: 'position' must be a number, got 'x'"), std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags:\n  - {epc: \"0A\", position: {x: 0}}\n")
                .find(":3: tags[0]: 'position' must be a list of numbers"), std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags: {epc: \"0A\"}\n").find(":2: 'tags' must be a list"), std::string::npos);
  EXPECT_NE(refusal("frame: map\nframe: map\ntags: []\n").find(":2: duplicate key 'frame' (first at line 1)"),
            std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags: []\n[a]: 1\n").find(":3: a key must be a plain name, not a list or mapping"),
            std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags: []\nbounds: {min: [0, 0], max: [0, 5]}\n")
                .find(":3: bounds: bounds.max must exceed bounds.min"), std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags: []\nobstacles:\n  - {min: [0, 0, 0], max: [1, 1, 1], attenuation_db: 500}\n")
                .find(":4: obstacles[0]: attenuation_db must be in [0, 100]"), std::string::npos);
  EXPECT_NE(refusal("frame: map\ntags:\n  - {epc: \"0A\", position: [0, 0, 0], normal: [0, 0, 0]}\n")
                .find(":3: tags[0]: normal must not be the zero vector"), std::string::npos);
  // Truncated mid-flow and an empty file.
  EXPECT_NE(refusal("frame: map\ntags:\n  - {epc: \"0A\", position: [0, 0").find("world_under_test.yaml:"),
            std::string::npos);
  // An empty file is an empty mapping (a config file of defaults); a world needs its frame.
  EXPECT_NE(refusal("").find("world_under_test.yaml:1: missing required field 'frame'"), std::string::npos) << refusal("");
}

TEST(ScenarioLoader, RefusesOutOfRangeRunsPathsAndSeeds) {
  std::string m = scenarioRefusal("name: t\n", "name: t\nenvironment_seed: -3\n");
  EXPECT_NE(m.find(":2: environment_seed must be >= 0"), std::string::npos) << m;
  m = scenarioRefusal("name: t\n", "name: t\nstart_time: 5e9\n");
  EXPECT_NE(m.find(":2: start_time must be in (0, 4e9) s"), std::string::npos) << m;
  m = scenarioRefusal("name: t\n", "name: t\nmin_inventories: 1.5\n");
  EXPECT_NE(m.find(":2: 'min_inventories' must be an integer"), std::string::npos) << m;
  m = scenarioRefusal("  waypoints: [[1, 0]]\n", "  square: {origin: [0, 0], side: 2, laps: 1000000000}\n");
  EXPECT_NE(m.find(":8: path.square: laps must be in [1, 250000]"), std::string::npos) << m;
  m = scenarioRefusal("  waypoints: [[1, 0]]\n", "  lawnmower: {min: [0, 0], max: [10, 10], spacing: 1e-9}\n");
  EXPECT_NE(m.find(":8: path.lawnmower: spacing gives more than 500000 lanes"), std::string::npos) << m;
  m = scenarioRefusal("  waypoints: [[1, 0]]\n", "  waypoints: [[1, 0]]\n  square: {origin: [0, 0], side: 2}\n");
  EXPECT_NE(m.find("path needs exactly one of 'waypoints', 'square', 'lawnmower'"), std::string::npos) << m;
  m = scenarioRefusal("  waypoints: [[1, 0]]\n", "  waypoints: [[1, 0]]\n  repeat: often\n");
  EXPECT_NE(m.find(":9: path: 'repeat' must be true or false"), std::string::npos) << m;
  m = scenarioRefusal("drive: differential", "drive: [differential]");
  EXPECT_NE(m.find(":4: robot: 'drive' must be a string"), std::string::npos) << m;
  m = scenarioRefusal("drive: differential", "drive: tracked");
  EXPECT_NE(m.find("drive must be 'differential' or 'mecanum', got 'tracked'"), std::string::npos) << m;
  // A float path far from the origin with a spacing below its resolution ends (one lane) instead of hanging.
  const auto lanes = lawnmowerPath({0.0, 1e17}, {1.0, 1e17 + 1000.0}, 1.0);
  EXPECT_EQ(lanes.size(), 2u);
}
