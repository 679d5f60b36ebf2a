#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rfid_floor_localizer/FloorMap.h"

using rfid_floor_localizer::FloorGridDefinition;
using rfid_floor_localizer::FloorMap;
using rfid_floor_localizer::FloorTag;

namespace {

FloorGridDefinition smallGrid() {
  FloorGridDefinition g;
  g.origin = Eigen::Vector2d(1.0, 2.0);
  g.pitch = 0.25;
  g.rows = 3;
  g.columns = 4;
  g.uid_prefix = "e004";
  g.uid_first = 16;
  g.uid_digits = 4;
  return g;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(FloorMap, GridUidSchemeAndPositions) {
  const FloorMap map = FloorMap::fromGrid(smallGrid());
  ASSERT_EQ(map.size(), 12u);
  // Row 1, column 2: index 16 + 1 * 4 + 2 = 22 = 0x16, prefix upper-cased.
  EXPECT_EQ(FloorMap::gridUid(smallGrid(), 1, 2), "E0040016");
  const FloorTag* t = map.find("E0040016");
  ASSERT_NE(t, nullptr);
  EXPECT_DOUBLE_EQ(t->position.x(), 1.5);
  EXPECT_DOUBLE_EQ(t->position.y(), 2.25);
  EXPECT_EQ(map.find("e0040016"), t);  // hex case does not matter
  EXPECT_EQ(map.find("E0040099"), nullptr);
  EXPECT_NEAR(map.minimumSpacing(), 0.25, 1e-12);
}

TEST(FloorMap, NearbyTagsFromTheIndex) {
  const FloorMap map = FloorMap::fromGrid(smallGrid());
  auto near = [&](Eigen::Vector2d p, double r) {
    std::vector<std::string> ids;
    map.forEachTagNear(p, r, [&](const FloorTag& t) {
      if ((t.position - p).norm() <= r) ids.push_back(t.uid);
    });
    return ids;
  };
  EXPECT_EQ(near({1.5, 2.25}, 0.1), std::vector<std::string>{"E0040016"});
  // Half-way between four tags, 0.177 m from each.
  EXPECT_EQ(near({1.125, 2.125}, 0.18).size(), 4u);
  EXPECT_TRUE(near({1.125, 2.125}, 0.17).empty());
  // Outside the bounding box, next to the corner tag (row 0, column 0).
  EXPECT_EQ(near({0.95, 1.95}, 0.1), std::vector<std::string>{"E0040010"});
  EXPECT_TRUE(near({-5.0, -5.0}, 0.3).empty());
  EXPECT_TRUE(near({std::nan(""), 0.0}, 0.3).empty());
}

TEST(FloorMap, RefusesBadDefinitions) {
  FloorGridDefinition g = smallGrid();
  g.pitch = 0.0;
  EXPECT_THROW(FloorMap::fromGrid(g), std::invalid_argument);
  g = smallGrid();
  g.rows = 0;
  EXPECT_THROW(FloorMap::fromGrid(g), std::invalid_argument);
  g = smallGrid();
  g.uid_digits = 1;  // indices 16..27 do not fit one hex digit
  EXPECT_THROW(FloorMap::fromGrid(g), std::invalid_argument);
  g = smallGrid();
  g.uid_prefix = "E0G4";
  EXPECT_THROW(FloorMap::fromGrid(g), std::invalid_argument);
  EXPECT_THROW(FloorMap::fromTags({{"AA", {0, 0}}, {"aa", {1, 0}}}), std::invalid_argument);
  EXPECT_THROW(FloorMap::fromTags({{"", {0, 0}}}), std::invalid_argument);
  EXPECT_THROW(FloorMap::fromTags({{"AB", {std::nan(""), 0}}}), std::invalid_argument);
}

TEST(FloorMap, LoadsGridAndWorldTagList) {
  const std::string path = writeFile("floor_ok.yaml",
                                     "frame: map\n"
                                     "grid: {origin: [1.0, 2.0], pitch: 0.25, rows: 3, columns: 4,\n"
                                     "       uid_prefix: E004, uid_first: 16, uid_digits: 4}\n"
                                     "tags:\n"
                                     "  - {epc: \"ABCDEF\", position: [5.0, 6.0, 0.0]}\n"
                                     "  - {epc: \"abcdee\", position: [5.25, 6.0]}\n");
  const FloorMap map = FloorMap::loadYaml(path);
  EXPECT_EQ(map.size(), 14u);
  ASSERT_NE(map.find("ABCDEE"), nullptr);
  EXPECT_DOUBLE_EQ(map.find("ABCDEE")->position.x(), 5.25);
  ASSERT_NE(map.find("E004001B"), nullptr);  // last grid tag: 16 + 11 = 27
  EXPECT_DOUBLE_EQ(map.find("E004001B")->position.y(), 2.5);
}

// The shipped grid definition of the simulator's NaviFloor world lists the same tags at the same places as
// the world's explicit list (both formats of one floor).
TEST(FloorMap, ShippedNaviFloorGridMatchesTheWorldList) {
  const FloorMap grid = FloorMap::loadYaml(NAVIFLOOR_GRID_FILE);
  const FloorMap world = FloorMap::loadYaml(NAVIFLOOR_WORLD_FILE);
  ASSERT_EQ(grid.size(), 1000u);
  ASSERT_EQ(world.size(), grid.size());
  for (const FloorTag& t : world.tags()) {
    const FloorTag* g = grid.find(t.uid);
    ASSERT_NE(g, nullptr) << t.uid;
    EXPECT_NEAR((g->position - t.position).norm(), 0.0, 1e-9) << t.uid;
  }
}
