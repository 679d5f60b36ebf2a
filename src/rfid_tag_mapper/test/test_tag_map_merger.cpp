// Shards and their merge: N mappers that each keep their share of the tags give, merged, the single
// mapper's map tag for tag (bitwise: the same updates in the same order); the merger's conflict rule, the
// site summary, the CSV export, the look-ups and the map file's seen times, by hand.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "rfid_tag_mapper/SiteZones.h"
#include "rfid_tag_mapper/TagMapExport.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapMerger.h"
#include "rfid_tag_mapper/TagMapper.h"

#include "LobeFixture.h"

using namespace rfid_tag_mapper;
using rfid_sensor_model::InventoryRound;

namespace {

TagMapperParams shardParams(int count, int index) {
  TagMapperParams p;  // the default (decorrelated) update: its weights depend on the antennas' tracks
  p.filter.dims = FilterDims::k2D;
  p.filter.particles = 2000;
  p.filter.fixed_height = 1.0;
  p.filter.init_range = 4.0;
  p.batch_rounds = 16;
  p.seed = 7;
  p.shard_count = count;
  p.shard_index = index;
  return p;
}

std::vector<TagEstimate> mapWith(const std::vector<InventoryRound>& rounds, const TagMapperParams& p) {
  TagMapper mapper(p);
  mapper.setModel(lobe_fixture::lobeModel());
  const auto poses = lobe_fixture::poses();
  for (const auto& r : rounds) mapper.processRound(r, poses);
  return mapper.estimates();
}

std::vector<lobe_fixture::Tag> lineOfTags(int n) {
  std::vector<lobe_fixture::Tag> tags;
  for (int i = 0; i < n; ++i) {
    char epc[32];
    std::snprintf(epc, sizeof epc, "E2000000000000%02X", i + 1);
    tags.push_back({epc, Eigen::Vector3d(0.6 * i, 1.5 + 0.1 * (i % 3), 1.0)});
  }
  return tags;
}

void expectSameTag(const TagEstimate& a, const TagEstimate& b) {
  EXPECT_EQ(a.epc, b.epc);
  EXPECT_EQ(a.position, b.position) << a.epc;
  EXPECT_EQ(a.covariance, b.covariance) << a.epc;
  EXPECT_EQ(a.detections, b.detections) << a.epc;
  EXPECT_EQ(a.particles, b.particles) << a.epc;
  EXPECT_EQ(a.first_seen, b.first_seen) << a.epc;
  EXPECT_EQ(a.last_seen, b.last_seen) << a.epc;
}

TEST(ShardUnion, EqualsTheSingleMapperTagForTag) {
  // 12 tags over 7 m passed at 0.5 m/s by both antennas (20 rounds/s): 440 rounds.
  const auto rounds = lobe_fixture::everyRead(0.0, 22.0, lineOfTags(12), 5);
  const auto single = mapWith(rounds, shardParams(1, 0));
  ASSERT_EQ(single.size(), 12u);
  for (const int n : {2, 3}) {
    TagMapMerger merger(n);
    for (int i = 0; i < n; ++i) {
      auto shard = mapWith(rounds, shardParams(n, i));
      EXPECT_GT(shard.size(), 0u) << "shard " << i << " of " << n;
      EXPECT_LT(shard.size(), single.size()) << "shard " << i << " of " << n;
      merger.setShardMap(i, std::move(shard), 22.0);
    }
    const auto& merged = merger.merged();
    ASSERT_EQ(merged.size(), single.size()) << n << " shards";
    EXPECT_EQ(merger.duplicateEpcs(), 0u);
    for (std::size_t k = 0; k < single.size(); ++k) expectSameTag(merged[k], single[k]);
  }
}

TEST(ShardUnion, DormantTagsToo) {
  // The same pass with dormancy after 4 s: the first tags (passed in the first seconds) are thinned while the
  // robot maps the later ones; shards and worker threads check at other work items, yet thin each tag at
  // the same point of its own history, so the union is still the single map, bit for bit.
  const auto rounds = lobe_fixture::everyRead(0.0, 22.0, lineOfTags(12), 5);
  TagMapperParams p = shardParams(1, 0);
  p.filter.dormant_after = 4.0;
  p.filter.dormant_particles = 64;
  TagMapper mapper(p);
  mapper.setModel(lobe_fixture::lobeModel());
  const auto poses = lobe_fixture::poses();
  for (const auto& r : rounds) mapper.processRound(r, poses);
  const auto single = mapper.estimates();
  ASSERT_EQ(single.size(), 12u);
  EXPECT_GT(mapper.stats().dormant_thinned, 0);
  int thinned_now = 0;
  for (const auto& e : single) thinned_now += e.particles == 64;
  EXPECT_GT(thinned_now, 0);
  for (const int n : {2, 3}) {
    TagMapMerger merger(n);
    for (int i = 0; i < n; ++i) {
      TagMapperParams q = p;
      q.shard_count = n;
      q.shard_index = i;
      q.threads = 2;
      q.batch_rounds = 7;
      merger.setShardMap(i, mapWith(rounds, q), 22.0);
    }
    ASSERT_EQ(merger.merged().size(), single.size()) << n << " shards";
    for (std::size_t k = 0; k < single.size(); ++k) expectSameTag(merger.merged()[k], single[k]);
  }
}

TEST(ShardUnion, SeenTimesAreTheFirstAndLastDetection) {
  // One tag at x = 2, passed by the antennas at 0.5 m/s: first_seen / last_seen are the stamps of the
  // first and the last round that read it (the reads carry no stamps of their own).
  const auto rounds = lobe_fixture::everyRead(0.0, 22.0, {{"E200000000000001", Eigen::Vector3d(2.0, 1.5, 1.0)}}, 3);
  double first = 1e9, last = -1.0;
  for (const auto& r : rounds) {
    if (!r.reads.empty()) {
      first = std::min(first, r.stamp);
      last = std::max(last, r.stamp);
    }
  }
  const auto map = mapWith(rounds, shardParams(1, 0));
  ASSERT_EQ(map.size(), 1u);
  EXPECT_DOUBLE_EQ(map[0].first_seen, first);
  EXPECT_DOUBLE_EQ(map[0].last_seen, last);
  EXPECT_GT(last - first, 1.0);  // a pass, not one round
}

TagEstimate tag(const std::string& epc, double x, double y, double last_seen, long long detections = 10) {
  TagEstimate t;
  t.epc = epc;
  t.position = Eigen::Vector3d(x, y, 1.0);
  t.covariance = Eigen::Vector3d(0.09, 0.04, 0.01).asDiagonal();
  t.detections = detections;
  t.first_seen = last_seen < 0.0 ? TagEstimate::kNotSeen : 1.0;
  t.last_seen = last_seen;
  return t;
}

TEST(TagMapMerger, AnEpcInTwoShardsKeepsTheLaterReport) {
  TagMapMerger merger(2);
  EXPECT_FALSE(merger.hasShard(1));
  merger.setShardMap(0, {tag("B", 1, 1, 50.0), tag("A", 0, 0, 10.0)}, 50.0);
  merger.setShardMap(1, {tag("B", 2, 2, 80.0, 3), tag("C", 3, 3, 20.0)}, 80.0);
  const auto& m = merger.merged();
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].epc, "A");
  EXPECT_EQ(m[1].epc, "B");
  EXPECT_EQ(m[1].position.x(), 2.0);  // last seen at 80 s beats 50 s (despite fewer detections)
  EXPECT_EQ(m[2].epc, "C");
  EXPECT_EQ(merger.duplicateEpcs(), 1u);
  EXPECT_EQ(merger.newestStamp(), 80.0);
  EXPECT_THROW(merger.setShardMap(2, {}, 0.0), std::out_of_range);
  EXPECT_THROW(TagMapMerger(0), std::invalid_argument);
}

TEST(TagMapMerger, SummaryCountsZonesAndTagsNotSeenRecently) {
  // Aisle 1: x in [0, 10], y in [0, 2]; aisle 2: y in [2, 4] (a tag on y = 2 is in the first listed).
  const SiteZones zones({{"aisle_1", Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 2, 3)},
                         {"aisle_2", Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(10, 4, 3)}});
  TagMapMerger merger(1);
  auto moved = tag("E4", 5, 3, 95.0);
  moved.moves = 1;
  moved.converged = true;
  merger.setShardMap(0, {tag("E1", 1, 1, 100.0), tag("E2", 2, 2, 30.0), tag("E3", 3, 3, -1.0), moved,
                         tag("E5", 20, 1, 10.0)}, 100.0);
  const SiteSummary s = merger.summarize(zones, 100.0, 60.0);
  EXPECT_EQ(s.tags, 5u);
  EXPECT_EQ(s.converged, 1u);
  EXPECT_EQ(s.moved, 1u);
  EXPECT_EQ(s.not_seen_recently, 2u);  // E2 (70 s ago) and E5 (90 s); E1 0 s, E4 5 s
  EXPECT_EQ(s.not_seen_recently_epcs, (std::vector<std::string>{"E2", "E5"}));
  EXPECT_EQ(s.last_seen_unknown, 1u);  // E3
  ASSERT_EQ(s.per_zone.size(), 2u);
  EXPECT_EQ(s.per_zone[0], std::make_pair(std::string("aisle_1"), std::size_t{2}));  // E1, E2 (y = 2)
  EXPECT_EQ(s.per_zone[1], std::make_pair(std::string("aisle_2"), std::size_t{2}));  // E3, E4
  EXPECT_EQ(s.outside_zones, 1u);                                                    // E5 at x = 20
  EXPECT_EQ(s.shards_reporting, 1u);
}

TEST(SiteZones, RefusesBadZonesNamingThem) {
  EXPECT_THROW(SiteZones({{"a", Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1)}}), std::invalid_argument);
  EXPECT_THROW(SiteZones({{"a", Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()},
                          {"a", Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}}),
               std::invalid_argument);
  const std::string path = "/tmp/test_site_zones_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "zones:\n  - {name: aisle_01, min: [0, 0, 0], max: [10, 2, 3]}\n"
                         "  - {name: aisle_02, min: [0, 2, 0], max: [10, 4]}\n";
  try {
    SiteZones::load(path);
    ADD_FAILURE() << "a zone with 2 numbers in max was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("zones[1]: 'max' must have 3 numbers"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "zones:\n  - {name: aisle_01, min: [0, 0, 0], max: [10, 2, 3]}\n";
  const SiteZones ok = SiteZones::load(path);
  ASSERT_EQ(ok.zones().size(), 1u);
  EXPECT_EQ(ok.zoneOf(Eigen::Vector3d(10, 2, 3)), 0);
  EXPECT_EQ(ok.zoneOf(Eigen::Vector3d(10.01, 2, 3)), -1);
  std::remove(path.c_str());
}

TEST(TagMapExport, CsvLinesByHand) {
  auto t = tag("E200AB", 1.5, -2.25, 12.5);
  t.covariance(0, 1) = t.covariance(1, 0) = 0.0;
  auto unknown = tag("E200AC", 0, 0, -1.0, 4);
  // x/y block diag(0.09, 0.04): sd_xy = sqrt(0.09) = 0.3; sd_z = sqrt(0.01) = 0.1.
  EXPECT_EQ(tagMapToCsv({t, unknown}),
            "epc,x,y,z,sd_xy,sd_z,detections,first_seen,last_seen\n"
            "E200AB,1.5000,-2.2500,1.0000,0.3000,0.1000,10,1.000,12.500\n"
            "E200AC,0.0000,0.0000,1.0000,0.3000,0.1000,4,,\n");
  // A correlated block [[0.05, 0.03], [0.03, 0.05]]: eigenvalues 0.08 and 0.02, sd_xy = sqrt(0.08).
  Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
  c.topLeftCorner<2, 2>() << 0.05, 0.03, 0.03, 0.05;
  EXPECT_NEAR(horizontalSd(c), std::sqrt(0.08), 1e-12);
}

TEST(TagMapExport, FindByEpcAndBox) {
  const std::vector<TagEstimate> tags = {tag("E2AA", 0, 0, 1), tag("E2AB", 1, 1, 1), tag("E2AC", 2, 2, 1)};
  ASSERT_NE(findTag(tags, "e2ab"), nullptr);  // EPCs compare upper-cased
  EXPECT_EQ(findTag(tags, "e2ab")->position.x(), 1.0);
  EXPECT_EQ(findTag(tags, "E2AD"), nullptr);
  EXPECT_EQ(findTag(tags, "not hex"), nullptr);
  const auto box = tagsInBox(tags, Eigen::Vector3d(0.5, 0.5, 0), Eigen::Vector3d(2, 2, 2));
  ASSERT_EQ(box.size(), 2u);  // E2AB inside, E2AC on the boundary (inclusive)
  EXPECT_EQ(box[0].epc, "E2AB");
  EXPECT_EQ(box[1].epc, "E2AC");
}

TEST(TagMapFile, SeenTimesRoundTripAndOldFilesLoad) {
  const std::string path = "/tmp/test_seen_times_" + std::to_string(getpid()) + ".yaml";
  saveTagMap(path, {tag("E2AA", 0, 0, 12.5), tag("E2AB", 1, 1, -1.0)});
  const auto back = loadTagMap(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].first_seen, 1.0);
  EXPECT_EQ(back[0].last_seen, 12.5);
  EXPECT_EQ(back[1].first_seen, TagEstimate::kNotSeen);  // not written, read back as unknown
  EXPECT_EQ(back[1].last_seen, TagEstimate::kNotSeen);
  std::ofstream(path) << "frame: map\ntags: [{epc: \"E2AA\", position: [0, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, 1], "
                         "detections: 3, first_seen: 5, last_seen: 4}]\n";
  EXPECT_THROW(loadTagMap(path), std::runtime_error);  // last before first
  std::remove(path.c_str());
}

}  // namespace
