// The UHF reader's phase: distance term, offsets, the pi ambiguity, quantization, multipath and the hop
// tables (README "Phase"), checked against numbers worked out by hand.
#include "rfid_sim_reader/ChannelHopper.h"
#include "rfid_sim_reader/UhfReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace rfid_sim_reader;

namespace {

constexpr double kC = 299792458.0;

World oneTag(const Eigen::Vector3d& position) {
  World w;
  w.name = "phase";
  Tag t;
  t.epc = "B0001";
  t.position = position;
  t.axis = Eigen::Vector3d::UnitZ();
  t.mounting_loss_db = 0.0;
  w.index_of_epc[t.epc] = 0;
  w.tags.push_back(t);
  return w;
}

// A reader that reads a tag in front of it in every dwell: no misses, no ghosts, no noise; the direct
// path only (the diffuse field off) unless a test turns it on.
UhfReaderParams exactReader() {
  UhfReaderParams p = uhfReaderPreset("impinj_speedway_r1000");
  p.diffuse_gain_db = -200.0;
  p.shadowing_sigma_db = 0.0;
  p.fading_sigma_db = 0.0;
  p.miss_probability = 0.0;
  p.miss_per_tag = 0.0;
  p.ghost_rate = 0.0;
  p.phase_noise_rad = 0.0;
  p.phase_noise_slope_rad_per_db = 0.0;
  p.phase_noise_min_rad = 0.0;
  p.phase_step_rad = 0.0;
  p.channel_dwell_s = 0.0;
  p.phase_range_rad = 2.0 * M_PI;
  return p;
}

Eigen::Isometry3d antennaAtX(double x) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.translation().x() = x;
  return a;
}

double wrap2Pi(double x) { return x - 2.0 * M_PI * std::floor(x / (2.0 * M_PI)); }

}  // namespace

TEST(UhfPhase, QuarterWavelengthAlongBoresightTurnsThePhaseByPi) {
  UhfReaderParams p = exactReader();
  p.channels_hz = {866.9e6};
  const World w = oneTag({2.0, 0.0, 0.0});
  UhfReader reader(p, w, 3, 4);
  const double lambda = kC / 866.9e6;  // 0.3458 m
  // The antenna backs off by lambda / 4 along its boresight: the round trip grows by lambda / 2, pi.
  const double a = reader.meanPhase(0, 0, antennaAtX(0.0), 866.9e6);
  const double b = reader.meanPhase(0, 0, antennaAtX(-lambda / 4.0), 866.9e6);
  EXPECT_NEAR(b - a, M_PI, 1e-9);
  // Without offsets the mean phase is 4 pi f d / c exactly: 4 pi 2 m / 0.3458 m = 72.67 rad.
  EXPECT_NEAR(a - reader.tagPhaseOffset(0) - reader.antennaChannelOffset(0, 866.9e6), 4.0 * M_PI * 2.0 / lambda, 1e-9);
  // The reported phases (noise 0) differ by pi modulo 2 pi.
  UhfReader moved(p, w, 3, 4);
  const auto ra = reader.inventoryRound(0.0, {0}, [](int, double) { return antennaAtX(0.0); }).reads;
  const auto rb = moved.inventoryRound(0.0, {0}, [&](int, double) { return antennaAtX(-lambda / 4.0); }).reads;
  ASSERT_EQ(ra.size(), 1u);
  ASSERT_EQ(rb.size(), 1u);
  EXPECT_NEAR(wrap2Pi(rb[0].phase_rad - ra[0].phase_rad), M_PI, 1e-5);
}

TEST(UhfPhase, OffsetsDifferByAntennaAndChannelAndStayConstantInTime) {
  UhfReaderParams p = exactReader();
  const World w = oneTag({2.0, 0.0, 0.0});
  UhfReader reader(p, w, 11, 12);
  const double o00 = reader.antennaChannelOffset(0, 865.7e6), o10 = reader.antennaChannelOffset(1, 865.7e6);
  const double o01 = reader.antennaChannelOffset(0, 866.3e6);
  EXPECT_GT(std::fabs(o00 - o10), 1e-3);
  EXPECT_GT(std::fabs(o00 - o01), 1e-3);
  for (double o : {o00, o10, o01}) {
    EXPECT_GE(o, 0.0);
    EXPECT_LT(o, 2.0 * M_PI);
  }
  // Fixed by the environment seed (hardware), not by the run seed.
  EXPECT_DOUBLE_EQ(UhfReader(p, w, 11, 99).antennaChannelOffset(1, 865.7e6), o10);
  EXPECT_NE(UhfReader(p, w, 13, 12).antennaChannelOffset(1, 865.7e6), o10);
  // Three antennas at one standing pose over 40 rounds (a new channel per dwell: 3 antennas x 4 channels
  // all occur): one phase per (antenna, channel), and the 12 combinations differ.
  std::map<std::pair<int, double>, std::set<double>> phases;
  for (int r = 0; r < 40; ++r)
    for (const auto& read : reader.inventoryRound(r, {0, 1, 2}, [](int, double) { return antennaAtX(0.0); }).reads)
      phases[{read.antenna, read.frequency_hz}].insert(read.phase_rad);
  ASSERT_EQ(phases.size(), 12u);
  std::set<double> distinct;
  for (const auto& kv : phases) {
    EXPECT_EQ(kv.second.size(), 1u) << "antenna " << kv.first.first << " at " << kv.first.second << " Hz";
    distinct.insert(*kv.second.begin());
  }
  EXPECT_EQ(distinct.size(), 12u);
}

TEST(UhfPhase, PiAmbiguityAndQuantization) {
  UhfReaderParams p = exactReader();
  p.phase_range_rad = M_PI;
  p.phase_step_rad = M_PI / 64.0;
  p.phase_noise_rad = 1.0;  // spreads the phases over the whole range
  const World w = oneTag({2.0, 0.0, 0.0});
  UhfReader reader(p, w, 5, 6);
  int n = 0;
  for (int r = 0; r < 300; ++r)
    for (const auto& read : reader.inventoryRound(r, {0}, [](int, double) { return antennaAtX(0.0); }).reads) {
      EXPECT_GE(read.phase_rad, 0.0);
      EXPECT_LT(read.phase_rad, M_PI);
      const double steps = read.phase_rad / (M_PI / 64.0);
      EXPECT_NEAR(steps, std::round(steps), 1e-6);
      EXPECT_LT(std::round(steps), 64.0);
      ++n;
    }
  EXPECT_EQ(n, 300);
  // Noise 0: the reported phase is the mean phase modulo pi (the 2 pi reader's value or that minus pi).
  UhfReaderParams q = exactReader();
  q.phase_range_rad = M_PI;
  UhfReader exact(q, w, 5, 6);
  const double mean = exact.meanPhase(0, 0, antennaAtX(0.0), q.channels_hz[0]);
  const auto reads = exact.inventoryRound(0.0, {0}, [](int, double) { return antennaAtX(0.0); }).reads;
  ASSERT_EQ(reads.size(), 1u);
  EXPECT_NEAR(reads[0].phase_rad, mean - M_PI * std::floor(mean / M_PI), 1e-5);
}

TEST(UhfPhase, MultipathBendsThePhaseByTheDiffuseToDirectRatioAndLeavesRssAlone) {
  // Diffuse field 10 dB below the direct path at 2 m: amplitude ratio rho = 10^(-10/20) = 0.316. The
  // one-way phasor's phase error is about rho sin(theta) (theta uniform), the round trip twice that:
  // rms 2 rho / sqrt(2) = 0.447 rad (first order; the exact rms of 2 asin-like errors is a few % more).
  UhfReaderParams p = exactReader();
  p.channels_hz = {866.9e6};
  const World w = oneTag({2.0, 0.0, 0.0});
  UhfReader probe(p, w, 21, 22);
  const LinkBudget direct = probe.link(0, antennaAtX(0.0), 866.9e6, false);
  p.diffuse_gain_db = direct.direct_gain_db - 10.0;  // at d = 2 m > 1 m, diffuse_exponent 1.3 lowers it more
  p.diffuse_exponent = 0.0;
  UhfReader bent(p, w, 21, 22);
  UhfReaderParams off = p;
  off.phase_multipath = 0.0;
  UhfReader straight(off, w, 21, 22);
  const LinkBudget b = bent.link(0, antennaAtX(0.0), 866.9e6, false);
  EXPECT_NEAR(b.direct_obstructed_db - b.diffuse_db, 10.0, 1e-9);
  // Over 1000 environments (independent diffuse fields; the offsets are the same in both readers).
  double sum2 = 0.0;
  const int n = 1000;
  for (int e = 0; e < n; ++e) {
    const double bend = UhfReader(p, w, 100 + e, 1).meanPhase(0, 0, antennaAtX(0.0), 866.9e6) -
                        UhfReader(off, w, 100 + e, 1).meanPhase(0, 0, antennaAtX(0.0), 866.9e6);
    const double wrapped = bend - 2.0 * M_PI * std::floor(bend / (2.0 * M_PI) + 0.5);
    sum2 += wrapped * wrapped;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.447, 0.08);
  // Detections and RSS do not depend on the phase model (the same draws, the same numbers).
  for (int r = 0; r < 50; ++r) {
    const auto ra = bent.inventoryRound(r, {0}, [&](int, double t) { return antennaAtX(-0.01 * t); }).reads;
    const auto rb = straight.inventoryRound(r, {0}, [&](int, double t) { return antennaAtX(-0.01 * t); }).reads;
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k) {
      EXPECT_EQ(ra[k].rssi_dbm, rb[k].rssi_dbm);
      EXPECT_EQ(ra[k].stamp, rb[k].stamp);
    }
  }
}

TEST(UhfPhase, NoiseGrowsAsTheReplyWeakens) {
  // sd = max(min, phase_noise_rad + slope (reference - P_rx)): 0.1 rad at -50 dBm with 0.02 rad/dB below
  // -50 dBm: the tag at 1 m replies far above -50 dBm (the floor, 0.05 rad, applies), the one at 4 m
  // below it (no fading, no shadowing: every read has the power link() gives).
  UhfReaderParams p = exactReader();
  p.phase_noise_rad = 0.1;
  p.phase_noise_slope_rad_per_db = 0.02;
  p.phase_noise_reference_dbm = -50.0;
  p.phase_noise_min_rad = 0.05;
  p.channels_hz = {866.9e6};
  for (double d : {1.0, 4.0}) {
    const World w = oneTag({d, 0.0, 0.0});
    UhfReader reader(p, w, 8, 9);
    const double power = reader.link(0, antennaAtX(0.0), 866.9e6).reply_power_dbm;
    const double expected = std::max(0.05, 0.1 + 0.02 * (-50.0 - power));
    const double mean = reader.meanPhase(0, 0, antennaAtX(0.0), 866.9e6);
    double sum2 = 0.0;
    int n = 0;
    for (int r = 0; r < 2000; ++r)
      for (const auto& read : reader.inventoryRound(r, {0}, [](int, double) { return antennaAtX(0.0); }).reads) {
        const double e = read.phase_rad - mean;
        const double wrapped = e - 2.0 * M_PI * std::floor(e / (2.0 * M_PI) + 0.5);
        sum2 += wrapped * wrapped;
        ++n;
      }
    ASSERT_EQ(n, 2000);
    EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.1 * expected) << "tag at " << d << " m, reply " << power << " dBm";
  }
}

TEST(ChannelHopper, HopTablesHaveTheRegulatoryChannels) {
  const std::vector<double> fcc = hopTableFrequencies("fcc");
  ASSERT_EQ(fcc.size(), 50u);
  EXPECT_DOUBLE_EQ(fcc.front(), 902.75e6);
  EXPECT_DOUBLE_EQ(fcc.back(), 927.25e6);
  for (std::size_t i = 1; i < fcc.size(); ++i) EXPECT_NEAR(fcc[i] - fcc[i - 1], 0.5e6, 1e-3);
  EXPECT_EQ(hopTableFrequencies("etsi"), (std::vector<double>{865.7e6, 866.3e6, 866.9e6, 867.5e6}));
  EXPECT_THROW(hopTableFrequencies("arib"), std::exception);
  UhfReaderParams p = uhfReaderPreset("thingmagic_m6e");
  p.selectHopTable("fcc");
  EXPECT_EQ(p.channels_hz, fcc);
  EXPECT_EQ(p.hop_table, "fcc");
}

TEST(ChannelHopper, PseudoRandomOrderVisitsEveryChannelOncePerPeriod) {
  const std::vector<double> fcc = hopTableFrequencies("fcc");
  ChannelHopper hopper(fcc, true, 0.0, 42);
  std::vector<double> period;
  for (int i = 0; i < 50; ++i) period.push_back(hopper.channelFor(0.1 * i));
  EXPECT_EQ(period, hopper.sequence());
  EXPECT_NE(period, fcc);  // not in table order
  std::vector<double> sorted = period;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, fcc);  // a permutation
  EXPECT_EQ(hopper.channelFor(5.0), period[0]);  // the sequence repeats
  EXPECT_EQ(ChannelHopper(fcc, true, 0.0, 42).sequence(), period);  // reproducible
  EXPECT_NE(ChannelHopper(fcc, true, 0.0, 43).sequence(), period);
  // Table order without pseudo-random hopping.
  ChannelHopper in_order(hopTableFrequencies("etsi"), false, 0.0, 42);
  EXPECT_EQ(in_order.channelFor(0.0), 865.7e6);
  EXPECT_EQ(in_order.channelFor(0.0), 866.3e6);
}

TEST(ChannelHopper, ChannelDwellHoldsAChannelForItsTime) {
  ChannelHopper hopper(hopTableFrequencies("etsi"), false, 0.2, 1);
  EXPECT_EQ(hopper.channelFor(0.00), 865.7e6);
  EXPECT_EQ(hopper.channelFor(0.19), 865.7e6);
  EXPECT_EQ(hopper.channelFor(0.21), 866.3e6);
  EXPECT_EQ(hopper.channelFor(0.65), 867.5e6);
  EXPECT_EQ(hopper.channelFor(0.85), 865.7e6);  // slot 4: around again
}
