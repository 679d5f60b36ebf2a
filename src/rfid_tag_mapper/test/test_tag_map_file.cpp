// TagMapFile refusals: every class of bad input is refused with a std::runtime_error whose message names the
// file, the place (line and key path) and the problem; good files (also the writer's own) load.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "rfid_tag_mapper/TagMapFile.h"

using rfid_tag_mapper::loadTagMap;

namespace {

const char* kGoodTag = "  - {epc: \"e200ab\", position: [1, 2, 0.5], covariance: [0.04, 0.001, 0, 0.001, 0.09, 0, 0, 0, 0.25], detections: 17}\n";

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/tag_map_file_" + name + ".yaml";
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Loads `content` and returns the refusal message ("" if it loaded).
std::string refusal(const std::string& name, const std::string& content) {
  const std::string path = writeFile(name, content);
  std::string message;
  try {
    loadTagMap(path);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

// The message names the file (by its test name), every expected fragment, and (when given) the line.
void expectRefused(const std::string& name, const std::string& content, const std::vector<std::string>& fragments,
                   int line = 0) {
  const std::string m = refusal(name, content);
  ASSERT_FALSE(m.empty()) << name << ": loaded although it should be refused";
  EXPECT_NE(m.find("tag_map_file_" + name + ".yaml"), std::string::npos) << m;
  for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' not in: " << m;
  if (line > 0) {
    EXPECT_NE(m.find(".yaml:" + std::to_string(line) + ":"), std::string::npos) << m;
  }
}

}  // namespace

TEST(TagMapFileStrict, LoadsAGoodFileAndNormalisesTheEpc) {
  const std::string path = writeFile("good", std::string("frame: odom\ntags:\n") + kGoodTag);
  std::string frame;
  const auto tags = loadTagMap(path, &frame);
  std::remove(path.c_str());
  EXPECT_EQ(frame, "odom");
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0].epc, "E200AB");
  EXPECT_DOUBLE_EQ(tags[0].position.z(), 0.5);
  EXPECT_DOUBLE_EQ(tags[0].covariance(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(tags[0].covariance(2, 2), 0.25);
  EXPECT_EQ(tags[0].detections, 17);
  EXPECT_TRUE(loadTagMap(writeFile("empty_list", "frame: map\ntags: []\n")).empty());
}

TEST(TagMapFileStrict, RefusesUnknownKeys) {
  expectRefused("unknown_top", std::string("frame: map\nversion: 2\ntags:\n") + kGoodTag, {"unknown key 'version'"}, 2);
  expectRefused("unknown_tag", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1, colour: red}\n",
                {"tags[0]", "unknown key 'colour'"}, 3);
  expectRefused("duplicate_key", "frame: map\nframe: odom\ntags: []\n", {"duplicate key 'frame'"}, 2);
}

TEST(TagMapFileStrict, RefusesMissingFields) {
  expectRefused("no_frame", std::string("tags:\n") + kGoodTag, {"missing required field 'frame'"});
  expectRefused("no_tags", "frame: map\n", {"missing required field 'tags'"});
  expectRefused("no_epc", "frame: map\ntags:\n  - {position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "missing required field 'epc'"}, 3);
  expectRefused("no_covariance", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], detections: 1}\n",
                {"tags[0]", "missing required field 'covariance'"}, 3);
  expectRefused("no_detections", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n",
                {"tags[0]", "missing required field 'detections'"}, 3);
  expectRefused("empty_file", "", {"is empty"});
}

TEST(TagMapFileStrict, RefusesWrongTypes) {
  expectRefused("tags_not_list", "frame: map\ntags: {epc: AB}\n", {"'tags' must be a list"}, 2);
  expectRefused("tag_not_map", "frame: map\ntags:\n  - AB\n", {"tags[0]", "expected a mapping"}, 3);
  expectRefused("frame_list", "frame: [map]\ntags: []\n", {"'frame' must be a string"}, 1);
  expectRefused("position_word", "frame: map\ntags:\n  - {epc: AB, position: [0, x, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "'position' must be a number, got 'x' (element 1)"}, 3);
  expectRefused("detections_float", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1.5}\n",
                {"tags[0]", "'detections' must be an integer in [0, ", "got '1.5'"}, 3);
  expectRefused("detections_negative", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: -3}\n",
                {"tags[0]", "'detections' must be an integer in [0, ", "got '-3'"}, 3);
  expectRefused("epc_not_hex", "frame: map\ntags:\n  - {epc: E2G0, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "not a hexadecimal EPC"}, 3);
  expectRefused("top_scalar", "just text\n", {"expected a mapping at the top level"});
}

TEST(TagMapFileStrict, RefusesNonFiniteNumbers) {
  expectRefused("nan_position", "frame: map\ntags:\n  - {epc: AB, position: [.nan, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "'position' must be finite", "(element 0)"}, 3);
  expectRefused("inf_covariance", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, .inf], detections: 1}\n",
                {"tags[0]", "'covariance' must be finite", "(element 8)"}, 3);
}

TEST(TagMapFileStrict, RefusesWrongSizesAndNonCovariances) {
  expectRefused("covariance_6", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 1, 0, 1], detections: 1}\n",
                {"tags[0]", "'covariance' must have 9 numbers, has 6"}, 3);
  expectRefused("position_4", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1, 2], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "'position' must have 3 numbers, has 4"}, 3);
  expectRefused("negative_variance", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, -1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "covariance", "negative"}, 3);
  expectRefused("asymmetric", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0.5, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[0]", "covariance is not symmetric"}, 3);
}

TEST(TagMapFileStrict, RefusesDuplicateEpcsAlsoAfterNormalisation) {
  expectRefused("duplicate_epc", std::string("frame: map\ntags:\n") + kGoodTag +
                "  - {epc: E200AB, position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], detections: 1}\n",
                {"tags[1]", "duplicate EPC E200AB"}, 4);
}

TEST(TagMapFileStrict, RefusesTruncatedFiles) {
  // The writer's own output cut at every byte: every prefix is refused (the tag list is one flow sequence
  // closed on the last line), except the one that lacks only the final newline.
  std::vector<rfid_tag_mapper::TagEstimate> tags(3);
  for (int i = 0; i < 3; ++i) {
    tags[i].epc = "E2000" + std::to_string(i);
    tags[i].position = Eigen::Vector3d(i, -i, 0.5 * i);
    tags[i].covariance = 0.01 * (i + 1) * Eigen::Matrix3d::Identity();
    tags[i].detections = 10 + i;
  }
  const std::string full = rfid_tag_mapper::tagMapToYaml(tags);
  ASSERT_EQ(full.back(), '\n');
  int refused = 0;
  for (std::size_t cut = 0; cut + 1 < full.size(); ++cut) {
    const std::string m = refusal("cut", full.substr(0, cut));
    EXPECT_FALSE(m.empty()) << "loaded although cut at byte " << cut << ":\n" << full.substr(0, cut);
    if (m.empty()) continue;
    ++refused;
    EXPECT_NE(m.find("tag_map_file_cut.yaml"), std::string::npos) << m;
  }
  EXPECT_EQ(refused, static_cast<int>(full.size()) - 1);
  const std::string path = writeFile("cut_newline", full.substr(0, full.size() - 1));
  EXPECT_EQ(loadTagMap(path).size(), 3u);
  std::remove(path.c_str());
  expectRefused("torn_flow", "frame: map\ntags:\n  - {epc: AB, position: [0, 0, 1], covariance: [1, 0, 0, 0,", {"malformed YAML"});
}

TEST(TagMapFileStrict, RefusesAMissingFileWithItsName) {
  try {
    loadTagMap("/nonexistent/folder/map.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/map.yaml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(TagMapFileStrict, WriterOutputRoundTripsAndEmptyMapLoads) {
  std::vector<rfid_tag_mapper::TagEstimate> tags(1);
  tags[0].epc = "0A0B";
  tags[0].position = Eigen::Vector3d(100.0, 2e-5, -2.0);
  tags[0].covariance << 0.04, 0.001, 0, 0.001, 0.09, 0, 0, 0, 0.25;
  tags[0].detections = 3;
  for (const auto& list : {tags, std::vector<rfid_tag_mapper::TagEstimate>{}}) {
    const std::string path = writeFile("roundtrip", rfid_tag_mapper::tagMapToYaml(list, "odom"));
    std::string frame;
    const auto got = loadTagMap(path, &frame);
    std::remove(path.c_str());
    EXPECT_EQ(frame, "odom");
    ASSERT_EQ(got.size(), list.size());
    if (!got.empty()) {
      EXPECT_EQ(got[0].epc, "0A0B");
      EXPECT_DOUBLE_EQ(got[0].position.y(), 2e-5);
      EXPECT_DOUBLE_EQ(got[0].covariance(1, 0), 0.001);
    }
  }
}
