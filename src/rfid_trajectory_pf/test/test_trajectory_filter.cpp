#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticRun.h"
#include "rfid_trajectory_pf/FingerprintBuilder.h"
#include "rfid_trajectory_pf/TrajectoryAlignment.h"
#include "rfid_trajectory_pf/TrajectoryFilter.h"

using namespace rfid_trajectory_pf;

namespace {
TrajectoryFilterParams smallParams(int particles, std::uint64_t seed = 1) {
  TrajectoryFilterParams p;
  p.particles = particles;
  p.seed = seed;
  p.e_min = 8;
  p.s_max = 1;
  p.motion.rot_per_trans = 0.03;
  p.motion.trans_per_trans = 0.03;
  return p;
}

struct RunResult {
  std::vector<StampedPose2D> best;
  std::size_t resamplings = 0, corrections = 0, live_nodes = 0;
};

RunResult runFilter(const test::SyntheticRun& run, const TrajectoryFilterParams& params) {
  TrajectoryFilter filter(test::proximityModel(0.7), params);
  filter.reset(run.odometry[0], run.stamps[0] - 0.5);
  FingerprintBuilder builder;
  Pose2 prev = run.odometry[0];
  for (std::size_t s = 0; s < run.stamps.size(); ++s) {
    const auto fp = builder.build(run.rounds[s]);
    filter.step(run.stamps[s], between(prev, run.odometry[s]), &fp);
    prev = run.odometry[s];
  }
  return {filter.bestTrajectory(), filter.resamplings(), filter.corrections(), filter.tree().liveNodes()};
}

// A normalized fingerprint of tags 1..tags, all read by `antenna`.
rfid_sensor_model::Fingerprint tagsSeenBy(std::uint32_t tags, std::uint16_t antenna, double stamp) {
  rfid_sensor_model::Fingerprint f;
  f.stamp = stamp;
  for (std::uint32_t tag = 1; tag <= tags; ++tag) f.keys.push_back(rfid_sensor_model::makeTagAntennaKey(tag, antenna));
  f.normalize();
  return f;
}

double residual(const std::vector<Eigen::Vector2d>& est, const std::vector<Pose2>& truth) {
  std::vector<Eigen::Vector2d> ref;
  for (const auto& p : truth) ref.emplace_back(p.x, p.y);
  return TrajectoryAlignment::align(est, ref).mean_error;
}
}  // namespace

TEST(TrajectoryFilter, FingerprintsCorrectDriftingOdometry) {
  const auto run = test::makeRectangleRun(2, 0.01);
  const auto result = runFilter(run, smallParams(300));
  ASSERT_EQ(result.best.size(), run.stamps.size() + 1);
  std::vector<Eigen::Vector2d> est, odo;
  for (std::size_t s = 0; s < run.stamps.size(); ++s) {
    est.emplace_back(result.best[s + 1].pose.x, result.best[s + 1].pose.y);
    odo.emplace_back(run.odometry[s].x, run.odometry[s].y);
  }
  const double odometry_error = residual(odo, run.truth);
  const double filter_error = residual(est, run.truth);
  // 0.01 rad/m heading drift over 88 m bends the second loop well away from the first.
  EXPECT_GT(odometry_error, 1.0);
  EXPECT_LT(filter_error, 0.5 * odometry_error);
  EXPECT_GT(result.corrections, 100u);
  EXPECT_GT(result.resamplings, 0u);
  // Lineages coalesce: far fewer live nodes than N × t = 300 × 353.
  EXPECT_LT(result.live_nodes, 300u * 353u / 4);
}

TEST(TrajectoryFilter, DeterministicForASeed) {
  const auto run = test::makeRectangleRun(1, 0.01);
  const auto a = runFilter(run, smallParams(100, 42));
  const auto b = runFilter(run, smallParams(100, 42));
  const auto c = runFilter(run, smallParams(100, 43));
  ASSERT_EQ(a.best.size(), b.best.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.best.size(); ++i) {
    EXPECT_EQ(a.best[i].pose.x, b.best[i].pose.x);
    EXPECT_EQ(a.best[i].pose.theta, b.best[i].pose.theta);
    differs |= a.best[i].pose.x != c.best[i].pose.x;
  }
  EXPECT_TRUE(differs);
}

TEST(TrajectoryFilter, ResamplesOnlyBelowThreshold) {
  const auto run = test::makeRectangleRun(2, 0.01);
  auto never = smallParams(100);
  never.resample_threshold = 0.0;
  auto always = smallParams(100);
  always.resample_threshold = 1.0;
  const auto r_never = runFilter(run, never);
  const auto r_always = runFilter(run, always);
  EXPECT_EQ(r_never.resamplings, 0u);
  EXPECT_GT(r_never.corrections, 50u);
  // N_eff <= N always, and < N after any informative correction: threshold 1 resamples nearly every time.
  EXPECT_GT(r_always.resamplings, r_always.corrections * 9 / 10);
  // Without resampling every particle keeps its own branch: 100 × steps + root.
  EXPECT_EQ(r_never.live_nodes, 100u * run.stamps.size() + 1);
}

TEST(TrajectoryFilter, RejectsBadParametersByName) {
  auto p = smallParams(100);
  p.e_min = 0;
  try {
    TrajectoryFilter f(test::proximityModel(0.7), p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("e_min"), std::string::npos);
  }
  p = smallParams(0);
  EXPECT_THROW(TrajectoryFilter(test::proximityModel(0.7), p), std::invalid_argument);
}

TEST(TrajectoryFilter, StepsMustMoveForwardInTime) {
  TrajectoryFilter f(test::proximityModel(0.7), smallParams(10));
  f.reset({}, 5.0);
  EXPECT_THROW(f.step(5.0, {}, nullptr), std::invalid_argument);
  EXPECT_NO_THROW(f.step(5.1, {0.1, 0, 0}, nullptr));
  EXPECT_EQ(f.stepCount(), 2u);
}

namespace {
// The same five tags read at the start and again 20 s later after a turn in place by `turn` (no motion
// noise, so every particle's heading change is exactly `turn`): {candidates used, candidates skipped}.
std::pair<int, int> revisitAfterTurn(double turn, double axis_tolerance) {
  TrajectoryFilterParams p;
  p.particles = 10;
  p.e_min = 3;
  p.candidate_min_age = 10.0;  // the revisit is 20 s later
  p.candidate_axis_tolerance = axis_tolerance;
  p.motion = OdometryMotionParams{};
  p.motion.rot_per_rot = p.motion.rot_per_trans = p.motion.trans_per_trans = 0.0;
  TrajectoryFilter filter(test::proximityModel(0.7), p);
  filter.reset(Pose2{}, 0.0);
  FingerprintBuilder builder;
  rfid_sensor_model::InventoryRound round;
  round.antennas = {"a"};
  for (const char* epc : {"E1", "E2", "E3", "E4", "E5"}) {
    rfid_sensor_model::TagReadData read;
    read.epc = epc;
    read.antenna = "a";
    round.reads.push_back(read);
  }
  round.stamp = 1.0;
  const auto first = builder.build(round);
  filter.step(1.0, Pose2{}, &first);
  filter.step(20.0, Pose2{0, 0, turn}, nullptr);
  round.stamp = 21.0;
  const auto again = builder.build(round);
  const auto report = filter.step(21.0, Pose2{}, &again);
  return {report.candidates, report.candidates_skipped_turn};
}
}  // namespace

TEST(TrajectoryFilter, AxisToleranceSkipsOnlySidewaysRevisits) {
  using P = std::pair<int, int>;
  EXPECT_EQ(revisitAfterTurn(M_PI / 2, M_PI / 2), P(1, 0));   // π/2: every candidate (the paper)
  EXPECT_EQ(revisitAfterTurn(M_PI / 2, TrajectoryFilterParams{}.candidate_axis_tolerance), P(1, 0));  // default
  EXPECT_EQ(revisitAfterTurn(M_PI / 2, 1.5707963267), P(1, 0));  // π/2 as config/trajectory_pf.yaml writes it
  EXPECT_EQ(revisitAfterTurn(M_PI / 2, M_PI / 4), P(0, 1));   // 90°: sideways, skipped
  EXPECT_EQ(revisitAfterTurn(-1.0, M_PI / 4), P(0, 1));       // -57°: 57° from the axis, skipped
  EXPECT_EQ(revisitAfterTurn(0.6, M_PI / 4), P(1, 0));        // 34° off the earlier heading: used
  EXPECT_EQ(revisitAfterTurn(M_PI, M_PI / 4), P(1, 0));       // driving back the other way: used
  EXPECT_EQ(revisitAfterTurn(-2.5, M_PI / 4), P(1, 0));       // 143°, i.e. 37° from reversed: used
  TrajectoryFilterParams bad;
  bad.candidate_axis_tolerance = 2.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(TrajectoryFilter, SmoothedTrajectoryIsTheWeightedMeanOfTheWholePaths) {
  // No noise: every particle follows the odometry, so all three estimates are the odometry itself.
  TrajectoryFilterParams p = smallParams(50);
  p.motion.rot_per_rot = p.motion.rot_per_trans = p.motion.trans_per_trans = 0.0;
  TrajectoryFilter f(test::proximityModel(0.7), p);
  f.reset({1.0, 2.0, 0.0}, 0.0);
  f.step(1.0, {1.0, 0.0, M_PI / 2}, nullptr);
  f.step(2.0, {2.0, 0.0, 0.0}, nullptr);
  const auto smoothed = f.smoothedTrajectory();
  ASSERT_EQ(smoothed.size(), 3u);
  EXPECT_NEAR(smoothed[1].pose.x, 2.0, 1e-12);
  EXPECT_NEAR(smoothed[1].pose.y, 2.0, 1e-12);
  EXPECT_NEAR(smoothed[2].pose.x, 2.0, 1e-12);
  EXPECT_NEAR(smoothed[2].pose.y, 4.0, 1e-12);
  EXPECT_NEAR(smoothed[2].pose.theta, M_PI / 2, 1e-12);
  EXPECT_EQ(smoothed[2].stamp, 2.0);
}

TEST(TrajectoryFilter, SmoothedTrajectoryComposesTheWeightedMeanIncrements) {
  // After a run with corrections and resampling, the smoothed trajectory equals the composition of each
  // step's increment averaged over the particles' paths with their weights, computed the slow way.
  const auto run = test::makeRectangleRun(1, 0.02);
  TrajectoryFilter f(test::proximityModel(0.7), smallParams(100));
  f.reset(run.odometry[0], run.stamps[0] - 0.5);
  FingerprintBuilder builder;
  Pose2 prev = run.odometry[0];
  for (std::size_t s = 0; s < run.stamps.size(); ++s) {
    const auto fp = builder.build(run.rounds[s]);
    f.step(run.stamps[s], between(prev, run.odometry[s]), &fp);
    prev = run.odometry[s];
  }
  ASSERT_GT(f.corrections(), 0u);
  ASSERT_GT(f.resamplings(), 0u);
  std::vector<std::vector<StampedPose2D>> paths;
  for (int i = 0; i < f.particleCount(); ++i) paths.push_back(f.particleTrajectory(i));
  Pose2 slow = paths[0][0].pose;
  const auto smoothed = f.smoothedTrajectory();
  ASSERT_EQ(smoothed.size(), f.stepCount());
  for (std::size_t j = 1; j < smoothed.size(); ++j) {
    Pose2 u{0, 0, 0};
    for (int i = 0; i < f.particleCount(); ++i) {
      const Pose2 d = between(paths[i][j - 1].pose, paths[i][j].pose);
      u.x += f.weights()[i] * d.x;
      u.y += f.weights()[i] * d.y;
      u.theta += f.weights()[i] * d.theta;
    }
    slow = compose(slow, u);
    ASSERT_NEAR(smoothed[j].pose.x, slow.x, 1e-9) << j;
    ASSERT_NEAR(smoothed[j].pose.y, slow.y, 1e-9) << j;
  }
}

TEST(TrajectoryFilter, EssGuardLimitsWhatOneCorrectionThrowsAway) {
  // The same run with and without the guard: with min_ess_ratio 0.5, no correction may bring N_eff below
  // half its value before, so every tempered step reports an exponent < 1 and N_eff stays high.
  const auto run = test::makeRectangleRun(1, 0.02);
  for (const double ratio : {0.0, 0.5}) {
    TrajectoryFilterParams p = smallParams(200);
    p.min_ess_ratio = ratio;
    p.resample_threshold = 0.0;  // never resample: N_eff before each correction is the previous one's after
    TrajectoryFilter f(test::proximityModel(0.3), p);
    f.reset(run.odometry[0], run.stamps[0] - 0.5);
    FingerprintBuilder builder;
    Pose2 prev = run.odometry[0];
    double ess = f.effectiveSampleSize();
    int tempered = 0, broke = 0;
    for (std::size_t s = 0; s < run.stamps.size(); ++s) {
      const auto fp = builder.build(run.rounds[s]);
      const auto r = f.step(run.stamps[s], between(prev, run.odometry[s]), &fp);
      prev = run.odometry[s];
      if (r.corrected) {
        tempered += r.exponent < 1.0;
        broke += r.effective_sample_size < 0.5 * ess - 1e-6;
      }
      ess = r.effective_sample_size;
    }
    if (ratio > 0.0) {
      EXPECT_GT(tempered, 0);
      EXPECT_EQ(broke, 0);
    } else {
      EXPECT_EQ(tempered, 0);
      EXPECT_GT(broke, 0);  // without the guard single corrections do cut N_eff by more than half
    }
  }
}

TEST(TrajectoryFilter, JaccardSimilarityNeedsAModelWithJaccardTables) {
  TrajectoryFilterParams p = smallParams(10);
  p.similarity = Similarity::kTagJaccard;
  // The EQU table alone, as in a model file written before the Jaccard tables existed.
  const auto equ_only = std::make_shared<rfid_sensor_model::FingerprintModel>(
      0, 0.1, 2, std::vector<double>{1.0, 1.0});
  try {
    TrajectoryFilter f(equ_only, p);
    FAIL() << "a model without Jaccard tables was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("similarity"), std::string::npos);
  }
  EXPECT_EQ(parseSimilarity("tag_jaccard"), Similarity::kTagJaccard);
  EXPECT_EQ(similarityName(Similarity::kJaccard), "jaccard");
  EXPECT_THROW(parseSimilarity("cosine"), std::invalid_argument);
}

TEST(TrajectoryFilter, TagJaccardFindsARevisitSeenByOtherAntennas) {
  // The same tags seen first by antenna 0 and, 20 s later, by antenna 1 (the robot turned): no tag/antenna
  // pair is shared, so EQU finds no candidate; over tags the rounds are identical (J = 1).
  auto base = test::proximityModel(0.7, 2);
  auto model = std::make_shared<rfid_sensor_model::FingerprintModel>(*base);
  model->setJaccard(test::proximityModel(0.7, 2));
  model->setTagJaccard(test::proximityModel(0.7, 2));
  for (const Similarity s : {Similarity::kEqu, Similarity::kTagJaccard}) {
    TrajectoryFilterParams p = smallParams(20);
    p.e_min = 3;
    p.candidate_min_age = 10.0;  // the revisit is 29 s later
    p.similarity = s;
    TrajectoryFilter f(model, p);
    f.reset({}, 0.0);
    const auto a = tagsSeenBy(5, 0, 1.0), b = tagsSeenBy(5, 1, 30.0);
    f.step(1.0, {0.1, 0.0, 0.0}, &a);
    const auto r = f.step(30.0, {0.1, 0.0, 0.0}, &b);
    EXPECT_EQ(r.candidates, s == Similarity::kEqu ? 0 : 1) << similarityName(s);
    if (s == Similarity::kTagJaccard) {
      EXPECT_EQ(r.best_equ, 5);
    }
  }
}

namespace {
// Vorst's antenna layout: two stacked pairs looking 45° to either side (antennas 0 and 2 left, 1 and 3
// right; 0 and 1 at 0.95 m, 2 and 3 at 0.45 m).
void mountVorstAntennas(TrajectoryFilter& f) {
  f.setAntennaMount(0, {M_PI / 4, 0.95});
  f.setAntennaMount(1, {-M_PI / 4, 0.95});
  f.setAntennaMount(2, {M_PI / 4, 0.45});
  f.setAntennaMount(3, {-M_PI / 4, 0.45});
}
}  // namespace

TEST(TrajectoryFilter, HeadingCueTurnsComeFromTheAntennaYaws) {
  TrajectoryFilterParams p = smallParams(10);
  p.heading_cue = true;
  TrajectoryFilter f(test::proximityModel(0.7), p);
  EXPECT_TRUE(f.headingCueTurns().empty());  // no mounts yet
  mountVorstAntennas(f);
  // ψ_a − ψ_b over the pairs: 0 (same side, skipped: the keys as read), +90° and −90°.
  ASSERT_EQ(f.headingCueTurns().size(), 2u);
  EXPECT_NEAR(f.headingCueTurns()[0], -M_PI / 2, 1e-12);
  EXPECT_NEAR(f.headingCueTurns()[1], M_PI / 2, 1e-12);
  EXPECT_THROW(f.setAntennaMount(-1, {}), std::invalid_argument);
  EXPECT_THROW(f.setAntennaMount(0, {std::nan(""), 0.0}), std::invalid_argument);
  // Off, or tag_jaccard (no antenna left in its keys to map): no turns.
  for (const bool tag_jaccard : {false, true}) {
    TrajectoryFilterParams q = p;
    q.heading_cue = tag_jaccard;
    if (tag_jaccard) q.similarity = Similarity::kTagJaccard;
    TrajectoryFilter g(test::proximityModel(0.7), q);
    mountVorstAntennas(g);
    EXPECT_TRUE(g.headingCueTurns().empty()) << tag_jaccard;
  }
}

TEST(TrajectoryFilter, HeadingCueMatchesARevisitAtNinetyDegreesAndWeighsTheTurn) {
  // Tags 1–8 seen by the upper left antenna (0, +45°); 70 s later, after a turn of +90° on the spot, the
  // same tags by the upper right antenna (1, −45°), which now looks where antenna 0 looked. The keys as
  // read share nothing; moved by +90° (1 → 0) they share all 8.
  for (const bool cue : {false, true}) {
    TrajectoryFilterParams p = smallParams(400, 3);
    p.e_min = 5;
    p.heading_cue = cue;
    p.heading_cue_sigma = 0.5;
    p.min_ess_ratio = 0.0;  // the whole correction, to compare with the term by hand
    p.motion.rot_per_rot = 0.4;  // the turn's heading spread: sd 0.63 rad after 90°
    TrajectoryFilter f(test::proximityModel(0.7), p);
    mountVorstAntennas(f);
    f.reset({}, 0.0);
    const auto a = tagsSeenBy(8, 0, 1.0), b = tagsSeenBy(8, 1, 72.0);
    f.step(1.0, {0.0, 0.0, 0.0}, &a);
    f.step(2.0, {0.0, 0.0, M_PI / 2}, nullptr);
    // Heading change of every particle since step 1, before the correction (equal weights).
    std::vector<double> turn(f.particleCount());
    for (int i = 0; i < f.particleCount(); ++i) turn[i] = f.particlePose(i).theta - f.particleTrajectory(i)[1].pose.theta;
    const auto r = f.step(72.0, {0.0, 0.0, 0.0}, &b);
    if (!cue) {
      EXPECT_EQ(r.candidates, 0);
      EXPECT_FALSE(r.corrected);
      continue;
    }
    ASSERT_EQ(r.candidates, 1);
    EXPECT_EQ(r.candidates_rotated, 1);
    EXPECT_EQ(r.best_equ, 8);
    // The new weights are the old (equal) ones times p(8 | d = 0) · (ε + (1 − ε) e^{κ(cos(Δθ − π/2) − 1)});
    // the distance factor is the same for all (the robot did not move), so the weights follow the term.
    const double kappa = 1.0 / (0.5 * 0.5);
    std::vector<double> term(f.particleCount());
    double total = 0.0;
    for (int i = 0; i < f.particleCount(); ++i)
      total += term[i] = 0.05 + 0.95 * std::exp(kappa * (std::cos(turn[i] - M_PI / 2) - 1.0));
    double err_before = 0.0, err_after = 0.0;
    for (int i = 0; i < f.particleCount(); ++i) {
      EXPECT_NEAR(f.weights()[i], term[i] / total, 1e-9) << i;
      err_before += std::abs(turn[i] - M_PI / 2) / f.particleCount();
      err_after += f.weights()[i] * std::abs(turn[i] - M_PI / 2);
    }
    EXPECT_LT(err_after, 0.7 * err_before);  // weight moved to the particles that turned by about 90°
  }
}
