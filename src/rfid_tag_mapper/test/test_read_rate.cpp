// The decorrelated update does not depend on how often the reader reports a tag: a recording with every
// read, the same recording thinned to one read per tag and antenna per round, and with every read
// duplicated give the same map (within 5 cm) and covariance (within 20 %). And moved tags are flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rfid_tag_mapper/SplitMix64.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapper.h"

#include "LobeFixture.h"

using namespace rfid_tag_mapper;
using rfid_sensor_model::InventoryRound;
using rfid_sensor_model::TagReadData;

namespace {

using namespace lobe_fixture;

// One read per tag and antenna per round (the first).
std::vector<InventoryRound> thinned(std::vector<InventoryRound> rounds) {
  for (auto& r : rounds) {
    std::vector<TagReadData> kept;
    for (const auto& d : r.reads) {
      bool seen = false;
      for (const auto& k : kept) seen = seen || (k.epc == d.epc && k.antenna == d.antenna);
      if (!seen) kept.push_back(d);
    }
    r.reads = kept;
  }
  return rounds;
}

std::vector<InventoryRound> duplicated(std::vector<InventoryRound> rounds) {
  for (auto& r : rounds) {
    std::vector<TagReadData> twice;
    for (const auto& d : r.reads) {
      twice.push_back(d);
      twice.push_back(d);
    }
    r.reads = twice;
  }
  return rounds;
}

TagMapperParams params(UpdateRule update, double spread_floor_cells, double resample_ess = 0.0) {
  TagMapperParams p;
  p.filter.rss_resample_ess = resample_ess;
  p.update = update;
  p.spread_floor_cells = spread_floor_cells;
  p.filter.dims = FilterDims::k2D;
  p.filter.particles = 4000;
  p.filter.fixed_height = 1.0;
  p.filter.init_range = 4.0;
  p.batch_rounds = 16;
  p.filter.compact_enabled = false;
  return p;
}

TagEstimate mapOne(const std::vector<InventoryRound>& rounds, const TagMapperParams& p, long long* reads = nullptr) {
  TagMapper mapper(p);
  mapper.setModel(lobeModel());
  for (const auto& r : rounds) mapper.processRound(r, poses());
  const auto est = mapper.estimates();
  EXPECT_EQ(est.size(), 1u);
  if (reads != nullptr) *reads = mapper.stats().detections_applied;
  return est.empty() ? TagEstimate{} : est[0];
}

void expectSameMap(const TagEstimate& a, const TagEstimate& b, const char* what) {
  EXPECT_LT((a.position - b.position).head<2>().norm(), 0.05) << what;
  for (int d = 0; d < 2; ++d) {
    EXPECT_GT(a.covariance(d, d), 0.0) << what;
    EXPECT_NEAR(b.covariance(d, d) / a.covariance(d, d), 1.0, 0.2) << what << " axis " << d;
  }
}

}  // namespace

// The static cloud (no resampling): the same initial particles, so one filter seed shows it.
TEST(ReadRate, DecorrelatedMapDoesNotDependOnHowOftenATagIsReported) {
  const std::vector<Tag> tag{{"E2001", Eigen::Vector3d(2.0, 1.5, 1.0)}};
  const auto all = everyRead(0.0, 16.0, tag, 7);
  for (double floor : {0.0, 1.0}) {  // the cloud's own covariance, and with the default spread floor
    const auto p = params(UpdateRule::kDecorrelated, floor);
    long long n_all = 0, n_thin = 0, n_dup = 0;
    const TagEstimate e_all = mapOne(all, p, &n_all);
    const TagEstimate e_thin = mapOne(thinned(all), p, &n_thin);
    const TagEstimate e_dup = mapOne(duplicated(all), p, &n_dup);
    EXPECT_GT(n_all, 2 * n_thin);  // about 3 reads per detection: the read rates do differ
    EXPECT_EQ(n_dup, 2 * n_all);
    expectSameMap(e_all, e_thin, "thinned");
    expectSameMap(e_all, e_dup, "duplicated");
    // And the map is right: the truth inside the 95 % ellipse (d^2 <= 5.99).
    const Eigen::Vector2d err = (e_all.position - tag[0].position).head<2>();
    EXPECT_LT(err.dot(e_all.covariance.topLeftCorner<2, 2>().inverse() * err), 5.99);
  }
}

// With resampling (the default) one seed's map is a random draw: systematic resampling is discontinuous in
// the weights, so reads that differ by a fraction of a dB copy other parents, and the clouds part as far as two
// seeds of one recording do (measured here: sd over seeds 6 cm of the estimate, 40 % of the covariance, about
// as in the static cloud over seeds). The read rate must not move the map beyond that: the mean estimate and
// covariance over 32 filter seeds agree within 5 cm and 20 % (measured: 2.2 cm, 5 %).
TEST(ReadRate, ResampledMapDoesNotDependOnHowOftenATagIsReportedOverSeeds) {
  const std::vector<Tag> tag{{"E2001", Eigen::Vector3d(2.0, 1.5, 1.0)}};
  const auto all = everyRead(0.0, 16.0, tag, 7);
  const auto thin = thinned(all), dup = duplicated(all);
  auto p = params(UpdateRule::kDecorrelated, 0.0, 0.5);
  TagEstimate m_all, m_thin, m_dup;
  long long resamplings = 0;
  constexpr int kSeeds = 32;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    p.seed = seed;
    for (auto [rounds, sum] : {std::make_pair(&all, &m_all), std::make_pair(&thin, &m_thin), std::make_pair(&dup, &m_dup)}) {
      TagMapper mapper(p);
      mapper.setModel(lobeModel());
      for (const auto& r : *rounds) mapper.processRound(r, poses());
      const auto est = mapper.estimates();
      ASSERT_EQ(est.size(), 1u);
      sum->position += est[0].position / kSeeds;
      sum->covariance += est[0].covariance / kSeeds;
      resamplings += mapper.stats().resamplings;
    }
  }
  EXPECT_GT(resamplings, 3 * kSeeds * 3);  // it does resample, several times per map
  expectSameMap(m_all, m_thin, "thinned");
  expectSameMap(m_all, m_dup, "duplicated");
  const Eigen::Vector2d err = (m_all.position - tag[0].position).head<2>();
  EXPECT_LT(err.dot(m_all.covariance.topLeftCorner<2, 2>().inverse() * err), 5.99);
}

TEST(ReadRate, PaperUpdateCountsEveryReadAsNewEvidence) {
  // The same recordings with the paper's update: duplicating every read squares the likelihood; the cloud
  // collapses onto a few particles, later reads contradict all of them and the tag is re-initialised, so the
  // duplicated recording's covariance is nowhere near the thinned one's (measured: 0.36 vs 0.005 m^2).
  const std::vector<Tag> tag{{"E2001", Eigen::Vector3d(2.0, 1.5, 1.0)}};
  const auto all = everyRead(0.0, 16.0, tag, 7);
  const auto p = params(UpdateRule::kPaper, 0.0);
  const TagEstimate e_thin = mapOne(thinned(all), p);
  const TagEstimate e_dup = mapOne(duplicated(all), p);
  const double tr_thin = e_thin.covariance.topLeftCorner<2, 2>().trace();
  const double tr_dup = e_dup.covariance.topLeftCorner<2, 2>().trace();
  const double ratio = tr_dup / tr_thin;
  EXPECT_TRUE(ratio < 0.8 || ratio > 1.25) << ratio;
  // The paper's filter is static even when resample_ess asks for resampling.
  TagMapper mapper(params(UpdateRule::kPaper, 0.0, 0.5));
  mapper.setModel(lobeModel());
  for (const auto& r : all) mapper.processRound(r, poses());
  EXPECT_EQ(mapper.estimates().size(), 1u);
  EXPECT_EQ(mapper.stats().resamplings, 0);
  TagMapper decorrelated(params(UpdateRule::kDecorrelated, 0.0, 0.5));
  decorrelated.setModel(lobeModel());
  for (const auto& r : all) decorrelated.processRound(r, poses());
  EXPECT_EQ(decorrelated.estimates().size(), 1u);
  EXPECT_GT(decorrelated.stats().resamplings, 0);
}

TEST(MovedTag, FlaggedAndRemappedWhereItIsReadNow) {
  // T1 stays at x = 2; T2 is at x = 2 for the first pass (robot x -2 .. 6) and at x = 11 afterwards (robot
  // x 6 .. 14): the second pass reads it where its estimate says it cannot be read.
  const Tag t1{"E2001", Eigen::Vector3d(2.0, 1.5, 1.0)};
  auto rounds = everyRead(0.0, 16.0, {t1, {"E2002", Eigen::Vector3d(2.5, 1.5, 1.0)}}, 3);
  const auto later = everyRead(16.0, 32.0, {t1, {"E2002", Eigen::Vector3d(11.0, 1.5, 1.0)}}, 4);
  rounds.insert(rounds.end(), later.begin(), later.end());
  auto p = params(UpdateRule::kDecorrelated, 1.0, TagFilterParams().rss_resample_ess);  // the default filter
  TagMapper mapper(p);
  mapper.setModel(lobeModel());
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    mapper.processRound(rounds[i], poses());
    if (rounds[i].stamp < 16.0) {
      EXPECT_TRUE(mapper.movedTags().empty()) << rounds[i].stamp;
    }
  }
  const auto est = mapper.estimates();
  ASSERT_EQ(est.size(), 2u);
  EXPECT_EQ(est[0].moves, 0);  // T1
  EXPECT_EQ(est[1].moves, 1);  // T2
  EXPECT_EQ(mapper.stats().moves, 1);
  ASSERT_EQ(mapper.movedTags().size(), 1u);
  EXPECT_EQ(*mapper.movedTags().begin(), "E2002");
  // Both where they are now: the truth inside the ellipse, and T2 far from its old place.
  const auto d2 = [](const TagEstimate& e, const Eigen::Vector3d& truth) {
    const Eigen::Vector2d err = (e.position - truth).head<2>();
    return err.dot(e.covariance.topLeftCorner<2, 2>().inverse() * err);
  };
  // The 99 % ellipse (d^2 <= 9.21): one tag is one draw, and the resampled cloud puts T2's truth at d^2 6.2.
  EXPECT_LT(d2(est[0], t1.position), 9.21);
  EXPECT_LT(d2(est[1], Eigen::Vector3d(11.0, 1.5, 1.0)), 9.21);
  EXPECT_LT((est[1].position - Eigen::Vector3d(11.0, 1.5, 1.0)).head<2>().norm(), 1.0);
  // The flag survives a save and a load.
  const std::string file = ::testing::TempDir() + "/moved_map.yaml";
  saveTagMap(file, est);
  const auto loaded = loadTagMap(file);
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[0].moves, 0);
  EXPECT_EQ(loaded[1].moves, 1);
  TagMapper restored(p);
  restored.setModel(lobeModel());  // the same spread floor: loading does not add it a second time
  restored.load(loaded);
  EXPECT_EQ(restored.movedTags().size(), 1u);
  const auto again = restored.estimates();
  ASSERT_EQ(again.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_LT((again[i].covariance - est[i].covariance).norm(), 1e-9) << i;
}

TEST(MovedTag, OffKeepsTheOldTagUnflagged) {
  const auto rounds = everyRead(0.0, 16.0, {{"E2002", Eigen::Vector3d(2.5, 1.5, 1.0)}}, 3);
  auto p = params(UpdateRule::kDecorrelated, 1.0);
  p.filter.moved_after = 0;
  TagMapper mapper(p);
  mapper.setModel(lobeModel());
  for (const auto& r : rounds) mapper.processRound(r, poses());
  const auto later = everyRead(16.0, 32.0, {{"E2002", Eigen::Vector3d(11.0, 1.5, 1.0)}}, 4);
  for (const auto& r : later) mapper.processRound(r, poses());
  EXPECT_EQ(mapper.stats().moves, 0);
  EXPECT_TRUE(mapper.movedTags().empty());
}
