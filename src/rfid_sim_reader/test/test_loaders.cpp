#include "rfid_sim_reader/ConfigError.h"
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
  } catch (const ConfigError& e) {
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
