#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rfid_sensor_model/AntennaModelLearner.h"
#include "rfid_sensor_model/FingerprintModelLearner.h"
#include "rfid_sensor_model/HistogramKde.h"
#include "rfid_sensor_model/OdometryNoiseLearner.h"

using namespace rfid_sensor_model;

namespace {

// 4 x 3 x 1 cells of 1 m from the origin (a 3D model one cell high).
AntennaModelLearnerParams tinyParams() {
  AntennaModelLearnerParams p;
  p.grid.min_corner = {0.0, 0.0, 0.0};
  p.grid.cell_size = {1.0, 1.0, 1.0};
  p.grid.cells = {4, 3, 1};
  p.prior_strength = 2.0;
  p.rss_prior_strength = 3.0;
  p.min_rss_std = 0.5;
  return p;
}

void addTinyLog(AntennaModelLearner& l) {
  // Cell (1, 1): three detections at -50, -52, -54 dBm and one miss. Cell (0, 0): one miss.
  EXPECT_TRUE(l.add({1.5, 1.5, 0.5}, true, -50.0));
  EXPECT_TRUE(l.add({1.2, 1.9, 0.1}, true, -52.0));
  EXPECT_TRUE(l.add({1.8, 1.1, 0.9}, true, -54.0));
  EXPECT_TRUE(l.add({1.5, 1.5, 0.5}, false, NAN));
  EXPECT_TRUE(l.add({0.5, 0.5, 0.5}, false, NAN));
  EXPECT_FALSE(l.add({0.5, 0.5, 1.5}, true, -40.0));  // above the grid: not counted
}

int cell(int ix, int iy) { return ix + 4 * iy; }

double normalPdf(double x, double mu, double sigma) {
  return std::exp(-0.5 * (x - mu) * (x - mu) / (sigma * sigma)) / (sigma * std::sqrt(2.0 * M_PI));
}

}  // namespace

TEST(AntennaModelLearner, CountsAndShrinksTowardsNeighbourhood) {
  AntennaModelLearner l(tinyParams());
  addTinyLog(l);
  EXPECT_EQ(l.observations(), 5);
  EXPECT_EQ(l.detections(), 3);
  EXPECT_EQ(l.outsideGrid(), 1);
  const AntennaModelCounts counts = l.counts();
  EXPECT_EQ(counts.detections[cell(1, 1)], 3);
  EXPECT_EQ(counts.observations[cell(1, 1)], 4);
  EXPECT_EQ(counts.observations[cell(0, 0)], 1);

  const AntennaModel m = l.learn();
  // (1,1): neighbourhood rate 3/5, p = (3 + 2 * 0.6) / (4 + 2) = 0.7
  EXPECT_NEAR(m.pDetect()[cell(1, 1)], 0.7, 1e-6);
  // (0,0): neighbourhood (0..1, 0..1) holds the same 3 of 5, p = (0 + 1.2) / (1 + 2) = 0.4
  EXPECT_NEAR(m.pDetect()[cell(0, 0)], 0.4, 1e-6);
  // (2,1): never observed, neighbourhood (1..3, 0..2) has 3 of 4: p = 2 * 0.75 / 2 = 0.75
  EXPECT_NEAR(m.pDetect()[cell(2, 1)], 0.75, 1e-6);
  // (3,1): nothing observed nearby: 0, which the lookup floors.
  EXPECT_EQ(m.pDetect()[cell(3, 1)], 0.0f);
  EXPECT_DOUBLE_EQ(m.detectionProbability(cell(3, 1)), m.floorProbability());
  // RSS of (1,1): mean -52, ML variance 8/3 (prior = the same samples, so shrinkage keeps them).
  EXPECT_NEAR(m.rssMean()[cell(1, 1)], -52.0, 1e-5);
  EXPECT_NEAR(m.rssStd()[cell(1, 1)], std::sqrt(8.0 / 3.0), 1e-5);
  EXPECT_EQ(m.info().observations, 5);
}

TEST(AntennaModelLearner, WithoutPriorTheRatesAreRawCounts) {
  AntennaModelLearnerParams p = tinyParams();
  p.prior_strength = 0.0;
  p.rss_prior_strength = 0.0;
  p.min_rss_std = 2.0;
  p.type = ModelType::kDetection;
  AntennaModelLearner l(p);
  addTinyLog(l);
  const AntennaModel m = l.learn();
  EXPECT_NEAR(m.pDetect()[cell(1, 1)], 0.75, 1e-7);
  EXPECT_EQ(m.pDetect()[cell(0, 0)], 0.0f);
  EXPECT_EQ(m.pDetect()[cell(2, 1)], 0.0f);
  EXPECT_TRUE(m.rssMean().empty());
}

TEST(AntennaModelLearner, RssStdHasAFloorAndSparseCellsBorrowTheirMean) {
  AntennaModelLearnerParams p = tinyParams();
  p.min_rss_std = 2.0;
  AntennaModelLearner l(p);
  addTinyLog(l);
  l.add({3.5, 2.5, 0.5}, true, -70.0);  // a lone detection at (3, 2), far from (1, 1)
  const AntennaModel m = l.learn();
  EXPECT_NEAR(m.rssStd()[cell(1, 1)], 2.0, 1e-6);
  // (3,2) has one sample; its neighbourhood (2..3, 1..2) pools only that one (< 2): prior = global
  // statistics of all 4 RSS values: mean -56.5. Shrunk: (1 * -70 + 3 * -56.5) / 4 = -59.875.
  EXPECT_NEAR(m.rssMean()[cell(3, 2)], -59.875, 1e-4);
}

TEST(AntennaModelLearner, TwoDimensionalModelPoolsHeights) {
  AntennaModelLearnerParams p = AntennaModelLearnerParams::defaults2D();
  p.prior_strength = 0.0;
  AntennaModelLearner l(p);
  l.add({1.1, 0.1, -1.9}, true, -60.0);
  l.add({1.1, 0.1, 7.0}, false, NAN);
  const AntennaModel m = l.learn();
  EXPECT_EQ(m.dims(), ModelDims::k2D);
  EXPECT_NEAR(m.detectionProbability(m.cellIndex({1.1, 0.1, 0.0})), 0.5, 1e-7);
}

TEST(AntennaModelLearner, RejectsBadParamsAndEmptyLogs) {
  AntennaModelLearnerParams p = tinyParams();
  p.prior_strength = -1.0;
  EXPECT_THROW(AntennaModelLearner{p}, std::invalid_argument);
  p = tinyParams();
  p.min_rss_std = 0.0;
  EXPECT_THROW(AntennaModelLearner{p}, std::invalid_argument);
  AntennaModelLearner empty(tinyParams());
  EXPECT_THROW(empty.learn(), std::runtime_error);
  AntennaModelLearner no_rss(tinyParams());
  no_rss.add({0.5, 0.5, 0.5}, false, NAN);
  EXPECT_THROW(no_rss.learn(), std::runtime_error);  // combined model without any RSS
}

TEST(HistogramKde, MatchesTheClosedFormForNormalSamples) {
  // The expected KDE of N(5, 1) samples with a Gaussian kernel of width h is N(5, 1 + h^2).
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(5.0, 1.0);
  HistogramKde kde(0.005, 4000);
  const int n = 100000;
  for (int i = 0; i < n; ++i) kde.add(normal(rng));
  EXPECT_NEAR(kde.mean(), 5.0, 0.02);
  EXPECT_NEAR(kde.stddev(), 1.0, 0.02);
  const double h = kde.normalReferenceBandwidth();
  EXPECT_NEAR(h, 1.06 * kde.stddev() * std::pow(n, -0.2), 1e-12);
  std::vector<double> at;
  for (double x = 0.0; x <= 20.0; x += 0.01) at.push_back(x);
  const std::vector<double> f = kde.density(at, h);
  double integral = 0.0;
  for (std::size_t i = 1; i < at.size(); ++i) integral += 0.5 * (f[i] + f[i - 1]) * 0.01;
  EXPECT_NEAR(integral, 1.0, 1e-3);
  for (double x : {3.0, 4.0, 5.0, 6.0, 7.0}) {
    const double estimate = f[static_cast<std::size_t>(std::lround(x / 0.01))];
    EXPECT_NEAR(estimate, normalPdf(x, 5.0, std::sqrt(1.0 + h * h)), 0.012) << "x = " << x;
  }
}

TEST(HistogramKde, ReflectionKeepsTheMassOfDistancesNearZero) {
  // Exponential(1) samples: f(0) = 1. A reflected Gaussian KDE has E f(0) = 1 - 2 h / sqrt(2 pi);
  // without reflection it would be about one half.
  std::mt19937 rng(3);
  std::exponential_distribution<double> expo(1.0);
  HistogramKde kde(0.002, 20000);
  for (int i = 0; i < 100000; ++i) kde.add(expo(rng));
  const double h = 0.1;
  const std::vector<double> f = kde.density({0.0, 1.0, 2.0}, h);
  EXPECT_NEAR(f[0], 1.0 - 2.0 * h / std::sqrt(2.0 * M_PI), 0.03);
  EXPECT_NEAR(f[1], std::exp(-1.0), 0.02);
  EXPECT_NEAR(f[2], std::exp(-2.0), 0.01);
}

namespace {
TagAntennaKey key(int tag, int antenna) { return makeTagAntennaKey(tag, antenna); }
}  // namespace

TEST(FingerprintModelLearner, CountsPairsByEquAndNormalizesBayes) {
  FingerprintModelLearnerParams params;
  params.k_max = 2;
  params.distance_step = 0.1;
  FingerprintModelLearner l(params);
  Fingerprint f0, f1, f2, f3;
  f0.keys = {key(1, 0), key(2, 0), key(3, 0), key(9, 1)};
  f1.keys = {key(2, 0), key(1, 0), key(4, 1), key(9, 1)};  // shares 1/0, 2/0, 9/1 with f0: 3 -> pooled in k = 2
  f2.keys = {key(1, 0), key(5, 1)};                        // shares 1/0 with f0 and f1
  l.add(f0, {0.0, 0.0});
  l.add(f1, {1.0, 0.0});
  l.add(f2, {0.0, 2.0});
  l.add(f3, {10.0, 0.0});  // empty fingerprint: k = 0 with everything
  const FingerprintModelLearning r = l.learn();
  // Pairs: (0,1) d=1 k=3->2; (0,2) d=2 k=1; (1,2) d=sqrt5 k=1; (0,3) d=10, (1,3) d=9, (2,3) d=sqrt104: k=0.
  EXPECT_EQ(r.pair_counts, (std::vector<long long>{3, 2, 1}));
  EXPECT_NEAR(r.prior[0], 0.5, 1e-12);
  EXPECT_NEAR(r.prior[1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.prior[2], 1.0 / 6.0, 1e-12);
  EXPECT_EQ(r.model.info().pairs, 6);
  EXPECT_DOUBLE_EQ(r.model.info().keys_per_round, (4 + 4 + 2 + 0) / 4.0);  // what a round held in training
  EXPECT_EQ(r.model.kMax(), 2);
  EXPECT_NEAR(r.model.maxDistance(), 10.1, 0.1);
  for (int c = 0; c < r.model.distanceBins(); ++c) {
    double sum = 0.0;
    for (int k = 0; k <= 2; ++k) sum += r.model.table()[k * r.model.distanceBins() + c];
    ASSERT_NEAR(sum, 1.0, 1e-9) << "column " << c;
  }
  // Far apart nothing is shared; close together many tags are.
  EXPECT_GT(r.model.likelihood(0, 9.5), 0.9);
  EXPECT_GT(r.model.likelihood(2, 0.5), r.model.likelihood(2, 9.5));
  EXPECT_GT(r.model.likelihood(5, 1.0), r.model.likelihood(0, 1.0));  // k = 5 reads the pooled row
}

TEST(FingerprintModel, JaccardRowBinsSharedOverUnion) {
  // J = shared / (a + b - shared); row 0 only for J = 0, else ceil(J * bins).
  EXPECT_EQ(FingerprintModel::jaccardRow(0, 10, 10, 20), 0);
  EXPECT_EQ(FingerprintModel::jaccardRow(10, 10, 10, 20), 20);  // identical rounds: J = 1
  EXPECT_EQ(FingerprintModel::jaccardRow(5, 10, 10, 20), 7);    // 5 / 15 = 0.333 -> ceil(6.67) = 7
  EXPECT_EQ(FingerprintModel::jaccardRow(5, 10, 15, 20), 5);    // 5 / 20 = 0.25 exactly -> 5, not 6
  EXPECT_EQ(FingerprintModel::jaccardRow(1, 40, 40, 20), 1);    // 1 / 79: the smallest J > 0 is row 1
  EXPECT_EQ(FingerprintModel::jaccardRow(3, 0, 0, 20), 0);      // no union: nothing to compare
}

TEST(FingerprintModelLearner, JaccardTablesOverPairsAndOverTags) {
  FingerprintModelLearnerParams params;
  params.k_max = 2;
  params.distance_step = 0.1;
  params.jaccard_bins = 2;
  FingerprintModelLearner l(params);
  Fingerprint f0, f1, f2;
  f0.keys = {key(1, 0), key(2, 0)};
  f1.keys = {key(1, 1), key(2, 1)};  // the same tags, by the other antenna: EQU 0, tag Jaccard 1
  f2.keys = {key(1, 0), key(3, 0)};  // shares 1/0 with f0 (J = 1/3), tag 1 with f1 (J = 1/3)
  l.add(f0, {0.0, 0.0});
  l.add(f1, {0.5, 0.0});
  l.add(f2, {3.0, 0.0});
  const FingerprintModelLearning r = l.learn();
  ASSERT_TRUE(r.model.jaccard() && r.model.tagJaccard());
  EXPECT_EQ(r.model.jaccard()->kMax(), 2);
  EXPECT_EQ(r.model.tagJaccard()->distanceBins(), r.model.distanceBins());
  // Rows sum to 1 at every distance (Bayes over the rows' mixture).
  for (const auto* m : {r.model.jaccard().get(), r.model.tagJaccard().get()}) {
    for (int c = 0; c < m->distanceBins(); ++c) {
      double sum = 0.0;
      for (int k = 0; k <= 2; ++k) sum += m->table()[k * m->distanceBins() + c];
      ASSERT_NEAR(sum, 1.0, 1e-9);
    }
  }
  // Pairs by tag Jaccard: (0,1) d = 0.5 J = 1 -> row 2; (0,2) d = 3 J = 1/3 -> row 1; (1,2) d = 2.5 row 1.
  // By tag/antenna Jaccard (0,1) is row 0. So at 0.5 m row 2 dominates over tags, row 0 over pairs.
  EXPECT_GT(r.model.tagJaccard()->likelihood(2, 0.5), 0.5);
  EXPECT_GT(r.model.jaccard()->likelihood(0, 0.5), 0.5);
  params.jaccard_bins = 0;  // the paper's table only
  FingerprintModelLearner paper(params);
  paper.add(f0, {0.0, 0.0});
  paper.add(f1, {0.5, 0.0});
  EXPECT_FALSE(paper.learn().model.jaccard());
}

TEST(OdometryNoiseLearner, RecoversTheNoiseOfASimulatedDrive) {
  // A drive of 0.2 m steps with a 0.3 rad turn every 10th step; the odometry's heading increment errs by
  // N(0, (0.05 |dθ| + 0.02 d)^2) and its translation by N(0, (0.015 d)^2) per axis.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  OdometryNoiseLearner l;
  Eigen::Vector3d truth(0, 0, 0), odom(0, 0, 0);
  for (int i = 0; i < 4000; ++i) {
    l.add(truth, odom);
    const double d = 0.2, turn = i % 10 == 0 ? 0.3 : 0.0;
    const double heading_error = (0.05 * turn + 0.02 * d) * unit(rng);
    const double ex = 0.015 * d * unit(rng), ey = 0.015 * d * unit(rng);
    // Truth moves by (d, 0, turn) in its frame; odometry reports (d - ex, -ey, turn - heading_error).
    const auto move = [](Eigen::Vector3d& p, double dx, double dy, double dth) {
      p += Eigen::Vector3d(std::cos(p.z()) * dx - std::sin(p.z()) * dy, std::sin(p.z()) * dx + std::cos(p.z()) * dy, dth);
    };
    move(truth, d, 0.0, turn);
    move(odom, d - ex, -ey, turn - heading_error);
  }
  const OdometryNoise n = l.learn(1);
  EXPECT_TRUE(n.known);
  EXPECT_EQ(n.steps, 3999);
  EXPECT_NEAR(n.rot_per_rot, 0.05, 0.01);
  EXPECT_NEAR(n.rot_per_trans, 0.02, 0.002);
  EXPECT_NEAR(n.trans_per_trans, 0.015, 0.0015);
  EXPECT_LT(n.trans_per_rot, 0.002);
  // White noise: longer windows agree with single steps.
  EXPECT_NEAR(l.learn(64).rot_per_trans, 0.02, 0.003);
  OdometryNoiseLearner few;
  few.add(truth, odom);
  EXPECT_THROW(few.learn(8), std::runtime_error);
}

TEST(OdometryNoiseLearner, LongWindowsSeeASystematicTurn) {
  // Heading errs by a constant 0.004 rad per 0.2 m step (a curvature bias) plus tiny white noise: single
  // steps call it 0.02 rad/m of noise, windows of 64 steps see the drift grow linearly and ask for more.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  OdometryNoiseLearner l;
  Eigen::Vector3d truth(0, 0, 0), odom(0, 0, 0);
  for (int i = 0; i < 2000; ++i) {
    l.add(truth, odom);
    truth += Eigen::Vector3d(0.2 * std::cos(truth.z()), 0.2 * std::sin(truth.z()), 0.0);
    odom += Eigen::Vector3d(0.2 * std::cos(odom.z()), 0.2 * std::sin(odom.z()), -0.004 - 1e-4 * unit(rng));
  }
  const double single = l.learn(1).rot_per_trans, windows = l.learn(64).rot_per_trans;
  EXPECT_NEAR(single, 0.02, 0.002);
  EXPECT_GT(windows, 2.0 * single);
}

TEST(FingerprintModelLearner, BinnedTableMatchesDirectKde) {
  // Fingerprints along a 30 m line: tag t is seen by antenna 0 within 2 m of x = t.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  std::bernoulli_distribution read(0.7);
  FingerprintModelLearnerParams params;
  params.k_max = 4;
  FingerprintModelLearner l(params);
  std::vector<Fingerprint> fs;
  std::vector<Eigen::Vector2d> xs;
  for (int i = 0; i < 400; ++i) {
    const double x = u(rng);
    Fingerprint f;
    for (int t = 0; t <= 30; ++t) {
      if (std::abs(x - t) < 2.0 && read(rng)) f.keys.push_back(key(t, 0));
    }
    f.normalize();
    fs.push_back(f);
    xs.emplace_back(x, 0.5 * u(rng) / 30.0);
    l.add(f, xs.back());
  }
  const FingerprintModelLearning r = l.learn();
  std::vector<std::vector<double>> by_k(5);
  for (std::size_t i = 0; i < fs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) by_k[std::min(equ(fs[i], fs[j]), 4)].push_back((xs[i] - xs[j]).norm());
  }
  for (double d : {0.0, 0.5, 1.5, 3.0, 10.0}) {
    std::vector<double> weighted(5, 0.0);
    double evidence = 0.0;
    for (int k = 0; k <= 4; ++k) {
      const double h = r.bandwidths[k];
      double f = 0.0;
      for (double s : by_k[k]) f += normalPdf(d, s, h) + normalPdf(d, -s, h);
      weighted[k] = f / by_k[k].size() * by_k[k].size() / (fs.size() * (fs.size() - 1) / 2.0);
      evidence += weighted[k];
    }
    for (int k = 0; k <= 4; ++k) {
      EXPECT_NEAR(r.model.likelihood(k, d), std::max(weighted[k] / evidence, FingerprintModel::kLikelihoodFloor),
                  2e-3) << "k = " << k << " d = " << d;
    }
  }
}

TEST(FingerprintModelLearner, RejectsBadInput) {
  FingerprintModelLearnerParams p;
  p.k_max = 0;
  EXPECT_THROW(FingerprintModelLearner{p}, std::invalid_argument);
  p = {};
  p.histogram_bin = 1.0;  // coarser than the table step
  EXPECT_THROW(FingerprintModelLearner{p}, std::invalid_argument);
  FingerprintModelLearner l;
  l.add(Fingerprint{}, {0.0, 0.0});
  EXPECT_THROW(l.learn(), std::runtime_error);
  l.add(Fingerprint{}, {0.0, 0.0});
  EXPECT_THROW(l.learn(), std::runtime_error);  // all at one position
}
