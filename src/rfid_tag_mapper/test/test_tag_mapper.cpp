#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "TestModels.h"
#include "rfid_tag_mapper/EpcHash.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapper.h"

using namespace rfid_tag_mapper;
using rfid_sensor_model::InventoryRound;
using rfid_sensor_model::TagReadData;

namespace {

// Bottom antenna at z = 0.5, top antenna at z = 1.5, both at (x0, 0) looking along +x.
TagMapper::PoseLookup stereoPoses(double x0 = 0.0) {
  return [x0](const std::string& frame, double) -> std::optional<Eigen::Isometry3d> {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (frame == "bottom") t.translation() = Eigen::Vector3d(x0, 0, 0.5);
    else if (frame == "top") t.translation() = Eigen::Vector3d(x0, 0, 1.5);
    else return std::nullopt;
    return t;
  };
}

TagReadData read(const std::string& epc, const std::string& antenna, double rssi = -60.0) {
  TagReadData r;
  r.epc = epc;
  r.antenna = antenna;
  r.rssi = rssi;
  return r;
}

InventoryRound round(double stamp, std::vector<TagReadData> reads) {
  InventoryRound r;
  r.stamp = stamp;
  r.antennas = {"bottom", "top"};
  r.reads = std::move(reads);
  return r;
}

TagMapperParams smallParams() {
  TagMapperParams p;
  p.filter.particles = 3000;
  p.filter.init_range = 3.0;
  p.kld.enabled = false;
  p.batch_rounds = 1;
  p.filter.compact_enabled = false;  // particles throughout (CompactGaussians turns it on)
  p.update = UpdateRule::kPaper;  // these tests check the paper's update by hand
  return p;
}

}  // namespace

TEST(TagMapper, NegativeInformationOnlyWhenAnotherAntennaDetected) {
  const auto model = test::heightModel();
  TagMapper mapper(smallParams());
  mapper.setModel(model);
  const auto poses = stereoPoses();
  mapper.processRound(round(1.0, {read("A1", "bottom")}), poses);
  EXPECT_EQ(mapper.stats().detections_applied, 1);
  EXPECT_EQ(mapper.stats().misses_applied, 1);  // top did not see A1
  // Each weight is p(d | delta_bottom) (1 - p(d | delta_top)), by hand from the model's cells.
  const TagFilter* f = mapper.filter("A1");
  ASSERT_NE(f, nullptr);
  const auto w = f->weights();
  std::vector<double> expected(f->size());
  double sum = 0;
  for (int i = 0; i < f->size(); ++i) {
    const Eigen::Vector3d p = f->position(i);
    const double pb = model->detectionProbability(model->cellIndex(p - Eigen::Vector3d(0, 0, 0.5)));
    const double pt = model->detectionProbability(model->cellIndex(p - Eigen::Vector3d(0, 0, 1.5)));
    expected[i] = pb * (1.0 - pt);
    sum += expected[i];
  }
  for (int i = 0; i < f->size(); ++i) ASSERT_NEAR(w[i], expected[i] / sum, 1e-5) << i;

  // A round in which no antenna sees A1 leaves it untouched: non-detections alone are not applied.
  mapper.processRound(round(2.0, {read("B2", "top")}), poses);
  EXPECT_EQ(mapper.stats().misses_applied, 2);  // only B2's miss at the bottom antenna
  const auto w2 = mapper.filter("A1")->weights();
  for (int i = 0; i < f->size(); ++i) ASSERT_EQ(w2[i], w[i]);
  // Both antennas see it: no miss.
  mapper.processRound(round(3.0, {read("A1", "bottom"), read("A1", "top")}), poses);
  EXPECT_EQ(mapper.stats().misses_applied, 2);
  EXPECT_EQ(mapper.stats().detections_applied, 4);
}

TEST(TagMapper, NegativeInformationCanBeSwitchedOff) {
  TagMapperParams p = smallParams();
  p.negative_information = false;
  TagMapper mapper(p);
  mapper.setModel(test::heightModel());
  mapper.processRound(round(1.0, {read("A1", "bottom")}), stereoPoses());
  EXPECT_EQ(mapper.stats().misses_applied, 0);
}

TEST(TagMapper, MinUpdateDistanceSkipsReadsFromNearlyTheSamePlace) {
  TagMapperParams p = smallParams();
  p.min_update_distance = 0.3;
  TagMapper mapper(p);
  mapper.setModel(test::heightModel());
  // Round 1 at x = 0: A1 detected by bottom (applied) + top's miss (applied).
  mapper.processRound(round(1.0, {read("A1", "bottom")}), stereoPoses(0.0));
  const auto w1 = mapper.filter("A1")->weights();
  // Round 2 at x = 0.2 (moved 0.2 <= 0.3 m): the detection is skipped, and with it the round's miss
  // (non-detections only come with an applied detection of the round, Sect. VI): weights unchanged.
  mapper.processRound(round(2.0, {read("A1", "bottom")}), stereoPoses(0.2));
  EXPECT_EQ(mapper.stats().detections_applied, 1);
  EXPECT_EQ(mapper.stats().misses_applied, 1);
  EXPECT_EQ(mapper.stats().detections_too_close, 1);
  EXPECT_EQ(mapper.stats().misses_too_close, 0);
  const auto w2 = mapper.filter("A1")->weights();
  for (std::size_t i = 0; i < w1.size(); ++i) ASSERT_EQ(w2[i], w1[i]);
  // Round 3 at x = 0.35: 0.35 m from the last applied update (x = 0, not x = 0.2): both applied again.
  mapper.processRound(round(3.0, {read("A1", "bottom")}), stereoPoses(0.35));
  EXPECT_EQ(mapper.stats().detections_applied, 2);
  EXPECT_EQ(mapper.stats().misses_applied, 2);
  // Round 4 at x = 0.7: bottom's detection is 0.35 m from its last update (applied); top's miss was applied
  // last at x = 0.35 as well, so it is applied too. Round 5 at x = 0.9: bottom detects (0.2 m: skipped).
  mapper.processRound(round(4.0, {read("A1", "bottom")}), stereoPoses(0.7));
  EXPECT_EQ(mapper.stats().detections_applied, 3);
  EXPECT_EQ(mapper.stats().misses_applied, 3);
  mapper.processRound(round(5.0, {read("A1", "bottom")}), stereoPoses(0.9));
  EXPECT_EQ(mapper.stats().detections_applied, 3);
  EXPECT_EQ(mapper.stats().detections_too_close, 2);
  // Per antenna: at x = 0.95 top's first detection of A1 is 0.25 m from top's last update of A1 (its miss at
  // x = 0.7): skipped, and so is the round. At x = 1.1 top (0.4 m) and bottom's miss (0.4 m) are applied.
  mapper.processRound(round(6.0, {read("A1", "top")}), stereoPoses(0.95));
  EXPECT_EQ(mapper.stats().detections_applied, 3);
  EXPECT_EQ(mapper.stats().detections_too_close, 3);
  mapper.processRound(round(7.0, {read("A1", "top")}), stereoPoses(1.1));
  EXPECT_EQ(mapper.stats().detections_applied, 4);
  EXPECT_EQ(mapper.stats().misses_applied, 4);
  // Another tag keeps its own distances: B1 at x = 1.1 is new, so its detection and miss are applied.
  mapper.processRound(round(8.0, {read("B1", "top")}), stereoPoses(1.1));
  EXPECT_EQ(mapper.stats().detections_applied, 5);
  EXPECT_EQ(mapper.stats().misses_applied, 5);
  // Resetting a tag forgets its last update positions.
  EXPECT_TRUE(mapper.resetTag("A1"));
  mapper.processRound(round(9.0, {read("A1", "bottom")}), stereoPoses(1.1));
  EXPECT_EQ(mapper.stats().detections_applied, 6);
  EXPECT_EQ(mapper.stats().misses_applied, 6);
}

TEST(TagMapper, StereoPairLocalisesHeightAndXY) {
  // Simulated reads from the heightModel itself: a tag at (1.5, 0.5, 1.2) (cell z of bottom: [0, 1) -> 0.8,
  // of top: [-1, 0) -> 0.4), seen while the robot passes by.
  const auto model = test::heightModel();
  TagMapperParams p = smallParams();
  p.filter.particles = 20000;
  p.filter.init_range = 4.5;  // the first detection is 3.5 m from the tag
  TagMapper mapper(p);
  mapper.setModel(model);
  SplitMix64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d tag(1.5, 0.5, 1.2);
  for (int k = 0; k < 400; ++k) {
    const double x0 = -2.0 + 0.01 * k;
    const auto poses = stereoPoses(x0);
    std::vector<TagReadData> reads;
    for (const char* a : {"bottom", "top"}) {
      const Eigen::Vector3d delta = poses(a, 0)->inverse() * tag;
      if (u(rng) < model->detectionProbability(model->cellIndex(delta))) reads.push_back(read("T", a));
    }
    mapper.processRound(round(k, reads), poses);
  }
  const auto est = mapper.estimates();
  ASSERT_EQ(est.size(), 1u);
  // x: detections end when the robot passes x = 1.5, the tag is in [1.5, 2): mean 1.75. y is not
  // observable in this model (uniform over [-2, 2)). z: every height in [0.5, 1.5) puts the tag in the bottom
  // antenna's 0.8 cell and the top antenna's 0.4 cell, as the truth does; outside, one of them changes.
  // So the posterior is uniform over [0.5, 1.5): mean 1.0, variance 1/12.
  EXPECT_NEAR(est[0].position.x(), 1.75, 0.15);
  EXPECT_NEAR(est[0].position.z(), 1.0, 0.1);
  EXPECT_NEAR(est[0].covariance(2, 2), 1.0 / 12.0, 0.02);
}

TEST(TagMapper, ShardsSplitTheTagsWithoutOverlap) {
  std::set<std::string> all, seen;
  std::vector<TagReadData> reads;
  for (int i = 0; i < 40; ++i) {
    const std::string epc = "E2000000" + std::to_string(1000 + i);
    all.insert(epc);
    reads.push_back(read(epc, "bottom"));
  }
  for (int shard = 0; shard < 3; ++shard) {
    TagMapperParams p = smallParams();
    p.filter.particles = 100;
    p.shard_count = 3;
    p.shard_index = shard;
    TagMapper mapper(p);
    mapper.setModel(test::heightModel());
    mapper.processRound(round(1.0, reads), stereoPoses());
    for (const auto& e : mapper.epcs()) {
      EXPECT_TRUE(seen.insert(e).second) << e << " in two shards";
      EXPECT_EQ(epcHash(e) % 3, static_cast<unsigned>(shard));
    }
    EXPECT_GT(mapper.tagCount(), 5u);
  }
  EXPECT_EQ(seen, all);
}

TEST(TagMapper, ResultsDoNotDependOnThreads) {
  std::vector<TagEstimate> results[2];
  for (int t = 0; t < 2; ++t) {
    TagMapperParams p = smallParams();
    p.threads = t + 1;
    p.batch_rounds = 7;
    p.kld.enabled = true;
    p.kld.k_min = 200;
    p.seed = 42;
    TagMapper mapper(p);
    mapper.setModel(test::heightModel());
    for (int k = 0; k < 60; ++k) {
      std::vector<TagReadData> reads;
      for (int i = 0; i < 6; ++i) {
        if ((k + i) % 3 != 0) reads.push_back(read("T" + std::to_string(i), (k + i) % 2 ? "top" : "bottom"));
      }
      mapper.processRound(round(k, reads), stereoPoses(-1.0 + 0.03 * k));
    }
    results[t] = mapper.estimates();
  }
  ASSERT_EQ(results[0].size(), 6u);
  ASSERT_EQ(results[1].size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(results[0][i].epc, results[1][i].epc);
    EXPECT_EQ(results[0][i].position, results[1][i].position);
    EXPECT_EQ(results[0][i].particles, results[1][i].particles);
  }
}

TEST(TagMapper, BadInputIsCountedAndNeverCreatesTags) {
  TagMapper mapper(smallParams());
  mapper.setAntennaModel("bottom", test::heightModel());
  const auto poses = [](const std::string& frame, double stamp) -> std::optional<Eigen::Isometry3d> {
    if (frame != "bottom" || stamp > 100.0) return std::nullopt;
    return Eigen::Isometry3d::Identity();
  };
  auto s = mapper.processRound(round(5.0, {read("A", "left"), read("B", "bottom", 20.0),
                                           read("C", "bottom", -INFINITY), read("D", "bottom", NAN)}),
                               poses);
  EXPECT_EQ(s.unknown_antenna, 1);
  EXPECT_EQ(s.bad_rss, 2);
  EXPECT_EQ(s.nan_rss, 1);
  s = mapper.processRound(round(200.0, {read("E", "bottom")}), poses);
  EXPECT_EQ(s.no_pose, 1);
  s = mapper.processRound(round(3.0, {}), poses);
  EXPECT_TRUE(s.time_jump_back);
  EXPECT_EQ(mapper.stats().time_jumps_back, 1);
  EXPECT_EQ(mapper.epcs(), std::vector<std::string>{"D"});  // NaN RSS: a detection without RSS
}

TEST(TagMapper, ConvergedTagsBecomeCompact) {
  TagMapperParams p = smallParams();
  p.filter.compact_enabled = true;
  p.filter.particles = 20000;
  p.filter.converge_std = 0.2;
  p.filter.converge_min_detections = 10;
  p.negative_information = false;
  TagMapper mapper(p);
  mapper.setModel(test::spotModel());
  for (int k = 0; k < 40; ++k) mapper.processRound(round(k, {read("A", "bottom"), read("A", "top")}), stereoPoses());
  const auto est = mapper.estimates();
  ASSERT_EQ(est.size(), 1u);
  EXPECT_TRUE(est[0].converged);
  EXPECT_EQ(est[0].particles, 0);
  EXPECT_EQ(est[0].detections, 80);
  // Bottom (z 0.5) sees the column at map z in [-0.5, 1.0), top (z 1.5) at [0.5, 2.0): both only in
  // [0.5, 1.0); x in [1, 1.5), y in [0, 0.5).
  EXPECT_NEAR(est[0].position.x(), 1.25, 0.1);
  EXPECT_NEAR(est[0].position.y(), 0.25, 0.1);
  EXPECT_NEAR(est[0].position.z(), 0.75, 0.1);
  EXPECT_LT(mapper.particleMemoryBytes(), 1000u);
}

TEST(TagMapFile, RoundTripKeepsEveryField) {
  std::vector<TagEstimate> tags(2);
  tags[0].epc = "E200001";
  tags[0].position = Eigen::Vector3d(1.25, -3.5, 0.123456789);
  tags[0].covariance << 0.04, 0.001, 0, 0.001, 0.09, 0, 0, 0, 0.25;
  tags[0].detections = 17;
  tags[1].epc = "0A0B";
  tags[1].position = Eigen::Vector3d(100.0, 2e-5, 2.0);
  tags[1].detections = 3;
  const std::string path = ::testing::TempDir() + "/tag_map_roundtrip.yaml";
  saveTagMap(path, tags);
  std::string frame;
  const auto loaded = loadTagMap(path, &frame);
  EXPECT_EQ(frame, "map");
  ASSERT_EQ(loaded.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(loaded[i].epc, tags[i].epc);
    EXPECT_TRUE(loaded[i].position.isApprox(tags[i].position, 1e-9));
    EXPECT_LT((loaded[i].covariance - tags[i].covariance).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(loaded[i].detections, tags[i].detections);
  }
  // The mapper restores them as compact Gaussians.
  TagMapper mapper(smallParams());
  EXPECT_EQ(mapper.load(loaded), 2);
  const auto est = mapper.estimates();
  EXPECT_EQ(est[1].epc, "E200001");
  EXPECT_TRUE(est[1].converged);
  EXPECT_EQ(est[1].detections, 17);
  std::remove(path.c_str());
}

TEST(TagMapFile, RejectsMalformedFilesWithTheReason) {
  const std::string path = ::testing::TempDir() + "/tag_map_bad.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("frame: map\ntags:\n  - {epc: A, position: [1, 2]}\n", f);
  std::fclose(f);
  try {
    loadTagMap(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("tags[0]: 'position' must have 3 numbers, has 2"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(loadTagMap(path), std::runtime_error);  // missing file
}
