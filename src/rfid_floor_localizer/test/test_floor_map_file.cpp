// FloorMap::loadYaml refuses every kind of bad file with "<file>: <place> (line n): <problem>".
#include <gtest/gtest.h>

#include <fstream>

#include "rfid_floor_localizer/FloorMap.h"

using rfid_floor_localizer::FloorMap;

namespace {

int counter = 0;

// Writes `text` to a fresh file and returns the loader's message ("" if it loaded) and the path.
std::pair<std::string, std::string> load(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/floor_map_file_" + std::to_string(++counter) + ".yaml";
  std::ofstream(path) << text;
  try {
    FloorMap::loadYaml(path);
  } catch (const std::runtime_error& e) {
    return {e.what(), path};
  }
  return {"", path};
}

// The message names the file, the place and the problem.
void expectRefused(const std::string& text, const std::string& place, const std::string& problem) {
  const auto [message, path] = load(text);
  ASSERT_FALSE(message.empty()) << "loaded: " << text;
  EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
  EXPECT_NE(message.find(place), std::string::npos) << "place '" << place << "' not in: " << message;
  EXPECT_NE(message.find(problem), std::string::npos) << "problem '" << problem << "' not in: " << message;
}

const char* kGrid = "grid: {origin: [0, 0], pitch: 0.25, rows: 2, columns: 3, uid_prefix: E0}\n";

}  // namespace

TEST(FloorMapFile, LoadsAGoodFile) {
  EXPECT_EQ(load(kGrid).first, "");
  EXPECT_EQ(load(std::string("frame: map\nname: x\nbounds: {min: [0, 0], max: [1, 1]}\n") + kGrid +
                 "tags:\n  - {epc: AB, position: [3, 3, 0], normal: [0, 0, 1]}\n").first, "");
}

TEST(FloorMapFile, RefusesUnknownAndDuplicateKeys) {
  expectRefused(std::string(kGrid) + "tgas: []\n", ":2:", "unknown key 'tgas'");
  expectRefused("grid: {origin: [0, 0], pitch: 0.25, rows: 2, columns: 3, uid_prefix: E0, colums: 3}\n",
                ":1: grid:", "unknown key 'colums'");
  expectRefused("tags:\n  - {epc: AB, position: [1, 0], rssi: 3}\n", ":2: tags[0]:", "unknown key 'rssi'");
  expectRefused(std::string(kGrid) + "grid: {}\n", ":2:", "duplicate key 'grid' (first at line 1)");
}

TEST(FloorMapFile, RefusesMissingFields) {
  expectRefused("grid: {origin: [0, 0], rows: 3, columns: 4, uid_prefix: E0}\n", ":1: grid:", "missing required field 'pitch'");
  expectRefused("tags:\n  - {position: [1, 0]}\n", ":2: tags[0]:", "missing required field 'epc'");
  expectRefused("name: empty\n", "", "neither 'grid' nor 'tags' given");
}

TEST(FloorMapFile, RefusesWrongTypes) {
  expectRefused("grid: {origin: [0, 0], pitch: abc, rows: 3, columns: 4, uid_prefix: E0}\n", ":1: grid:",
                "'pitch' must be a number, got 'abc'");
  expectRefused("grid: {origin: [0, 0], pitch: 0.25, rows: 2.5, columns: 4, uid_prefix: E0}\n", ":1: grid:",
                "'rows' must be an integer in [1, 250000], got '2.5'");
  expectRefused("grid: {origin: [0, 0], pitch: 0.25, rows: 2, columns: 4, uid_prefix: E0, uid_first: -1}\n",
                ":1: grid:", "'uid_first' must be an integer in [0, 2^64), got '-1'");
  expectRefused("tags: {epc: AB}\n", ":1:", "'tags' must be a list");
  expectRefused("tags:\n  - {epc: [AB], position: [1, 0]}\n", ":2: tags[0]:", "'epc' must be a string");
  expectRefused("tags:\n  - {epc: 'X1', position: [1, 0]}\n", "tags[0] (line 2)", "UID must be non-empty hex, got 'X1'");
  expectRefused("frame: odom\ntags: []\n", ":1:", "'frame' must be 'map', got 'odom'");
}

TEST(FloorMapFile, RefusesNonFiniteNumbersAndWrongSizes) {
  expectRefused("tags:\n  - {epc: A1, position: [.nan, 0]}\n", ":2: tags[0]:", "'position' must be finite, got '.nan'");
  expectRefused("grid: {origin: [0, .inf], pitch: 0.25, rows: 2, columns: 3, uid_prefix: E0}\n",
                ":1: grid:", "'origin' must be finite, got '.inf'");
  expectRefused("tags:\n  - {epc: A1, position: [1]}\n", ":2: tags[0]:", "'position' must have 2 or 3 numbers, has 1");
  expectRefused("grid: {origin: [0, 0, 0], pitch: 0.25, rows: 2, columns: 3, uid_prefix: E0}\n", ":1: grid:",
                "'origin' must have 2 numbers, has 3");
  expectRefused("grid: {origin: [0, 0], pitch: 0.25, rows: 1000, columns: 1000, uid_prefix: E0}\n", "grid",
                "more than 250000 tags");
  expectRefused("tags:\n  - {epc: A1, position: [2.0e6, 0]}\n", "tags[0] (line 2)", "beyond +-");
  expectRefused("grid: {origin: [0, 0], pitch: -0.25, rows: 2, columns: 3, uid_prefix: E0}\n", ":1: grid:",
                "grid.pitch must be finite and > 0");
}

TEST(FloorMapFile, RefusesDuplicateUidsAndPositions) {
  expectRefused("tags:\n  - {epc: A1, position: [1, 0]}\n  - {epc: a1, position: [2, 0]}\n", "tags[1] (line 3)",
                "duplicate tag UID A1 (also tags[0] (line 2))");
  expectRefused("tags:\n  - {epc: A1, position: [1, 0]}\n  - {epc: A2, position: [1.0005, 0]}\n", "tags[1] (line 3)",
                "within 1 mm of tag A1");
  // A listed tag that repeats a grid tag's UID (grid tag (0, 1) is E00001).
  expectRefused(std::string(kGrid) + "tags:\n  - {epc: E000000001, position: [5, 5]}\n", "tags[0] (line 3)",
                "duplicate tag UID E000000001 (also grid)");
}

TEST(FloorMapFile, RefusesTruncatedAndMissingFiles) {
  expectRefused("tags: [ {epc: A1, position: [1, 0] \n", ":2:", "malformed YAML");
  expectRefused("grid: {origin: [0, 0], pitch: 0.2", ":1:", "malformed YAML");
  // Cut after a key: the value is missing.
  expectRefused("tags:\n  - {epc: A1, position: [1, 0]}\n  - epc: A2\n    position:", ":4: tags[1]:", "'position' must be a list of numbers");
  const std::string path = ::testing::TempDir() + "/does_not_exist.yaml";
  try {
    FloorMap::loadYaml(path);
    FAIL() << "loaded a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
  }
}
