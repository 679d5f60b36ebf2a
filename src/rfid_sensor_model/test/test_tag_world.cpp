#include <gtest/gtest.h>

#include "rfid_core/TestTempDir.h"
#include "rfid_sensor_model/TagWorld.h"

using namespace rfid_sensor_model;
using rfid_core_test::tempPath;
using rfid_core_test::writeText;

namespace {
std::string errorOf(const std::string& text) {
  const std::string path = tempPath("world_bad.yaml");
  writeText(path, text);
  try {
    TagWorld::read(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}
}  // namespace

TEST(TagWorld, ReadsTagsAndToleratesSimulatorKeys) {
  const std::string path = tempPath("world.yaml");
  writeText(path,
            "name: lab\n"
            "frame: map\n"
            "bounds: [0, 0, 10, 6]\n"
            "obstacles:\n  - {type: box, min: [1, 1], max: [2, 2]}\n"
            "tags:\n"
            "  - {epc: e2000001, position: [1.0, 2.0, 0.5]}\n"
            "  - epc: \"E2000002\"\n    position: [-3, 0.25, 2.5]\n    normal: [0, 0, 1]\n");
  const TagWorld w = TagWorld::read(path);
  EXPECT_EQ(w.frame(), "map");
  ASSERT_EQ(w.tags().size(), 2u);
  EXPECT_EQ(w.tags()[0].epc, "E2000001");  // upper-cased
  EXPECT_EQ(w.tags()[0].line, 7);
  EXPECT_EQ(w.tags()[1].position, Eigen::Vector3d(-3.0, 0.25, 2.5));
  ASSERT_NE(w.find("e2000002"), nullptr);
  EXPECT_EQ(w.find("E2000002")->line, 8);
  EXPECT_EQ(w.find("E2000003"), nullptr);
  EXPECT_EQ(w.ignoredKeys(), (std::vector<std::string>{"bounds", "name", "obstacles", "tags[].normal"}));
}

TEST(TagWorld, RefusesBadWorldsNamingFileAndLine) {
  const std::string path = tempPath("world_bad.yaml");
  std::string e = errorOf("frame: map\ntags:\n  - {epc: AA, position: [1, 2, 3]}\n  - {epc: aa, position: [1, 2, 3]}\n");
  EXPECT_NE(e.find(path + ":4: duplicate epc AA (first at line 3)"), std::string::npos) << e;
  e = errorOf("frame: map\ntags:\n  - {epc: AB, position: [1, .nan, 3]}\n");
  EXPECT_NE(e.find(path + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("tags[0]: 'position' must be finite, got '.nan' (element 1)"), std::string::npos) << e;
  e = errorOf("frame: map\ntags:\n  - {epc: AB, position: [1, 2]}\n");
  EXPECT_NE(e.find("'position' must have 3 numbers, has 2"), std::string::npos) << e;
  e = errorOf("frame: map\ntags:\n  - {epc: AB}\n");
  EXPECT_NE(e.find("missing required field 'position'"), std::string::npos) << e;
  e = errorOf("frame: map\ntags:\n  - {epc: XYZ, position: [1, 2, 3]}\n");
  EXPECT_NE(e.find(path + ":3: epc 'XYZ'"), std::string::npos) << e;
  e = errorOf("tags: []\n");
  EXPECT_NE(e.find("missing required field 'frame'"), std::string::npos) << e;
  e = errorOf("frame: map\n");
  EXPECT_NE(e.find("missing required field 'tags'"), std::string::npos) << e;
  e = errorOf("frame: map\ntags: [\n");
  EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
  // Unknown and duplicate keys, at the top and per tag; wrong types.
  EXPECT_EQ(errorOf("frame: map\ntag: []\ntags: []\n"),
            path + ":2: unknown key 'tag' (allowed: frame, tags, name, description, source, bounds, obstacles)");
  EXPECT_EQ(errorOf("frame: map\ntags:\n  - {epc: AB, position: [1, 2, 3], orientation: [0, 0, 1]}\n"),
            path + ":3: tags[0]: unknown key 'orientation' (allowed: epc, position, normal, axis, "
                   "mounting_loss_db)");
  EXPECT_EQ(errorOf("frame: map\nframe: odom\ntags: []\n"), path + ":2: duplicate key 'frame' (first at line 1)");
  EXPECT_EQ(errorOf("frame: map\ntags:\n  - {epc: AB, position: [1, 2, 3], epc: AC}\n"),
            path + ":3: tags[0]: duplicate key 'epc' (first at line 3)");
  EXPECT_EQ(errorOf("frame: map\ntags: {epc: AB}\n"), path + ":2: 'tags' must be a list");
  EXPECT_EQ(errorOf("frame: [map]\ntags: []\n"), path + ":1: 'frame' must be a string");
  EXPECT_EQ(errorOf("frame: map\ntags:\n  - {epc: AB, position: [1, x, 3]}\n"),
            path + ":3: tags[0]: 'position' must be a number, got 'x' (element 1)");
  EXPECT_EQ(errorOf(""), path + ":1: missing required field 'frame'");
}

TEST(TagWorld, NormalizeEpc) {
  std::string out;
  EXPECT_TRUE(normalizeEpc("3008abcd", out));
  EXPECT_EQ(out, "3008ABCD");
  EXPECT_FALSE(normalizeEpc("", out));
  EXPECT_FALSE(normalizeEpc("30 08", out));
}
