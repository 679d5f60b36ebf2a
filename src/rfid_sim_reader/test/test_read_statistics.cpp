// ReadStatistics on hand-made recordings whose statistics can be worked out on paper.
#include "rfid_sim_reader/ReadStatistics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {

// Antenna at `x` on the x axis, looking along +x; the robot stands still.
RecordedRead readAt(double stamp, const std::string& epc, double rssi, double x = 0.0, double speed = 0.0) {
  RecordedRead r;
  r.stamp = stamp;
  r.epc = epc;
  r.antenna = "ant";
  r.rssi = rssi;
  r.has_pose = true;
  r.antenna_pose = Eigen::Isometry3d::Identity();
  r.antenna_pose.translation().x() = x;
  r.base_speed = speed;
  r.base_yaw_rate = 0.0;
  return r;
}

RecordedRound roundAt(double stamp, std::vector<RecordedRead> reads) {
  RecordedRound r;
  r.stamp = stamp;
  r.antennas = {"ant"};
  r.reads = std::move(reads);
  r.antenna_poses["ant"] = Eigen::Isometry3d::Identity();
  return r;
}

double value(const ReadStatistics& s, const std::string& key) {
  const StatisticRow* r = s.row(key);
  EXPECT_NE(r, nullptr) << key;
  return r ? r->value : NAN;
}

}  // namespace

TEST(ReadStatistics, RatesRoundsRssAndJitterOfAStandingRobot) {
  // 20 rounds 0.5 s apart, one read each of tag T at 2 m on boresight, RSS alternating -60 / -62.
  Recording rec;
  rec.tags["T"] = Eigen::Vector3d(2, 0, 0);
  for (int i = 0; i < 20; ++i) rec.rounds.push_back(roundAt(0.5 * i, {readAt(0.5 * i, "T", i % 2 ? -62 : -60)}));
  const ReadStatistics s = computeReadStatistics(rec);
  EXPECT_NEAR(value(s, "duration_s"), 9.5, 1e-12);
  EXPECT_NEAR(value(s, "reads_per_s"), 20 / 9.5, 1e-12);  // 20 reads from 0 to 9.5 s
  EXPECT_NEAR(value(s, "round_time_s"), 0.5, 1e-12);
  EXPECT_NEAR(value(s, "tags_per_round"), 1.0, 1e-12);
  EXPECT_NEAR(value(s, "empty_round_fraction"), 0.0, 1e-12);
  // One visit: 19 gaps in 9.5 s.
  EXPECT_NEAR(value(s, "reads_per_tag_per_s"), 2.0, 1e-12);
  EXPECT_NEAR(value(s, "rss_mean"), -61.0, 1e-12);
  // Sample sd of ten -60 and ten -62: sqrt(20 / 19).
  EXPECT_NEAR(value(s, "rss_sd"), std::sqrt(20.0 / 19.0), 1e-12);
  EXPECT_NEAR(value(s, "jitter_sd"), std::sqrt(20.0 / 19.0), 1e-12);
  EXPECT_NEAR(value(s, "range_p50_m"), 2.0, 1e-12);
  EXPECT_NEAR(value(s, "behind_fraction"), 0.0, 1e-12);
  // Non-detections are unknown without empty rounds.
  EXPECT_FALSE(s.rounds_complete);
  EXPECT_TRUE(std::isnan(value(s, "detection_0_2m")));
}

TEST(ReadStatistics, SlopeOverLogDistanceAndBearing) {
  // RSS -50 at 1 m and -70 at 10 m (moving robot): -20 dB per decade. A tag behind the antenna.
  Recording rec;
  rec.tags["N"] = Eigen::Vector3d(1, 0, 0);
  rec.tags["F"] = Eigen::Vector3d(10, 0, 0);
  rec.tags["B"] = Eigen::Vector3d(-3, 0, 0);
  for (int i = 0; i < 20; ++i)
    rec.rounds.push_back(roundAt(i, {readAt(i, "N", -50, 0, 0.2), readAt(i, "F", -70, 0, 0.2)}));
  rec.rounds.push_back(roundAt(30, {readAt(30, "B", -75, 0, 0.2)}));
  const ReadStatistics s = computeReadStatistics(rec);
  // The behind read (d = 3, -75) pulls the fit a little: check the two-point slope without it.
  Recording two = rec;
  two.rounds.pop_back();
  EXPECT_NEAR(value(computeReadStatistics(two), "rss_slope"), -20.0, 1e-9);
  EXPECT_NEAR(value(s, "behind_fraction"), 1.0 / 41.0, 1e-12);
  EXPECT_NEAR(value(s, "range_max_m"), 10.0, 1e-12);
  // Azimuth bins of 30 deg: boresight reads in [0, 30), the behind read in [150, 180].
  EXPECT_EQ(s.rss_vs_azimuth[6].n, 40);
  EXPECT_EQ(s.rss_vs_azimuth[11].n, 1);
}

TEST(ReadStatistics, DetectionProbabilityNeedsEmptyRounds) {
  // Tag at 1 m read in 3 of 4 rounds; the fourth round is empty, so non-detections are known.
  Recording rec;
  rec.tags["T"] = Eigen::Vector3d(1, 0, 0);
  for (int i = 0; i < 3; ++i) rec.rounds.push_back(roundAt(i, {readAt(i, "T", -60)}));
  rec.rounds.push_back(roundAt(3, {}));
  const ReadStatistics s = computeReadStatistics(rec);
  EXPECT_TRUE(s.rounds_complete);
  EXPECT_NEAR(value(s, "detection_0_2m"), 0.75, 1e-12);
  EXPECT_NEAR(value(s, "empty_round_fraction"), 0.25, 1e-12);
}

TEST(ReadStatistics, SpatiallyConstantResidualsCorrelateFully) {
  // The robot passes the tag twice at the same places; the RSS depends only on where (+-2 dB in 1 m
  // blocks), so pairs at (almost) the same place correlate fully and far pairs not at all.
  Recording rec;
  rec.tags["T"] = Eigen::Vector3d(0, 20, 0);  // far to the side: the distance hardly changes along x
  int k = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < 400; ++i, ++k) {
      const double x = 0.01 * i;
      const double rssi = (static_cast<int>(std::floor(x)) % 2 ? -58.0 : -62.0);
      rec.rounds.push_back(roundAt(k, {readAt(k, "T", rssi, x, 0.2)}));
    }
  const ReadStatistics s = computeReadStatistics(rec);
  EXPECT_GT(value(s, "shadowing_share"), 0.9);
  const double length = value(s, "correlation_length_m");
  EXPECT_GT(length, 0.2);
  EXPECT_LT(length, 1.0);
}

TEST(ReadStatistics, RegroupingIntoWindows) {
  // Reads at 0.0, 0.1, 0.45, 1.2 s regrouped into 0.5 s windows aligned to the first read.
  Recording rec;
  rec.rounds.push_back(roundAt(0.1, {readAt(0.0, "A", -60), readAt(0.1, "B", -61)}));
  rec.rounds.push_back(roundAt(0.5, {readAt(0.45, "A", -60)}));
  rec.rounds.push_back(roundAt(1.3, {readAt(1.2, "A", -60)}));
  const Recording w = regroupRounds(rec, 0.5);
  ASSERT_EQ(w.rounds.size(), 2u);  // the empty window [0.5, 1.0) is dropped: no empty rounds recorded
  EXPECT_NEAR(w.rounds[0].stamp, 0.5, 1e-12);
  EXPECT_EQ(w.rounds[0].reads.size(), 3u);
  EXPECT_NEAR(w.rounds[1].stamp, 1.5, 1e-12);
  rec.rounds.push_back(roundAt(1.6, {}));
  EXPECT_EQ(regroupRounds(rec, 0.5).rounds.size(), 4u);  // with empty rounds recorded, silent windows stay
}

TEST(ReadStatistics, MarkdownComparesWithinTolerance) {
  Recording rec;
  rec.tags["T"] = Eigen::Vector3d(2, 0, 0);
  for (int i = 0; i < 20; ++i) rec.rounds.push_back(roundAt(0.5 * i, {readAt(0.5 * i, "T", -60)}));
  Recording louder = rec;
  for (auto& r : louder.rounds) r.reads[0].rssi = -56;  // 4 dB louder: outside the 3 dB tolerance of the mean
  const ReadStatistics a = computeReadStatistics(rec), b = computeReadStatistics(louder);
  const std::string md = markdownReport(a, "real", &b, "sim");
  EXPECT_NE(md.find("| RSS mean | dBm | -60 | -56 | 4 | ±3 | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| reads per second (first to last read) | 1/s | 2.11 | 2.11 | 0 | ±25 % | yes |"), std::string::npos) << md;
}

TEST(ReadStatistics, PhasePairResidualsRemoveTheMotionTerm) {
  // A tag 2 m behind an antenna that backs away 2 cm per read, a read every 0.125 s on one channel; the
  // reader reports phase modulo pi. The phase is 4 pi f d / c plus an error of 0.3 rad on every odd read:
  // a pair's residual is 0.3 when its lag is odd, 0 when even. Lags 1..4 (<= 0.5 s) occur 8, 7, 6, 5 times
  // among 9 reads: 14 of 26 pairs odd, median 0.3; lags 1..8 (<= 1 s): 20 of 36 odd, median 0.3. Every
  // pair moved (|dd| >= 2 cm). Without the motion term the residuals would be 4 pi f 0.02 lag / c.
  const double f = 866.9e6, c = 299792458.0;
  Recording rec;
  rec.tags["T"] = Eigen::Vector3d(-2.0, 0.0, 0.0);
  for (int k = 0; k < 9; ++k) {
    const double x = 0.02 * k;
    RecordedRead r = readAt(0.125 * k, "T", -60.0, x, 0.16);
    const double phase = 4.0 * M_PI * f * (2.0 + x) / c + (k % 2 ? 0.3 : 0.0);
    r.phase = phase - M_PI * std::floor(phase / M_PI);
    r.frequency = f;
    rec.rounds.push_back(roundAt(0.125 * k + 0.01, {r}));
  }
  const ReadStatistics s = computeReadStatistics(rec);
  EXPECT_EQ(value(s, "phase_pairs_05s"), 26.0);
  EXPECT_NEAR(value(s, "phase_pair_residual_05s"), 0.3, 1e-9);
  EXPECT_NEAR(value(s, "phase_pair_residual_1s"), 0.3, 1e-9);
  EXPECT_NEAR(value(s, "phase_pair_moving_residual_05s"), 0.3, 1e-9);
  EXPECT_NEAR(value(s, "phase_pair_chance"), M_PI / 4.0, 1e-12);
  // Unknown channel (frequency 0): no pairs, not measurable.
  for (auto& round : rec.rounds) round.reads[0].frequency = 0.0;
  EXPECT_TRUE(std::isnan(value(computeReadStatistics(rec), "phase_pair_residual_05s")));
}
