// Phase observation (issue 16): the von Mises mixture by hand, the pi ambiguity, the pairing of reads and
// its odometry baseline, unknown channel / phase ignored, and a straight drive past a tag with exact phase.
#include <gtest/gtest.h>

#include <cmath>

#include "TestModels.h"
#include <rfid_core/TestTempDir.h>

#include "rfid_tag_mapper/PhaseLikelihood.h"
#include "rfid_tag_mapper/PhaseResidualModel.h"
#include "rfid_tag_mapper/PhaseTrack.h"
#include "rfid_tag_mapper/TagMapper.h"

using namespace rfid_tag_mapper;
using rfid_sensor_model::InventoryRound;
using rfid_sensor_model::TagReadData;

namespace {

constexpr double kFrequency = 866.9e6;
const double kLambda = kSpeedOfLight / kFrequency;  // 0.3458 m
const double kWavenumber = 4.0 * M_PI / kLambda;

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// The phase a reader reports for a tag at distance d: 4 pi d / lambda + offset, modulo the period.
double reported(double d, double offset, double period) {
  const double phi = std::fmod(kWavenumber * d + offset, period);
  return phi < 0.0 ? phi + period : phi;
}

}  // namespace

TEST(PhaseLikelihood, KappaFromSdMatchesTheLimits) {
  // sd 0.1: R = exp(-0.005) = 0.99501, kappa = 1 / (R^3 - 4R^2 + 3R) = 1 / 0.009950 = 100.5 (~ 1 / sd^2).
  EXPECT_NEAR(PhaseLikelihood::kappaFromSd(0.1), 100.5, 0.5);
  // sd 3: R = exp(-4.5) = 0.01111, kappa = 2R + R^3 + 5R^5/6 = 0.02222: nearly uniform, not 1 / 9.
  EXPECT_NEAR(PhaseLikelihood::kappaFromSd(3.0), 0.02222, 1e-4);
  // log I0: I0(10) = 2815.716628, and the asymptotic branch continues it (I0(150) = e^150 / sqrt(300 pi) * ...).
  EXPECT_NEAR(PhaseLikelihood::logBesselI0(10.0), std::log(2815.716628), 1e-6);
  EXPECT_NEAR(PhaseLikelihood::logBesselI0(150.0), 150.0 - 0.5 * std::log(300.0 * M_PI) + std::log1p(1.0 / 1200.0 + 9.0 / 2880000.0), 1e-9);
}

TEST(PhaseLikelihood, MixtureDensityByHand) {
  // kappa 10, eps 0.05: I0(10) e^-10 = 2815.7166 * 4.539993e-5 = 0.1278333; von Mises at 0 =
  // 1 / (2 pi 0.1278333) = 1.245018; mixture at 0 = 0.95 * 1.245018 + 0.05 / (2 pi) = 1.190725; at pi the von Mises is e^-20 times that:
  // the mixture is the uniform floor 0.05 / (2 pi) = 0.0079577.
  const PhaseLikelihood l(10.0, 0.05);
  EXPECT_NEAR(std::exp(l.logDensity(0.0)), 1.190725, 1e-5);
  EXPECT_NEAR(std::exp(l.logDensity(M_PI)), 0.0079577, 1e-6);
  EXPECT_NEAR(l.logDensity(2.0 * M_PI + 0.3), l.logDensity(0.3), 1e-12);  // on the circle
  // The table holds the bin centres.
  EXPECT_NEAR(l.table()[0], l.logDensity(2.0 * M_PI * 0.5 / PhaseLikelihood::kTableSize), 1e-6);
}

TEST(PhaseLikelihood, QuarterWavelengthChangeIsHalfAFringe) {
  // The antenna moves lambda / 4 towards a tag on its line of travel: the distance changes by -lambda / 4,
  // the phase by 4 pi / lambda * (-lambda / 4) = -pi.
  PhasePairInput pair;
  pair.antenna_old = Eigen::Vector3d(0.0, 0.0, 0.0);
  pair.antenna_new = Eigen::Vector3d(kLambda / 4.0, 0.0, 0.0);
  pair.wavenumber = kWavenumber;
  pair.period = 2.0 * M_PI;
  pair.dphi = reported(3.0 - kLambda / 4.0, 1.0, 2.0 * M_PI) - reported(3.0, 1.0, 2.0 * M_PI);
  EXPECT_NEAR(std::cos(pair.dphi), -1.0, 1e-9);  // -pi == pi on the circle
  const Eigen::Vector3d truth(3.0, 0.0, 0.0);
  // Beside the antennas, 3 m out, the distance barely changes (2.5 mm): the predicted phase change is ~0,
  // the opposite of the fringe.
  const Eigen::Vector3d opposite(0.0, 3.0, 0.0);
  const double at_truth = PhaseLikelihood::pairLogLikelihood(pair, truth, 10.0, 0.05);
  const double at_opposite = PhaseLikelihood::pairLogLikelihood(pair, opposite, 10.0, 0.05);
  EXPECT_NEAR(std::exp(at_truth), 1.190725, 1e-4);
  EXPECT_LT(std::exp(at_opposite), 0.0080);
  // The particle loop gives the same numbers (table bins of 2 pi / 1024 rad).
  std::vector<std::int16_t> qx{3000, 0}, qy{0, 3000}, qz{0, 0};
  std::vector<float> lw{0.0f, 0.0f};
  PhaseLikelihood(10.0, 0.05).apply(pair, 2, qx.data(), qy.data(), qz.data(), Eigen::Vector3d::Zero(), 1e-3, lw.data());
  EXPECT_NEAR(lw[0], at_truth, 0.01);
  EXPECT_NEAR(lw[1], at_opposite, 0.05);
}

TEST(PhaseLikelihood, ParticleLoopMatchesTheExactDensity) {
  // 37 particles (the AVX2 loop takes 8 at a time, the scalar loop the tail of 5): every particle's update is
  // the exact log density of its residual to within the table's bin (2 pi / 1024 rad: at kappa 10 the log
  // density changes by at most kappa * 2 pi / 1024 = 0.06 per bin, half of it from the bin centre).
  PhasePairInput pair;
  pair.antenna_old = Eigen::Vector3d(0.3, -0.2, 1.0);
  pair.antenna_new = Eigen::Vector3d(0.5, -0.2, 1.0);
  pair.wavenumber = kWavenumber;
  pair.dphi = 0.9;
  pair.weight = 0.5f;
  const Eigen::Vector3d origin(1.0, 2.0, 0.5);
  const double scale = 2e-4;
  std::vector<std::int16_t> qx, qy, qz;
  for (int i = 0; i < 37; ++i) {
    qx.push_back(static_cast<std::int16_t>(-9000 + 487 * i));
    qy.push_back(static_cast<std::int16_t>(5000 - 263 * i));
    qz.push_back(static_cast<std::int16_t>(-3000 + 151 * i));
  }
  std::vector<float> lw(37, 1.0f);
  const PhaseLikelihood l(10.0, 0.05);
  l.apply(pair, 37, qx.data(), qy.data(), qz.data(), origin, scale, lw.data());
  for (int i = 0; i < 37; ++i) {
    const Eigen::Vector3d x = origin + scale * Eigen::Vector3d(qx[i], qy[i], qz[i]);
    EXPECT_NEAR(lw[i], 1.0 + 0.5 * PhaseLikelihood::pairLogLikelihood(pair, x, 10.0, 0.05), 0.5 * 0.035) << i;
  }
}

TEST(PhaseLikelihood, PiAmbiguityWrapsAtPi) {
  // A reader reporting modulo pi: lambda / 8 towards the tag changes the phase by -pi / 2. From 0.3 rad it
  // would go to 0.3 - pi / 2 < 0, which the reader reports as 0.3 - pi / 2 + pi = 0.3 + pi / 2: dphi = +pi / 2.
  // Wrapped at pi the true position fits; wrapped at 2 pi it is half a circle off.
  PhasePairInput pair;
  pair.antenna_old = Eigen::Vector3d(0.0, 0.0, 0.0);
  pair.antenna_new = Eigen::Vector3d(kLambda / 8.0, 0.0, 0.0);
  pair.wavenumber = kWavenumber;
  const double offset = 0.3 - std::fmod(kWavenumber * 3.0, M_PI);  // the tag's phase at 3 m is 0.3 (mod pi)
  EXPECT_NEAR(reported(3.0, offset, M_PI), 0.3, 1e-9);
  pair.dphi = reported(3.0 - kLambda / 8.0, offset, M_PI) - reported(3.0, offset, M_PI);
  EXPECT_NEAR(pair.dphi, M_PI / 2.0, 1e-9);
  const Eigen::Vector3d truth(3.0, 0.0, 0.0);
  pair.period = M_PI;
  EXPECT_NEAR(std::exp(PhaseLikelihood::pairLogLikelihood(pair, truth, 10.0, 0.05)), 1.190725, 1e-4);
  pair.period = 2.0 * M_PI;
  EXPECT_LT(std::exp(PhaseLikelihood::pairLogLikelihood(pair, truth, 10.0, 0.05)), 0.0080);
}

TEST(PhaseNoiseModel, ResidualSdByHand) {
  PhaseNoiseModel m;
  m.phase_sd = 0.1;
  m.position_sd = 0.05;
  m.baseline_sd_per_m = 0.02;
  m.baseline_sd_min = 0.002;
  // Baseline 0.2 m, range 2 m: relative 0.002 + 0.004 = 0.006 m, common 0.05 * 0.1 = 0.005 m;
  // sd^2 = 2 * 0.01 + 36.34^2 * (0.006^2 + 0.005^2) = 0.02 + 1320.5 * 6.1e-5 = 0.10055 -> 0.3171 rad.
  EXPECT_NEAR(m.residualSd(0.2, kWavenumber, 2.0), std::sqrt(0.02 + kWavenumber * kWavenumber * 6.1e-5), 1e-12);
  EXPECT_NEAR(m.residualSd(0.2, kWavenumber, 2.0), 0.3171, 1e-3);
}

TEST(PhaseTrack, PairsTheOldestReadOfTheSameAntennaAndChannel) {
  PhaseTrackParams params;
  params.max_baseline_time = 1.2;
  params.min_baseline = 0.05;
  PhaseTrack track;
  const auto read = [&](double t, double x, double phase, const std::string& antenna = "a", double f = kFrequency) {
    return track.add(PhaseRead{antenna, f, phase, t, at(x, 0, 0), std::nullopt}, params);
  };
  EXPECT_FALSE(read(0.0, 0.0, 1.0));                     // nothing to pair with
  EXPECT_FALSE(read(0.1, 0.02, 1.1));                    // 2 cm < min_baseline
  EXPECT_FALSE(read(0.2, 0.2, 1.2, "a", 865.7e6));       // another channel
  EXPECT_FALSE(read(0.2, 0.2, 1.2, "b"));                // another antenna
  auto p = read(1.0, 0.2, 1.5);                          // the oldest: t = 0
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->dphi, 0.5, 1e-12);
  EXPECT_NEAR(p->antenna_old.x(), 0.0, 1e-12);
  EXPECT_NEAR(p->antenna_new.x(), 0.2, 1e-12);
  EXPECT_NEAR(p->wavenumber, kWavenumber, 1e-9);
  p = read(1.5, 0.3, 2.0);  // t = 0 and 0.1 are more than 1.2 s back: the oldest left is t = 1.0 (10 cm)
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->antenna_old.x(), 0.2, 1e-12);
  EXPECT_NEAR(p->dphi, 0.5, 1e-12);
}

TEST(PhaseTrack, BaselineFromOdometry) {
  // AMCL jumped by -0.3 m between the reads (map x 9.5 -> 10.0 while odometry moved 0.2 m): the old antenna
  // is placed by the odometry motion behind the new map pose, 10.0 - 0.2 = 9.8, not at the stale 9.5.
  PhaseTrackParams params;
  PhaseTrack with_odom, without;
  with_odom.add(PhaseRead{"a", kFrequency, 0.0, 0.0, at(9.5, 0, 0), at(0.8, 0, 0)}, params);
  const auto p = with_odom.add(PhaseRead{"a", kFrequency, 1.0, 1.0, at(10.0, 0, 0), at(1.0, 0, 0)}, params);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->antenna_old.x(), 9.8, 1e-12);
  without.add(PhaseRead{"a", kFrequency, 0.0, 0.0, at(9.5, 0, 0), std::nullopt}, params);
  const auto q = without.add(PhaseRead{"a", kFrequency, 1.0, 1.0, at(10.0, 0, 0), std::nullopt}, params);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->antenna_old.x(), 9.5, 1e-12);
  // Odometry turned by 90 degrees: the old antenna 0.2 m behind along the odometry's x is 0.2 m along the
  // map's -y when the new map pose faces -y... here the map pose faces +y (yaw pi/2) and odometry +x (yaw 0).
  PhaseTrack turned;
  turned.add(PhaseRead{"a", kFrequency, 0.0, 0.0, at(5.0, 0.0, 0), at(0.8, 0, 0)}, params);
  const auto r = turned.add(PhaseRead{"a", kFrequency, 1.0, 1.0, at(5.0, 5.0, 0, M_PI / 2), at(1.0, 0, 0)}, params);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->antenna_old.x(), 5.0, 1e-12);
  EXPECT_NEAR(r->antenna_old.y(), 4.8, 1e-12);
}

namespace {

// A straight drive along the map's x axis from x = 0 to 4 at 0.2 m/s, one read every 0.1 s, antenna at height
// 1 m looking along +y (yaw pi/2), one channel, exact phase of a tag at (2.0, 1.2, 1.0).
struct StraightDrive {
  Eigen::Vector3d tag{2.0, 1.2, 1.0};
  double phase_offset = 2.0;
  std::vector<InventoryRound> rounds;
  explicit StraightDrive(double frequency = kFrequency, bool with_phase = true) {
    for (int i = 0; i <= 200; ++i) {
      const double t = 0.1 * i;
      InventoryRound r;
      r.stamp = t;
      r.antennas = {"a"};
      TagReadData d;
      d.epc = "E1";
      d.antenna = "a";
      d.rssi = std::numeric_limits<double>::quiet_NaN();
      d.stamp = t;
      d.frequency = frequency;
      d.phase = with_phase ? reported((tag - pose(t).translation()).norm(), phase_offset, 2.0 * M_PI)
                           : std::numeric_limits<double>::quiet_NaN();
      r.reads.push_back(d);
      rounds.push_back(r);
    }
  }
  static Eigen::Isometry3d pose(double t) { return at(0.2 * t, 0.0, 1.0, M_PI / 2); }
  TagMapper::PoseLookup lookup() const {
    return [](const std::string&, double t) -> std::optional<Eigen::Isometry3d> { return pose(t); };
  }
};

TagMapperParams driveParams(ObservationModel observation) {
  TagMapperParams p;
  p.observation = observation;
  p.filter.dims = FilterDims::k2D;
  p.filter.fixed_height = 1.0;
  p.filter.particles = 4000;
  p.filter.init_range = 3.0;
  p.filter.moved_after = 0.0;
  p.kld.enabled = false;
  p.batch_rounds = 1;
  p.seed = 7;
  p.phase.track.max_baseline_time = 1.2;
  p.phase.track.min_baseline = 0.05;
  p.phase.spread_floor = 0.05;  // the hand-checked published covariances below
  return p;
}

// Weighted mean of |y| and x over the cloud.
Eigen::Vector2d foldedMean(const TagFilter& f) {
  const auto w = f.weights();
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int i = 0; i < f.size(); ++i) m += w[i] * Eigen::Vector2d(f.position(i).x(), std::abs(f.position(i).y()));
  return m;
}

}  // namespace

TEST(PhaseMapping, StraightDrivePhaseOnlyFindsRangeAndLeavesTheMirror) {
  const StraightDrive drive;
  TagMapper mapper(driveParams(ObservationModel::kPhase));
  mapper.setModel(test::nearFarModel(0.9f, 0.5f));
  for (const auto& r : drive.rounds) mapper.processRound(r, drive.lookup());
  // Reads are 2 cm apart: read i pairs with read i - 12 (1.2 s back) or the oldest kept; reads 1 and 2 are
  // closer than min_baseline (5 cm) to read 0, so reads 3..200 form the pairs.
  EXPECT_EQ(mapper.stats().phase_pairs, 198);
  EXPECT_GT(mapper.stats().resamplings, 0);
  const TagFilter* f = mapper.filter("E1");
  ASSERT_NE(f, nullptr);
  // Along the path and the distance from it: to a few cm.
  const Eigen::Vector2d folded = foldedMean(*f);
  EXPECT_NEAR(folded.x(), 2.0, 0.03);
  EXPECT_NEAR(folded.y(), 1.2, 0.03);
  // Phase alone cannot tell the two sides of the path apart: if both sides are kept the covariance says so
  // (y sd ~ 1.2 m); if resampling kept one side, it is one of the two mirror images.
  const auto est = mapper.estimates().at(0);
  const double sd_y = std::sqrt(est.covariance(1, 1));
  EXPECT_TRUE(sd_y > 1.0 || std::abs(std::abs(est.position.y()) - 1.2) < 0.03) << "sd_y " << sd_y;
}

TEST(PhaseMapping, StraightDriveRssPlusPhaseResolvesTheMirror) {
  // The model sees only in front of the antenna (+y here): behind it is the model's floor.
  const StraightDrive drive;
  TagMapper mapper(driveParams(ObservationModel::kRssPhase));
  mapper.setModel(test::nearFarModel(0.9f, 0.5f));
  for (const auto& r : drive.rounds) mapper.processRound(r, drive.lookup());
  const auto est = mapper.estimates().at(0);
  EXPECT_NEAR(est.position.x(), 2.0, 0.03);
  EXPECT_NEAR(est.position.y(), 1.2, 0.03);
  // The cloud's own sd: below 2 cm; published: that plus the 5 cm phase floor in quadrature.
  const Eigen::Matrix3d own = mapper.filter("E1")->cloudCovariance();
  EXPECT_LT(std::sqrt(own(0, 0)), 0.02);
  EXPECT_LT(std::sqrt(own(1, 1)), 0.02);
  EXPECT_NEAR(est.covariance(0, 0), own(0, 0) + 0.05 * 0.05, 1e-9);
  EXPECT_NEAR(est.covariance(1, 1), own(1, 1) + 0.05 * 0.05, 1e-9);
  // RSS alone on the same drive: decimetres (the model's cells are 1 m).
  TagMapper rss(driveParams(ObservationModel::kRss));
  rss.setModel(test::nearFarModel(0.9f, 0.5f));
  for (const auto& r : drive.rounds) rss.processRound(r, drive.lookup());
  EXPECT_GT((rss.estimates().at(0).position - drive.tag).head<2>().norm(), 0.1);
}

TEST(PhaseMapping, LearnedResidualModelDecidesHowMuchPhaseTells) {
  // The same exact-phase drive weighed by two learned models (phase/model_file). The reads carry no RSS, so
  // every pair takes the model's all-pairs value: R = 0.999 (sd 0.045 rad, as trusted as the constant
  // phase/noise) pins the tag to centimetres; R = 0.01 (sd 3.03 rad, kappa 0.02: a bin whose training pairs
  // pointed nowhere, far tags under multipath) leaves the RSS-only cloud of decimetres.
  const StraightDrive drive;
  const auto spread = [&](double overall) {
    const std::string path = rfid_core_test::tempPath("drive_phase_model_" + std::to_string(overall) + ".yaml");
    PhaseResidualModel({-80, -40}, {0.0, 1.0}, {overall}, {100}, overall).save(path, "test");
    TagMapperParams p = driveParams(ObservationModel::kRssPhase);
    p.phase.model_file = path;
    TagMapper mapper(p);
    mapper.setModel(test::nearFarModel(0.9f, 0.5f));
    for (const auto& r : drive.rounds) mapper.processRound(r, drive.lookup());
    EXPECT_EQ(mapper.stats().phase_pairs, 198);
    const Eigen::Matrix3d own = mapper.filter("E1")->cloudCovariance();
    return std::sqrt(own(0, 0) + own(1, 1));
  };
  EXPECT_LT(spread(0.999), 0.03);
  EXPECT_GT(spread(0.01), 0.15);
  // A missing file is refused when the mapper is made, not at the first pair.
  TagMapperParams p = driveParams(ObservationModel::kRssPhase);
  p.phase.model_file = rfid_core_test::tempPath("no_such_phase_model.yaml");
  EXPECT_THROW(TagMapper{p}, std::exception);
}

TEST(PhaseMapping, UnknownChannelOrPhaseFallsBackToRss) {
  // Frequency 0 (unknown channel) and NaN phase: no pair is formed and the map is the RSS-only map exactly.
  for (const bool unknown_channel : {true, false}) {
    const StraightDrive drive(unknown_channel ? 0.0 : kFrequency, /*with_phase=*/unknown_channel);
    TagMapper both(driveParams(ObservationModel::kRssPhase));
    TagMapper rss(driveParams(ObservationModel::kRss));
    both.setModel(test::nearFarModel(0.9f, 0.5f));
    rss.setModel(test::nearFarModel(0.9f, 0.5f));
    for (const auto& r : drive.rounds) {
      both.processRound(r, drive.lookup());
      rss.processRound(r, drive.lookup());
    }
    EXPECT_EQ(both.stats().phase_pairs, 0);
    EXPECT_EQ(both.stats().reads_phase_no_channel, unknown_channel ? 201 : 0);
    EXPECT_EQ(both.stats().reads_phase_nan, unknown_channel ? 0 : 201);
    const TagFilter* a = both.filter("E1");
    const TagFilter* b = rss.filter("E1");
    ASSERT_EQ(a->size(), b->size());
    EXPECT_EQ(a->weights(), b->weights());
    EXPECT_EQ((a->mean() - b->mean()).norm(), 0.0);
  }
}

TEST(PhaseMapping, PairsOfOneRoundShareTheWeight) {
  // Three reads of one (antenna, channel) in one round, each pairing with the same old read: they count as one.
  TagMapperParams p = driveParams(ObservationModel::kPhase);
  p.phase.weight = 0.6;
  p.filter.resample_ess = 0.0;  // compare the weights themselves
  TagMapper mapper(p);
  mapper.setModel(test::nearFarModel(0.9f, 0.5f));
  const StraightDrive drive;
  InventoryRound first = drive.rounds[0];
  mapper.processRound(first, drive.lookup());
  InventoryRound r = drive.rounds[5];
  r.reads = {drive.rounds[5].reads[0], drive.rounds[5].reads[0], drive.rounds[5].reads[0]};
  mapper.processRound(r, drive.lookup());
  EXPECT_EQ(mapper.stats().phase_pairs, 3);
  // Two mappers: one with the three pairs of weight 0.2 each, one with a single read of weight 0.6 -> same cloud.
  TagMapper single(p);
  single.setModel(test::nearFarModel(0.9f, 0.5f));
  single.processRound(first, drive.lookup());
  InventoryRound one = drive.rounds[5];
  single.processRound(one, drive.lookup());
  EXPECT_EQ(single.stats().phase_pairs, 1);
  const auto wa = mapper.filter("E1")->weights();
  const auto wb = single.filter("E1")->weights();
  ASSERT_EQ(wa.size(), wb.size());
  double max_diff = 0.0;
  for (std::size_t i = 0; i < wa.size(); ++i) max_diff = std::max(max_diff, std::abs(wa[i] - wb[i]));
  EXPECT_LT(max_diff, 1e-9);
}
