// Statistical checks of the UHF reader model against its configuration and hand-computed link budgets.
#include "rfid_sim_reader/PatchAntennaPattern.h"
#include "rfid_sim_reader/ShadowingField.h"
#include "rfid_sim_reader/UhfReader.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {

// Free-standing tags (no surface), vertical dipoles, no mounting loss: only the modelled physics remains.
World worldWithTags(const std::vector<Eigen::Vector3d>& positions) {
  World w;
  w.name = "test";
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Tag t;
    t.epc = "A" + std::to_string(1000 + i);
    t.position = positions[i];
    t.axis = Eigen::Vector3d::UnitZ();
    t.mounting_loss_db = 0.0;
    w.index_of_epc[t.epc] = i;
    w.tags.push_back(t);
  }
  return w;
}

// Antenna at the origin looking along +x.
Eigen::Isometry3d antennaAtOrigin() { return Eigen::Isometry3d::Identity(); }

// Fraction of rounds (over many environments, i.e. shadowing fields) in which tag 0 was read.
double detectionRate(const UhfReaderParams& p, const Eigen::Vector3d& tag, int environments, int rounds) {
  const World w = worldWithTags({tag});
  int hits = 0;
  for (int e = 0; e < environments; ++e) {
    UhfReader reader(p, w, 1000 + e, 7 + e);
    for (int r = 0; r < rounds; ++r) {
      const SimInventory inv = reader.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); });
      for (const auto& read : inv.reads) hits += read.ghost ? 0 : 1;
    }
  }
  return static_cast<double>(hits) / (environments * rounds);
}

UhfReaderParams noGhosts(UhfReaderParams p) {
  p.ghost_rate = 0.0;
  return p;
}

// The direct path alone (no diffuse multipath): what the hand computations below are about.
UhfReaderParams directOnly(UhfReaderParams p) {
  p.diffuse_gain_db = -200.0;
  return p;
}

}  // namespace

TEST(PatchAntennaPattern, BeamwidthAndBackLobe) {
  const PatchAntennaPattern pattern(70.0 * M_PI / 180.0, 70.0 * M_PI / 180.0, 20.0);
  EXPECT_NEAR(pattern.relativeGainDb({1, 0, 0}), 0.0, 1e-12);
  const double a = 35.0 * M_PI / 180.0;  // half the beamwidth: -3 dB
  EXPECT_NEAR(pattern.relativeGainDb({std::cos(a), std::sin(a), 0}), -3.0, 1e-9);
  EXPECT_NEAR(pattern.relativeGainDb({std::cos(a), 0, std::sin(a)}), -3.0, 1e-9);
  EXPECT_NEAR(pattern.relativeGainDb({-1, 0, 0}), -20.0, 1e-12);
}

TEST(UhfReader, LinkBudgetMatchesHandComputation) {
  // 2 m on boresight, 865.7 MHz: FSPL = 20 log10(4 pi 2 f / c) = 37.216 dB.
  // Tag power = 30 - 1 (cable) + 6 (antenna) + 2.15 (dipole) - 3 (polarization) - 37.216 = -3.066 dBm.
  // Reply = tag power + one-way path gain (6 + 2.15 - 3 - 37.216) - 10 (backscatter) - 1 (cable) = -46.13 dBm.
  const World w = worldWithTags({{2, 0, 0}});
  UhfReader reader(directOnly(uhfReaderPreset("impinj_speedway_r1000")), w, 1, 1);
  const LinkBudget b = reader.link(0, antennaAtOrigin(), 865.7e6, false);
  EXPECT_NEAR(b.distance_m, 2.0, 1e-12);
  EXPECT_NEAR(b.tag_power_dbm, -3.066, 0.002);
  EXPECT_NEAR(b.reply_power_dbm, -46.13, 0.003);
  // Beyond the 4 m breakpoint the exponent is 3: 8 m loses 30 log10(2) = 9.03 dB more than 4 m.
  const World w2 = worldWithTags({{4, 0, 0}, {8, 0, 0}});
  UhfReader reader2(directOnly(uhfReaderPreset("impinj_speedway_r1000")), w2, 1, 1);
  EXPECT_NEAR(reader2.link(0, antennaAtOrigin(), 865.7e6, false).tag_power_dbm -
                  reader2.link(1, antennaAtOrigin(), 865.7e6, false).tag_power_dbm,
              9.031, 0.001);
}

TEST(UhfReader, DetectionProbabilityFallsWithDistance) {
  const UhfReaderParams p = noGhosts(directOnly(uhfReaderPreset("impinj_speedway_r1000")));
  // Mean forward margins (tag power - (-17 dBm)), sigma = hypot(2.8, 0.7) = 2.886 dB (shadowing, fading):
  // 1 m +20.0 -> p ~ 0.98 (2 % protocol misses), 5 m +5.0 -> 0.98 Phi(1.73) = 0.94,
  // 8 m -1.1 -> 0.98 Phi(-0.38) = 0.35, 14 m -8.4 -> 0.98 Phi(-2.91) = 0.002.
  const double p1 = detectionRate(p, {1, 0, 0}, 100, 10);
  const double p5 = detectionRate(p, {5, 0, 0}, 100, 10);
  const double p8 = detectionRate(p, {8, 0, 0}, 100, 10);
  const double p14 = detectionRate(p, {14, 0, 0}, 100, 10);
  EXPECT_GT(p1, 0.95);
  EXPECT_GT(p1, p5);
  EXPECT_GT(p5, p8);
  EXPECT_GT(p8, p14);
  EXPECT_NEAR(p5, 0.94, 0.05);
  EXPECT_NEAR(p8, 0.35, 0.12);
  EXPECT_LT(p14, 0.03);
}

TEST(UhfReader, DetectionProbabilityFallsOffBoresight) {
  const UhfReaderParams p = noGhosts(directOnly(uhfReaderPreset("impinj_speedway_r1000")));
  auto at = [&](double deg) {
    const double a = deg * M_PI / 180.0;
    return detectionRate(p, {6 * std::cos(a), 6 * std::sin(a), 0}, 100, 10);
  };
  const double p0 = at(0), p45 = at(45), p90 = at(90), p180 = at(180);
  EXPECT_GT(p0, p45);
  EXPECT_GT(p45, p90);
  EXPECT_GE(p90, p180);
  EXPECT_LT(p180, 0.05);  // back lobe: 20 dB down
  // Elevation as well: 6 m straight above the boresight axis at 60 deg.
  const double e = 60.0 * M_PI / 180.0;
  EXPECT_GT(p0, detectionRate(p, {6 * std::cos(e), 0, 6 * std::sin(e)}, 100, 10));
}

TEST(UhfReader, RssStaysInReaderRangeQuantizedAndFallsWithDistance) {
  const UhfReaderParams p = noGhosts(directOnly(uhfReaderPreset("impinj_speedway_r1000")));
  auto meanRss = [&](double d) {
    const World w = worldWithTags({{d, 0, 0}});
    double sum = 0.0;
    int n = 0;
    for (int e = 0; e < 400; ++e) {
      UhfReader reader(p, w, 500 + e, e);
      for (int r = 0; r < 5; ++r)
        for (const auto& read : reader.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads) {
          EXPECT_GE(read.rssi_dbm, -80.0);
          EXPECT_LE(read.rssi_dbm, -35.0);
          EXPECT_DOUBLE_EQ(read.rssi_dbm, std::round(read.rssi_dbm));  // 1 dB steps
          EXPECT_GE(read.phase_rad, 0.0);
          EXPECT_LT(read.phase_rad, 2 * M_PI);
          sum += read.rssi_dbm;
          ++n;
        }
    }
    return sum / n;
  };
  const double r2 = meanRss(2.0), r4 = meanRss(4.0);
  // Monostatic: the reply falls with 40 log10(d) in free space, 2 m -> 4 m = 12.04 dB. Two biases of the
  // real thing shrink the difference: at 2 m (mean -46.13 dBm, X = 2 (shadowing + fading) ~ N(0, 5.77 dB))
  // the -35 dBm saturation lowers the mean by E[(X - 11)+] = 0.06 dB; at 4 m only tags whose forward
  // margin (+7.9 dB) survives are read, which raises the mean by 2 * 2.886 phi(2.74) / Phi(2.74) = 0.05 dB.
  EXPECT_NEAR(r2, -46.19, 1.0);
  EXPECT_NEAR(r2 - r4, 12.04 - 0.06 - 0.05, 1.0);
}

TEST(UhfReader, RoundTimingMatchesConfiguration) {
  const World w = worldWithTags({{1, 0, 0}});
  UhfReaderParams p = uhfReaderPreset("impinj_speedway_r1000");
  UhfReader reader(p, w, 1, 1);
  double t = 0.0;
  const int rounds = 400;
  for (int r = 0; r < rounds; ++r) {
    const SimInventory inv = reader.inventoryRound(t, {0, 1}, [](int, double) { return antennaAtOrigin(); });
    ASSERT_GE(inv.stamp - inv.start, 2 * (p.dwell_time_s - p.timing_jitter_s + p.antenna_switch_s) + p.round_overhead_s - 1e-9);
    ASSERT_LE(inv.stamp - inv.start, 2 * (p.dwell_time_s + p.timing_jitter_s + p.antenna_switch_s) + p.round_overhead_s + 1e-9);
    for (const auto& read : inv.reads) {
      EXPECT_GE(read.stamp, inv.start);
      EXPECT_LE(read.stamp, inv.stamp);
    }
    t = inv.stamp;
  }
  // 2 antennas x (0.25 + 0.01) + 0.02 = 0.54 s per round on average.
  EXPECT_NEAR(t / rounds, 0.54, 0.002);
  EXPECT_NEAR(uhfReaderPreset("alien_alr8780").nominalRoundDuration(4), 0.70, 1e-12);  // Vorst: ~0.7 s
}

TEST(UhfReader, MissedReadsGrowWithTagsInTheField) {
  UhfReaderParams p = noGhosts(uhfReaderPreset("impinj_speedway_r1000"));
  p.shadowing_sigma_db = 0.0;  // every tag 20 dB above threshold: only protocol misses remain
  auto missRate = [&](int tags) {
    std::vector<Eigen::Vector3d> pos;
    for (int i = 0; i < tags; ++i) pos.emplace_back(1.0, 0.01 * i, 0.0);
    const World w = worldWithTags(pos);
    UhfReader reader(p, w, 3, 4);
    long reads = 0;
    const int rounds = 3000 / tags + 400;
    for (int r = 0; r < rounds; ++r)
      reads += reader.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads.size();
    return 1.0 - static_cast<double>(reads) / (rounds * tags);
  };
  // miss = 0.02 + 0.002 (n - 1): 1 tag -> 0.02, 30 tags -> 0.078.
  EXPECT_NEAR(missRate(1), 0.02, 0.012);
  EXPECT_NEAR(missRate(30), 0.078, 0.012);
}

TEST(UhfReader, DwellCapacityLimitsReads) {
  UhfReaderParams p = noGhosts(uhfReaderPreset("impinj_speedway_r1000"));
  p.per_tag_time_s = 0.025;  // 0.25 s dwell +- 5 ms -> at most 10 tags
  p.timing_jitter_s = 0.0;
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i < 40; ++i) pos.emplace_back(1.0, 0.01 * i, 0.0);
  const World w = worldWithTags(pos);
  UhfReader reader(p, w, 3, 4);
  for (int r = 0; r < 50; ++r)
    EXPECT_EQ(reader.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads.size(), 10u);
}

TEST(UhfReader, GhostReadsAreRareAndFar) {
  UhfReaderParams p = uhfReaderPreset("impinj_speedway_r1000");
  p.ghost_rate = 0.05;
  // One tag in front, one 20 m behind the antenna, beyond the reader's reach (14.3 m with 3 sigma of
  // shadowing and fading) but within the ghosts' (twice that): the far one can only appear as a ghost.
  const World w = worldWithTags({{1, 0, 0}, {-20, 0, 0}});
  UhfReader reader(p, w, 3, 4);
  int ghosts = 0;
  const int rounds = 4000;
  for (int r = 0; r < rounds; ++r)
    for (const auto& read : reader.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads)
      if (read.epc == w.tags[1].epc) {
        EXPECT_TRUE(read.ghost);
        EXPECT_LE(read.rssi_dbm, -72.0);  // within 6 dB (+ noise) of the reader's sensitivity
        ++ghosts;
      }
  // Poisson(0.05) per dwell, the far tag is one of the 2 candidates: ~0.025 per round.
  EXPECT_NEAR(static_cast<double>(ghosts) / rounds, 0.025, 0.008);
}

TEST(UhfReader, DiffuseMultipathReachesTagsBehindTheAntenna) {
  // Tag 3 m behind the antenna. Direct path: 6 - 20 (back lobe) + 2.15 - 3 - FSPL(3 m) 40.74 = -55.59 dB.
  // Diffuse: -39 - 10 * 0.4 * log10(3) = -40.91 dB, power sum with the direct path: -40.76 dB.
  UhfReaderParams p = uhfReaderPreset("thingmagic_m6e");
  const World w = worldWithTags({{-3, 0, 0}});
  EXPECT_NEAR(UhfReader(directOnly(p), w, 1, 1).link(0, antennaAtOrigin(), 865.7e6, false).path_gain_db, -55.59, 0.01);
  EXPECT_NEAR(UhfReader(p, w, 1, 1).link(0, antennaAtOrigin(), 865.7e6, false).path_gain_db, -40.76, 0.01);
  // Tag power 30 - 1 - 40.76 = -11.8 dBm, 5.2 dB above the chip's -17 with sigma hypot(2.8, 0.7) = 2.886 dB:
  // powered with Phi(1.8) = 0.96, read with 0.8 of that (the M6e's 0.2 loss per cycle), at an RSS of about
  // 2 * (-40.76) + 30 - 10 - 2 = -63.5 dBm. Without the diffuse field: 9.6 dB below, 3.3 sigma: (almost) never.
  int reads = 0, reads_without = 0;
  double rss = 0.0;
  for (int e = 0; e < 50; ++e) {
    UhfReader with(p, w, 100 + e, e), without(directOnly(p), w, 100 + e, e);
    for (int r = 0; r < 20; ++r) {
      for (const auto& read : with.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads) {
        ++reads;
        rss += read.rssi_dbm;
      }
      reads_without += without.inventoryRound(r, {0}, [](int, double) { return antennaAtOrigin(); }).reads.size();
    }
  }
  EXPECT_NEAR(reads / 1000.0, 0.77, 0.12);
  EXPECT_NEAR(rss / reads, -63.5, 3.0);
  EXPECT_LT(reads_without, 10);
}

TEST(ShadowingField, DeterministicCorrelatedWithConfiguredSpread) {
  ShadowingField field(4.0, 0.5, 16);
  for (int i = 0; i < 2000; ++i) field.addTag(1000 + i);
  const Eigen::Vector3d p(1.0, 2.0, 0.5);
  double s0 = 0, s00 = 0, near = 0, far = 0;
  for (int i = 0; i < 2000; ++i) {
    const double v = field.valueDb(i, p);
    EXPECT_EQ(v, field.valueDb(i, p));  // the same place gives the same value
    s0 += v;
    s00 += v * v;
    near += v * field.valueDb(i, p + Eigen::Vector3d(0.05, 0, 0));
    far += v * field.valueDb(i, p + Eigen::Vector3d(3.0, 0, 0));
  }
  const double var = s00 / 2000 - (s0 / 2000) * (s0 / 2000);
  EXPECT_NEAR(std::sqrt(var), 4.0, 0.4);
  // Squared-exponential correlation: exp(-0.05^2 / (2 0.5^2)) = 0.995 at 5 cm; ~0 at 3 m.
  EXPECT_GT(near / s00, 0.95);
  EXPECT_LT(std::fabs(far / s00), 0.12);
}
