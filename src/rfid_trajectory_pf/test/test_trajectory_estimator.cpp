#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticRun.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"

using namespace rfid_trajectory_pf;

namespace {
TrajectoryEstimatorParams params() {
  TrajectoryEstimatorParams p;
  p.filter.particles = 50;
  p.filter.e_min = 8;
  return p;
}
rfid_sensor_model::InventoryRound round(double stamp, std::vector<std::string> antennas,
                                        std::vector<std::pair<std::string, std::string>> reads) {
  rfid_sensor_model::InventoryRound r;
  r.stamp = stamp;
  r.antennas = std::move(antennas);
  for (auto& [epc, ant] : reads) {
    rfid_sensor_model::TagReadData d;
    d.epc = epc;
    d.antenna = ant;
    r.reads.push_back(d);
  }
  return r;
}
}  // namespace

TEST(TrajectoryEstimator, BadInputIsCountedNotFatal) {
  TrajectoryEstimator est(test::proximityModel(0.7), params());
  est.addInventory(round(0.5, {"a"}, {{"E1", "a"}}));  // before any odometry
  for (int i = 0; i <= 20; ++i) est.addOdometry(1.0 + 0.1 * i, {0.05 * i, 0, 0});
  est.addOdometry(1.5, {0, 0, 0});                                    // out of order
  est.addOdometry(3.1, {0.05 * 21 + 50.0, 0, 0});                     // 50 m jump: re-anchored
  est.addOdometry(3.2, {0.05 * 22 + 50.0, 0, 0});
  est.addOdometry(std::nan(""), {0, 0, 0});                           // non-finite
  est.addInventory(round(2.0, {"a", "b"}, {{"E1", "a"}, {"E2", "c"}}));  // "c" was not queried
  est.addInventory(round(1.5, {"a"}, {}));                              // empty
  est.addInventory(round(2.0, {"a"}, {{"E1", "a"}}));                   // duplicate stamp
  est.addInventory(round(3.2, {"a"}, {{"E1", "a"}}));
  auto reports = est.process();
  ASSERT_EQ(reports.size(), 3u);
  est.addInventory(round(2.5, {"a"}, {{"E1", "a"}}));  // older than the last step
  est.addInventory(round(10.0, {"a"}, {{"E1", "a"}}));  // odometry ends at 3.2: waits, then flushed
  EXPECT_TRUE(est.process().empty());
  EXPECT_EQ(est.process(true).size(), 1u);
  const auto c = est.counters();
  EXPECT_EQ(c.inventories, 7u);
  EXPECT_EQ(c.inventories_no_odometry, 1u);
  EXPECT_EQ(c.inventories_out_of_order, 2u);
  EXPECT_EQ(c.inventories_empty, 1u);
  EXPECT_EQ(c.inventories_stale_odometry, 1u);
  EXPECT_EQ(c.reads_unknown_antenna, 1u);
  EXPECT_EQ(c.steps, 4u);
  EXPECT_EQ(est.odometry().counters().out_of_order, 1u);
  EXPECT_EQ(est.odometry().counters().jumps, 1u);
  EXPECT_EQ(est.odometry().counters().non_finite, 1u);
  // Odometry baseline: 1.0→1.5 (0.25 m), →2.0 (0.25 m), →3.2 (0.5 m to 3.0, the jump step bridged with the
  // previous 0.5 m/s, then 0.05 m), no 50 m.
  const auto& odo = est.odometryTrajectory();
  ASSERT_EQ(odo.size(), 5u);
  EXPECT_NEAR(odo[1].pose.x, 0.25, 1e-9);
  EXPECT_NEAR(odo[2].pose.x, 0.5, 1e-9);
  EXPECT_NEAR(odo[3].pose.x, 1.10, 1e-9);
  EXPECT_NEAR(odo[4].pose.x, 1.10, 1e-9);
}

namespace {
// A model whose file says its training rounds held `keys_per_round` tag/antenna pairs (0 = unknown).
std::shared_ptr<const rfid_sensor_model::FingerprintModel> modelLearnedOn(double keys_per_round) {
  const auto base = test::proximityModel(0.7);
  rfid_sensor_model::FingerprintModelInfo info;
  info.keys_per_round = keys_per_round;
  return std::make_shared<rfid_sensor_model::FingerprintModel>(base->kMax(), base->distanceStep(),
                                                              base->distanceBins(), base->table(), info);
}
// `rounds` rounds of `keys` reads each (EPCs E0…, one antenna), 1 s apart, with odometry covering them.
FingerprintDensity densityAfter(double model_keys, int rounds, int keys, double tolerance = 1.5) {
  TrajectoryEstimatorParams p = params();
  p.density_tolerance = tolerance;
  p.filter.similarity = Similarity::kEqu;  // a model with the EQU table only
  TrajectoryEstimator est(modelLearnedOn(model_keys), p);
  for (int i = 0; i <= rounds + 1; ++i) est.addOdometry(i, {0.1 * i, 0, 0});
  for (int i = 1; i <= rounds; ++i) {
    std::vector<std::pair<std::string, std::string>> reads;
    for (int k = 0; k < keys; ++k) reads.emplace_back("E" + std::to_string(k), "a");
    est.addInventory(round(i, {"a"}, reads));
  }
  est.addInventory(round(rounds + 0.5, {"a"}, {}));  // empty rounds do not count
  est.process(true);
  return est.fingerprintDensity();
}
}  // namespace

TEST(TrajectoryEstimator, ReportsRoundsUnlikeTheModelsTrainingData) {
  // 5 pairs per round against a model learned on 10: factor 2 > 1.5, after 50 rounds.
  FingerprintDensity d = densityAfter(10.0, 60, 5);
  EXPECT_EQ(d.fingerprints, 60u);
  EXPECT_DOUBLE_EQ(d.keys_per_round, 5.0);
  EXPECT_DOUBLE_EQ(d.model_keys_per_round, 10.0);
  EXPECT_DOUBLE_EQ(d.factor, 2.0);
  EXPECT_TRUE(d.mismatch);
  EXPECT_NE(d.describe().find("5.0 tag/antenna pairs per round over 60 rounds, the model was learned on 10.0"),
            std::string::npos) << d.describe();
  EXPECT_DOUBLE_EQ(densityAfter(10.0, 60, 20).factor, 2.0);  // more pairs than in training: the same
  EXPECT_TRUE(densityAfter(10.0, 60, 20).mismatch);
  EXPECT_FALSE(densityAfter(10.0, 60, 7).mismatch);      // factor 1.43 is within 1.5
  EXPECT_FALSE(densityAfter(10.0, 49, 5).mismatch);      // too few rounds for a verdict
  EXPECT_FALSE(densityAfter(10.0, 60, 5, 0.0).mismatch);  // check off
  EXPECT_FALSE(densityAfter(10.0, 60, 5, 2.5).mismatch);  // wider tolerance
  d = densityAfter(0.0, 60, 5);                           // the model file does not say
  EXPECT_EQ(d.factor, 0.0);
  EXPECT_FALSE(d.mismatch);
  TrajectoryEstimatorParams bad = params();
  bad.density_tolerance = 0.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(TrajectoryEstimator, InventoryWaitsForOdometryThatCoversIt) {
  TrajectoryEstimator est(test::proximityModel(0.7), params());
  est.addOdometry(0.0, {0, 0, 0});
  est.addInventory(round(0.5, {"a"}, {{"E1", "a"}}));
  EXPECT_TRUE(est.process().empty());  // odometry has not reached 0.5 yet
  est.addOdometry(1.0, {1.0, 0, 0});
  ASSERT_EQ(est.process().size(), 1u);
  EXPECT_NEAR(est.odometryTrajectory().back().pose.x, 0.5, 1e-12);  // interpolated
  EXPECT_EQ(est.counters().inventories_stale_odometry, 0u);
}

TEST(TrajectoryEstimator, RotationalCorruptionWidensTheFilter) {
  auto p = params();
  p.rot_noise_scale = 0.3;
  TrajectoryEstimator est(test::proximityModel(0.7), p);
  EXPECT_NEAR(est.filter().params().motion.rot_per_rot, std::hypot(0.05, 0.3), 1e-12);
  p.rot_noise_scale = -1.0;
  EXPECT_THROW(TrajectoryEstimator(test::proximityModel(0.7), p), std::invalid_argument);
}

TEST(TrajectoryEstimator, MotionNoiseComesFromTheModelFileWhenItHasOne) {
  auto model = std::make_shared<rfid_sensor_model::FingerprintModel>(*test::proximityModel(0.7));
  auto p = params();
  p.filter.motion.min_rot_std = 0.001;
  // A model without odometry noise (an older file): the parameters' values.
  EXPECT_EQ(TrajectoryEstimator(model, p).motionParams().rot_per_trans, p.filter.motion.rot_per_trans);
  rfid_sensor_model::OdometryNoise noise;
  noise.known = true;
  noise.rot_per_rot = 0.03;
  noise.rot_per_trans = 0.004;
  noise.trans_per_trans = 0.011;
  noise.trans_per_rot = 0.002;
  model->setOdometryNoise(noise);
  const TrajectoryEstimator learned(model, p);
  EXPECT_EQ(learned.motionParams().rot_per_rot, 0.03);
  EXPECT_EQ(learned.motionParams().rot_per_trans, 0.004);
  EXPECT_EQ(learned.motionParams().trans_per_trans, 0.011);
  EXPECT_EQ(learned.motionParams().trans_per_rot, 0.002);
  EXPECT_EQ(learned.motionParams().min_rot_std, 0.001);  // not part of the learned noise
  p.motion_from_model = false;
  EXPECT_EQ(TrajectoryEstimator(model, p).motionParams().rot_per_rot, 0.05);
  p.motion_from_model = true;
  p.rot_noise_scale = 0.04;  // Fig. 7 widens the learned value
  EXPECT_NEAR(TrajectoryEstimator(model, p).motionParams().rot_per_rot, 0.05, 1e-12);
}

TEST(TrajectoryEstimator, ReportsTheChosenEstimate) {
  auto p = params();
  p.filter.motion.rot_per_rot = p.filter.motion.rot_per_trans = p.filter.motion.trans_per_trans = 0.0;
  p.motion_from_model = false;
  p.estimate = parseTrajectoryEstimate("mean");
  TrajectoryEstimator est(test::proximityModel(0.7), p);
  est.addOdometry(0.0, {0.0, 0.0, 0.0});
  est.addOdometry(2.0, {2.0, 0.0, 0.0});
  est.addInventory(round(1.0, {"a"}, {}));
  est.process(true);
  // No noise: best, mean and smoothed all equal the odometry, at the start and at the round.
  for (const auto kind : {TrajectoryEstimate::kBest, TrajectoryEstimate::kMean, TrajectoryEstimate::kSmoothed}) {
    const auto t = est.trajectory(kind);
    ASSERT_EQ(t.size(), 2u) << trajectoryEstimateName(kind);
    EXPECT_NEAR(t[1].pose.x, 1.0, 1e-12);
    EXPECT_EQ(t[1].stamp, 1.0);
  }
  EXPECT_EQ(est.trajectory().size(), 2u);
  EXPECT_THROW(parseTrajectoryEstimate("median"), std::invalid_argument);
}

namespace {
std::vector<StampedPose2D> runEstimator(const test::SyntheticRun& run, double jump_x) {
  auto p = params();
  p.filter.particles = 200;
  p.filter.motion.rot_per_trans = 0.03;
  p.filter.motion.trans_per_trans = 0.03;
  TrajectoryEstimator est(test::proximityModel(0.7), p);
  const std::size_t n = run.stamps.size();
  est.addOdometry(run.stamps[0] - 0.5, run.odometry[0]);
  for (std::size_t s = 0; s < n; ++s) {
    Pose2 odo = run.odometry[s];
    if (s >= n / 2 + 10) odo.x += jump_x;  // mid-edge: the bridged step is a straight one
    est.addOdometry(run.stamps[s], odo);
    est.addInventory(run.rounds[s]);
    est.process();
  }
  est.process(true);
  EXPECT_EQ(est.odometry().counters().jumps, jump_x != 0.0 ? 1u : 0u);
  return est.filter().bestTrajectory();
}
}  // namespace

TEST(TrajectoryEstimator, OdometryJumpAddsNoMotion) {
  const auto run = test::makeRectangleRun(2, 0.01);
  const auto clean = runEstimator(run, 0.0);
  const auto jumped = runEstimator(run, 20.0);
  ASSERT_EQ(clean.size(), run.stamps.size() + 1);
  ASSERT_EQ(jumped.size(), clean.size());
  // The jump step is bridged with the previous velocity (exact on a straight edge): both runs see the same
  // increments up to rounding, so the trajectories agree to well below the 20 m of the jump.
  double worst = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) worst = std::max(worst, distance(clean[i].pose, jumped[i].pose));
  EXPECT_LT(worst, 0.5);
}

TEST(TrajectoryEstimator, RestartStartsOverWithTheSameResultAndKeepsCounters) {
  // Time running backwards (rosbag play --loop): after restart() the same data gives the same trajectory
  // as a fresh estimator, and the counters keep what was counted before.
  const auto run = test::makeRectangleRun(1, 0.01);
  auto p = params();
  p.filter.particles = 100;
  TrajectoryEstimator est(test::proximityModel(0.7), p);
  const auto feed = [&run](TrajectoryEstimator& e) {
    for (std::size_t s = 0; s < run.stamps.size(); ++s) {
      e.addOdometry(run.stamps[s], run.odometry[s]);
      e.addInventory(run.rounds[s]);
      e.process();
    }
    e.process(true);
  };
  feed(est);
  const auto first = est.filter().bestTrajectory();
  const auto steps_first = est.counters().steps;
  const auto corrections_first = est.counters().corrections;
  ASSERT_GT(corrections_first, 0u);
  est.addInventory(run.rounds.back());  // waits (no newer odometry): discarded by the restart
  est.addInventory(round(run.stamps.back() + 100.0, {"ant0"}, {}));
  est.restart();
  EXPECT_FALSE(est.started());
  EXPECT_EQ(est.pendingRounds(), 0u);
  // Without the restart every message of the replay would be refused as out of order.
  feed(est);
  const auto second = est.filter().bestTrajectory();
  ASSERT_EQ(second.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(second[i].stamp, first[i].stamp);
    EXPECT_NEAR(second[i].pose.x, first[i].pose.x, 1e-12);
    EXPECT_NEAR(second[i].pose.y, first[i].pose.y, 1e-12);
  }
  const auto c = est.counters();
  EXPECT_EQ(c.restarts, 1u);
  EXPECT_EQ(c.steps, 2 * steps_first);
  EXPECT_EQ(c.corrections, 2 * corrections_first);
  // Per feed the first round (at the first odometry stamp, x_0's) is not after the start; plus
  // run.rounds.back() again.
  EXPECT_EQ(c.inventories_out_of_order, 3u);
  EXPECT_EQ(c.inventories_discarded_at_restart, 1u);
  EXPECT_EQ(est.odometryCounters().messages, 2 * run.stamps.size());
}

TEST(TrajectoryEstimator, QueueOverflowDropsTheOldestRounds) {
  auto p = params();
  p.max_pending = 3;
  p.odometry_wait = 1e6;  // nothing is processed stale: rounds only wait
  TrajectoryEstimator est(test::proximityModel(0.7), p);
  est.addOdometry(1.0, {0, 0, 0});
  for (int i = 1; i <= 5; ++i) est.addInventory(round(1.0 + i, {"a"}, {{"E1", "a"}}));
  EXPECT_EQ(est.pendingRounds(), 3u);
  EXPECT_EQ(est.counters().inventories_queue_overflow, 2u);
  est.addOdometry(10.0, {9.0, 0, 0});
  const auto reports = est.process();
  ASSERT_EQ(reports.size(), 3u);
  EXPECT_EQ(reports.front().stamp, 4.0);  // rounds at 2 and 3 were dropped
  p.max_pending = 0;
  EXPECT_THROW(TrajectoryEstimator(test::proximityModel(0.7), p), std::invalid_argument);
}

TEST(TrajectoryEstimator, AntennaMountsByFrameReachTheHeadingCueAndSurviveRestart) {
  TrajectoryEstimator est(test::proximityModel(0.7), params());
  ASSERT_TRUE(est.filter().params().heading_cue);  // the default
  EXPECT_FALSE(est.hasAntennaMount("left"));
  est.setAntennaMount("left", {M_PI / 4, 1.0});
  EXPECT_TRUE(est.hasAntennaMount("left"));
  EXPECT_TRUE(est.filter().headingCueTurns().empty());  // one antenna: nothing to map onto
  est.setAntennaMount("right", {-M_PI / 4, 1.0});
  ASSERT_EQ(est.filter().headingCueTurns().size(), 2u);
  EXPECT_NEAR(est.filter().headingCueTurns()[1], M_PI / 2, 1e-12);
  est.restart();
  EXPECT_TRUE(est.hasAntennaMount("right"));
  EXPECT_EQ(est.filter().headingCueTurns().size(), 2u);
}
