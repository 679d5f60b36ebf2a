#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "TestModels.h"
#include "rfid_tag_mapper/TagFilter.h"

using namespace rfid_tag_mapper;

namespace {

TagFilterParams params3D() {
  TagFilterParams p;
  p.dims = FilterDims::k3D;
  p.particles = 2000;
  p.compact_enabled = false;  // the particle filter itself; compact Gaussians are tested on their own
  return p;
}

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace

TEST(TagFilter, SingleDetectionMatchesHandComputedWeights) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  TagFilter f(params3D(), 1);
  // near cell (p 0.8), far cell (p 0.2), outside the grid (floor 1e-3); prior weights 1 : 2 : 1.
  f.setParticles({{0.5, 0.0, 0.0}, {2.5, 0.0, 0.0}, {10.0, 0.0, 0.0}}, {1.0, 2.0, 1.0});
  f.processRound({DetectionInput{&table, pose(0, 0, 0), -60.0}}, {}, nullptr);
  const auto w = f.weights();
  const double sum = 0.8 * 1 + 0.2 * 2 + 1e-3 * 1;
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[0], 0.8 / sum, 1e-6);
  EXPECT_NEAR(w[1], 0.4 / sum, 1e-6);
  EXPECT_NEAR(w[2], 1e-3 / sum, 1e-6);
  EXPECT_EQ(f.detections(), 1);
}

TEST(TagFilter, ParticlesAreTransformedIntoTheAntennaFrame) {
  CellLikelihoodTable table(test::nearFarModel(0.9f, 0.3f));
  TagFilter f(params3D(), 1);
  // Antenna at (1, 1, 0) looking along +y: map (1, 1.5) is 0.5 m ahead (near), (1, 3.5) is 2.5 m (far),
  // (1.5, 1.5) is 0.5 m to its right (y = -0.5, still near), (1, 0.5) is behind it (outside).
  f.setParticles({{1, 1.5, 0}, {1, 3.5, 0}, {1.5, 1.5, 0}, {1, 0.5, 0}}, {1, 1, 1, 1});
  f.applyLogLikelihood(table.model(), pose(1, 1, 0, M_PI / 2), table.detection(NAN)->data());
  const auto w = f.weights();
  const double sum = 0.9 + 0.3 + 0.9 + 1e-3;
  EXPECT_NEAR(w[0], 0.9 / sum, 1e-6);
  EXPECT_NEAR(w[1], 0.3 / sum, 1e-6);
  EXPECT_NEAR(w[2], 0.9 / sum, 1e-6);
  EXPECT_NEAR(w[3], 1e-3 / sum, 1e-6);
}

TEST(TagFilter, CombinedModelMultipliesRssDensityAndDetectionRate) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f, true));
  TagFilter f(params3D(), 1);
  f.setParticles({{0.5, 0.0, 0.0}, {2.5, 0.0, 0.0}}, {1.0, 1.0});
  // RSS -52: near cells N(-50, 2) -> density exp(-0.5) / (2 sqrt(2 pi)); far cells N(-70, 2) -> z = 9, below
  // the floor density 1e-3.
  f.processRound({DetectionInput{&table, pose(0, 0, 0), -52.0}}, {}, nullptr);
  const double near = 0.8 * std::exp(-0.5) / (2.0 * std::sqrt(2.0 * M_PI));
  const double far = 0.2 * 1e-3;
  const auto w = f.weights();
  EXPECT_NEAR(w[0], near / (near + far), 1e-6);
  EXPECT_NEAR(w[1], far / (near + far), 1e-6);
}

TEST(TagFilter, NonDetectionMultipliesByOneMinusDetectionRate) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.3f));
  TagFilter f(params3D(), 1);
  f.setParticles({{0.5, 0.0, 0.0}, {2.5, 0.0, 0.0}}, {1.0, 1.0});
  f.applyLogLikelihood(table.model(), pose(0, 0, 0), table.miss().data());
  const auto w = f.weights();
  EXPECT_NEAR(w[0], 0.2 / 0.9, 1e-6);
  EXPECT_NEAR(w[1], 0.7 / 0.9, 1e-6);
}

TEST(TagFilter, WeightedMeanAndCovariance) {
  TagFilter f(params3D(), 1);
  f.setParticles({{0.0, 1.0, 0.5}, {2.0, 1.0, 1.5}}, {1.0, 3.0});
  // Log-weights are floats: 1e-7 relative.
  EXPECT_NEAR(f.mean().x(), 1.5, 1e-6);
  EXPECT_NEAR(f.mean().y(), 1.0, 1e-6);
  EXPECT_NEAR(f.mean().z(), 1.25, 1e-6);
  // Var x = 0.25 * 1.5^2 + 0.75 * 0.5^2 = 0.75; z = x / 2 so Var z = 0.1875, Cov xz = 0.375.
  EXPECT_NEAR(f.covariance()(0, 0), 0.75, 1e-6);
  EXPECT_NEAR(f.covariance()(2, 2), 0.1875, 1e-6);
  EXPECT_NEAR(f.covariance()(0, 2), 0.375, 1e-6);
  EXPECT_NEAR(f.covariance()(1, 1), 0.0, 1e-9);
}

TEST(TagFilter, VarianceOfACollapsedCloudIsNeverNegative) {
  // All weight on one point A, far from the cloud's origin (a second point B with negligible weight keeps
  // the box wide): the variance E[q²] − E[q]² at A is 0 up to rounding, which is negative for some weight
  // sets (−1.9e-15 seen in a node run) unless the diagonal is clamped. It must come out >= 0 for all.
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 20 + trial;
    std::vector<Eigen::Vector3d> positions(n, Eigen::Vector3d(3.3 + 0.013 * trial, -7.1, 1.9));
    std::vector<double> weights(n);
    for (int i = 0; i < n; ++i) weights[i] = 1.0 + 0.9 * std::sin(0.37 * i + trial);
    positions.emplace_back(-2.0, 4.0, 0.0);
    weights.push_back(1e-200);
    TagFilter f(params3D(), 1);
    f.setParticles(positions, weights);
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(f.covariance()(d, d), 0.0) << "trial " << trial << ", axis " << d;
      EXPECT_LT(f.covariance()(d, d), 1e-9);
    }
  }
}

TEST(TagFilter, ThousandsOfUpdatesNeitherUnderflowNorLoseTheTag) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  TagFilter f(params3D(), 1);
  f.setParticles({{0.5, 0.0, 0.0}, {2.5, 0.0, 0.0}}, {1.0, 1.0});
  // Linear weights would be 0.8^5000 and 0.2^5000: both underflow double.
  for (int i = 0; i < 5000; ++i) f.applyLogLikelihood(table.model(), pose(0, 0, 0), table.detection(NAN)->data());
  auto w = f.weights();
  EXPECT_NEAR(w[0], 1.0, 1e-12);
  EXPECT_NEAR(f.mean().x(), 0.5, 1e-9);
  // 5000 updates in which every particle is outside the grid keep the weights equal, not NaN.
  TagFilter g(params3D(), 1);
  g.setParticles({{20.0, 0.0, 0.0}, {30.0, 0.0, 0.0}}, {1.0, 1.0});
  for (int i = 0; i < 5000; ++i) g.applyLogLikelihood(table.model(), pose(0, 0, 0), table.detection(NAN)->data());
  w = g.weights();
  EXPECT_NEAR(w[0], 0.5, 1e-6);
  EXPECT_NEAR(w[1], 0.5, 1e-6);
  EXPECT_NEAR(g.mean().x(), 25.0, 1e-6);
}

TEST(TagFilter, CollapsedCloudIsReinitialisedAroundTheAntenna) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  TagFilterParams p = params3D();
  p.collapse_detections = 3;
  p.init_range = 3.0;
  p.rss_resample_ess = 0.0;  // the re-initialised cloud as drawn (each detection here is a whole observation)
  TagFilter f(p, 1);
  f.setParticles({{20.0, 0.0, 1.0}, {30.0, 0.0, 1.0}}, {1.0, 1.0});
  const DetectionInput far_away{&table, pose(0, 0, 1), NAN};
  EXPECT_FALSE(f.processRound({far_away}, {}, nullptr).reinitialized);
  EXPECT_FALSE(f.processRound({far_away}, {}, nullptr).reinitialized);
  const auto r = f.processRound({far_away}, {}, nullptr);
  EXPECT_TRUE(r.reinitialized);
  EXPECT_EQ(f.size(), p.particles);
  for (int i = 0; i < f.size(); ++i) EXPECT_LE(f.position(i).head<2>().norm(), 3.0 + 1e-3);
  EXPECT_EQ(f.detections(), 3);
}

TEST(TagFilter, UniformInitialisationRespectsRangeAndHeights) {
  TagFilterParams p = params3D();
  p.z_min = 0.0;
  p.z_max = 2.4;
  p.z_levels = 13;
  p.particles = 13000;
  TagFilter f(p, 3);
  f.initializeUniform({5.0, -2.0, 0.7}, 4.0);
  std::set<int> levels;
  for (int i = 0; i < f.size(); ++i) {
    const Eigen::Vector3d q = f.position(i);
    EXPECT_LE(std::hypot(q.x() - 5.0, q.y() + 2.0), 4.0 + 1e-3);
    levels.insert(static_cast<int>(std::lround(q.z() * 10.0)));
  }
  EXPECT_EQ(levels.size(), 13u);  // 0.0, 0.2, ... 2.4
  EXPECT_EQ(*levels.begin(), 0);
  EXPECT_EQ(*levels.rbegin(), 24);

  TagFilterParams p2;
  p2.compact_enabled = false;
  p2.dims = FilterDims::k2D;
  p2.particles = 1000;
  p2.fixed_height = 1.0;
  TagFilter g(p2, 3);
  g.initializeUniform({0.0, 0.0, 0.3}, 2.0);
  for (int i = 0; i < g.size(); ++i) EXPECT_DOUBLE_EQ(g.position(i).z(), 1.0);
  EXPECT_NEAR(g.mean().norm(), 1.0, 0.1);  // centred in x/y at the antenna, z fixed at 1
  EXPECT_LE(g.memoryBytes(), 8u * 1000u + sizeof(TagFilter));
}

TEST(TagFilter, KldKeepsTheSelectedParticlesWithTheirWeights) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  TagFilterParams p = params3D();
  p.particles = 20000;
  p.rss_resample_ess = 0.0;  // KLD alone (resampling would reset the weights it keeps)
  TagFilter f(p, 5);
  f.initializeUniform({0.0, 0.0, 0.0}, 3.0);
  KldParams kp;
  kp.k_min = 500;
  KldSampler kld(kp);
  const auto r = f.processRound({DetectionInput{&table, pose(0, 0, 0), NAN}}, {}, &kld);
  EXPECT_EQ(r.detections, 1);
  EXPECT_LT(f.size(), 20000);
  EXPECT_GE(f.size(), 500);
  // Kept particles keep their likelihood ratio: near-cell particles outweigh far-cell ones 4 : 1.
  double w_near = -1, w_far = -1;
  const auto w = f.weights();
  for (int i = 0; i < f.size(); ++i) {
    const double x = f.position(i).x();
    const bool inside = std::abs(f.position(i).y()) < 2.0 && std::abs(f.position(i).z()) < 2.0;
    if (inside && x > 0.1 && x < 1.9) w_near = w[i];
    if (inside && x > 2.1 && x < 3.0) w_far = w[i];
  }
  ASSERT_GT(w_near, 0);
  ASSERT_GT(w_far, 0);
  EXPECT_NEAR(w_near / w_far, 4.0, 1e-4);
}

TEST(TagFilter, CompactGaussianReExpandsOnlyWhenDetectionsDisagree) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  TagFilterParams p = params3D();
  p.disagree_p_detect = 0.05;
  p.expand_after = 2;
  p.expand_particles = 500;
  TagFilter f(p, 5);
  f.makeCompact({1.0, 0.0, 0.0}, 0.01 * Eigen::Matrix3d::Identity());
  EXPECT_TRUE(f.compact());
  EXPECT_EQ(f.size(), 0);
  const DetectionInput agree{&table, pose(0, 0, 0), NAN};    // mean 1 m ahead: p(d) = 0.8
  const DetectionInput disagree{&table, pose(9, 9, 0), NAN};  // mean outside the grid: floor 1e-3
  EXPECT_FALSE(f.processRound({agree}, {}, nullptr).expanded);
  EXPECT_FALSE(f.processRound({disagree}, {}, nullptr).expanded);
  EXPECT_FALSE(f.processRound({agree}, {}, nullptr).expanded);  // the streak restarts
  EXPECT_FALSE(f.processRound({disagree}, {}, nullptr).expanded);
  EXPECT_TRUE(f.processRound({disagree}, {}, nullptr).expanded);
  EXPECT_FALSE(f.compact());
  EXPECT_EQ(f.size(), 500);
  EXPECT_EQ(f.detections(), 5);
}

TEST(TagFilter, FastCellIndexingAgreesWithTheModel) {
  // Particles on a 1 mm lattice, a rotated antenna: every particle's update must use the cell that
  // AntennaModel::cellIndex gives (a cell-specific likelihood makes any disagreement visible).
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(-1.0, -2.0, -1.5);
  grid.cell_size = Eigen::Vector3d(0.3, 0.25, 0.2);
  grid.cells = Eigen::Vector3i(10, 16, 15);
  std::vector<float> p(grid.cells.prod());
  for (std::size_t c = 0; c < p.size(); ++c) p[c] = 0.01f + 0.98f * static_cast<float>((c * 7919) % 1000) / 1000.0f;
  auto model = std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::ModelDims::k3D,
      rfid_sensor_model::ModelType::kDetection, grid, p, std::vector<float>{}, std::vector<float>{});
  CellLikelihoodTable table(model);
  SplitMix64 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<Eigen::Vector3d> pos(3000);
  for (auto& q : pos) q = Eigen::Vector3d(std::round(u(rng) * 1000) / 1000, std::round(u(rng) * 1000) / 1000,
                                          std::round((u(rng) + 3.0) / 2.0 * 1000) / 1000);
  TagFilter f(params3D(), 1);
  f.setParticles(pos, std::vector<double>(pos.size(), 1.0));
  Eigen::Isometry3d antenna = pose(0.2, -0.4, 1.1, 0.7);
  antenna.linear() = antenna.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  f.applyLogLikelihood(*model, antenna, table.detection(NAN)->data());
  const auto w = f.weights();
  int compared = 0;
  for (int i = 0; i < f.size(); ++i) {
    const Eigen::Vector3d delta = antenna.inverse() * f.position(i);
    const Eigen::Vector3d cellf = (delta - grid.min_corner).cwiseQuotient(grid.cell_size);
    const Eigen::Vector3d frac = cellf - cellf.array().floor().matrix();
    if ((frac.array() < 1e-4).any() || (frac.array() > 1 - 1e-4).any()) continue;  // float vs double at a face
    const double expected = model->detectionProbability(model->cellIndex(delta));
    ASSERT_NEAR(w[i] / w[0], expected / model->detectionProbability(model->cellIndex(antenna.inverse() * f.position(0))), 1e-4) << i;
    ++compared;
  }
  EXPECT_GT(compared, 2900);
}

TEST(TagFilter, LikelihoodExponentTempersTheUpdate) {
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f), 512, 0.5);
  TagFilter f(params3D(), 1);
  f.setParticles({{0.5, 0.0, 0.0}, {2.5, 0.0, 0.0}}, {1.0, 1.0});
  f.processRound({DetectionInput{&table, pose(0, 0, 0), NAN}}, {}, nullptr);
  const auto w = f.weights();
  // p^0.5: sqrt(0.8) : sqrt(0.2) = 2 : 1.
  EXPECT_NEAR(w[0], 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(w[1], 1.0 / 3.0, 1e-6);
  EXPECT_THROW(CellLikelihoodTable(test::nearFarModel(0.8f, 0.2f), 512, 0.0), std::invalid_argument);
}

TEST(TagFilter, DormantCloudKeepsItsMeanAndCovarianceAndWakesAtADetection) {
  TagFilterParams p = params3D();
  p.dormant_particles = 256;
  p.expand_particles = 3000;
  TagFilter f(p, 5);
  const Eigen::Vector3d mean(1.0, 2.0, 1.2);
  const Eigen::Vector3d sd(0.3, 0.2, 0.1);
  f.initializeGaussian(mean, Eigen::Matrix3d(sd.cwiseProduct(sd).asDiagonal()), 20000);
  const Eigen::Vector3d m0 = f.mean();
  const Eigen::Matrix3d c0 = f.cloudCovariance();
  ASSERT_TRUE(f.makeDormant());
  EXPECT_TRUE(f.dormant());
  EXPECT_FALSE(f.makeDormant());  // already thinned
  EXPECT_EQ(f.size(), 256);
  // int16 x, y, z and a float log-weight per particle, nothing held back: 256 * 10 bytes.
  EXPECT_EQ(f.memoryBytes(), sizeof(TagFilter) + 256u * 10u);
  for (double w : f.weights()) EXPECT_DOUBLE_EQ(w, 1.0 / 256);
  // 256 draws: the mean within 4 standard errors (sd / 16), each variance within 35 % (4 x sqrt(2 / 255)).
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(f.mean()[d], m0[d], sd[d] / 4) << d;
    EXPECT_NEAR(f.cloudCovariance()(d, d) / c0(d, d), 1.0, 0.35) << d;
  }
  // A detection wakes it: drawn back up to expand_particles before the update (no KLD here).
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  const TagRoundReport r = f.processRound({DetectionInput{&table, pose(0, 0, 0), NAN}}, {}, nullptr);
  EXPECT_TRUE(r.woken);
  EXPECT_FALSE(f.dormant());
  EXPECT_EQ(f.size(), 3000);
}

TEST(TagFilter, CompactOrSmallCloudsStayAsTheyAre) {
  TagFilterParams p = params3D();
  p.dormant_particles = 256;
  TagFilter f(p, 5);
  EXPECT_FALSE(f.makeDormant());  // not initialised
  f.initializeGaussian(Eigen::Vector3d(1, 1, 1), 0.01 * Eigen::Matrix3d::Identity(), 200);
  EXPECT_FALSE(f.makeDormant());  // 200 <= 256
  EXPECT_EQ(f.size(), 200);
  f.makeCompact(Eigen::Vector3d(1, 1, 1), 0.01 * Eigen::Matrix3d::Identity());
  EXPECT_FALSE(f.makeDormant());
  EXPECT_TRUE(f.compact());
}

TEST(TagFilter, DormantCloudKeepsItsSpreadIn2DAlongBothAxes) {
  // The plane's covariance has a zero z eigenvalue, sorted first: the jitter must still span both plane
  // axes. 64 particles (h = (4 / (4 * 64))^(1/6) = 0.5, so the copies shrink by a^2 = 0.75 and the kernel
  // gives it back): each variance within 4 x sqrt(2 / 63) = 71 % is too loose; 20 clouds, pooled.
  TagFilterParams p = params3D();
  p.dims = FilterDims::k2D;
  p.dormant_particles = 64;
  const Eigen::Vector3d sd(0.4, 0.1, 0.0);
  double ratio_x = 0.0, ratio_y = 0.0;
  const int clouds = 20;
  for (int c = 0; c < clouds; ++c) {
    TagFilter f(p, 100 + c);
    f.initializeGaussian(Eigen::Vector3d(2.0, 3.0, 1.0), Eigen::Matrix3d(sd.cwiseProduct(sd).asDiagonal()), 20000);
    const Eigen::Matrix3d c0 = f.cloudCovariance();
    ASSERT_TRUE(f.makeDormant());
    ASSERT_EQ(f.size(), 64);
    ratio_x += f.cloudCovariance()(0, 0) / c0(0, 0) / clouds;
    ratio_y += f.cloudCovariance()(1, 1) / c0(1, 1) / clouds;
  }
  // 20 x 64 draws: the mean ratio within 4 x sqrt(2 / 1260) = 16 % of 1 (0.75 if an axis got no jitter).
  EXPECT_NEAR(ratio_x, 1.0, 0.16);
  EXPECT_NEAR(ratio_y, 1.0, 0.16);
}

TEST(TagFilter, RssResamplingTestsOncePerObservationAndCopiesByWeight) {
  // 500 particles in the near cells (p(d) 0.8) and 1500 in the far ones (0.2), detections of weight 0.5: the
  // test runs at rounds 2 and 4 only. Round 2: weights 4 : 1, ESS = (0.25 * 4 + 0.75)^2 / (0.25 * 16 + 0.75)
  // = 0.645 N, kept. Round 4: 16 : 1, ESS = 4.75^2 / 64.75 = 0.348 N < 0.5 N: resampled, the near share
  // becomes 0.25 * 16 / 4.75 = 0.842 (1684 of 2000 copies, systematic resampling); the jitter (3 * the
  // cloud's sd 0.73 m * 2000^(-1/3) = 0.17 m along x) cannot carry a copy from x = 0.5 across x = 1.5.
  CellLikelihoodTable table(test::nearFarModel(0.8f, 0.2f));
  for (double ess : {0.5, 0.0}) {
    TagFilterParams p = params3D();
    p.rss_resample_ess = ess;
    p.collapse_enabled = false;
    p.moved_after = 0.0;
    TagFilter f(p, 3);
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < 2000; ++i) positions.emplace_back(i < 500 ? 0.5 : 2.5, 0.0, 0.0);
    f.setParticles(positions, std::vector<double>(2000, 1.0));
    const DetectionInput read{&table, pose(0, 0, 0), NAN, 0.5f};
    for (int round = 1; round <= 4; ++round) {
      const auto r = f.processRound({read}, {}, nullptr);
      EXPECT_EQ(r.resampled, ess > 0.0 && round == 4) << "ess " << ess << " round " << round;
      if (round == 2) {
        EXPECT_NEAR(f.effectiveSampleSize(), 0.645 * 2000, 1.0);
        EXPECT_NEAR(f.approximateEffectiveSampleSize(), f.effectiveSampleSize(), 0.1);
      }
    }
    int near = 0;
    for (int i = 0; i < f.size(); ++i) near += f.position(i).x() < 1.5;
    if (ess > 0.0) {
      EXPECT_NEAR(f.effectiveSampleSize(), 2000.0, 1e-6);
      EXPECT_NEAR(near, 1684, 1);
    } else {
      EXPECT_NEAR(f.effectiveSampleSize(), 4.75 * 4.75 / 64.75 * 2000, 1.0);
      EXPECT_EQ(near, 500);
    }
  }
}

TEST(TagFilter, ApproximateEffectiveSampleSizeMatchesTheExactOne) {
  // Log-weights spread over [-30, 0] (weights from 1e-13 to 1) and a collapsed cloud: the polynomial exp
  // agrees with the exact sums to 1e-4 relative.
  TagFilter f(params3D(), 7);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> log_w(-30.0, 0.0);
  for (int n : {1, 7, 1000, 1003}) {
    std::vector<Eigen::Vector3d> positions(n, Eigen::Vector3d::Zero());
    std::vector<double> w(n);
    for (auto& v : w) v = std::exp(log_w(rng));
    f.setParticles(positions, w);
    EXPECT_NEAR(f.approximateEffectiveSampleSize() / f.effectiveSampleSize(), 1.0, 1e-4) << n;
  }
  std::vector<double> one_heavy(500, 1e-20);
  one_heavy[3] = 1.0;
  f.setParticles(std::vector<Eigen::Vector3d>(500, Eigen::Vector3d::Zero()), one_heavy);
  EXPECT_NEAR(f.approximateEffectiveSampleSize(), 1.0, 1e-6);
}
