// The learned phase-pair residual model (issue 16): bins and sd by hand, the learner's means and its fill-in
// of sparse bins, the file round trip and the loader's refusals, and the weaker read's RSS on a pair.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <rfid_core/ConfigError.h>
#include <rfid_core/TestTempDir.h>

#include "rfid_tag_mapper/PhaseResidualLearner.h"
#include "rfid_tag_mapper/PhaseResidualModel.h"
#include "rfid_tag_mapper/PhaseTrack.h"

using namespace rfid_tag_mapper;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// RSS bins [-80, -70), [-70, -60]; baseline bins [0, 0.1), [0.1, 1].
PhaseResidualModel twoByTwo() {
  return PhaseResidualModel({-80, -70, -60}, {0.0, 0.1, 1.0}, {0.2, 0.5, 0.3, 0.9}, {10, 20, 30, 40}, 0.4);
}
}  // namespace

TEST(PhaseResidualModel, BinsAndSdByHand) {
  const PhaseResidualModel m = twoByTwo();
  EXPECT_DOUBLE_EQ(m.resultant(-75, 0.05), 0.2);  // row 0, column 0
  EXPECT_DOUBLE_EQ(m.resultant(-65, 0.05), 0.5);
  EXPECT_DOUBLE_EQ(m.resultant(-75, 0.5), 0.3);
  EXPECT_DOUBLE_EQ(m.resultant(-65, 0.5), 0.9);
  // Outside the outer edges: the outer bins. Unknown RSS: all pairs' value.
  EXPECT_DOUBLE_EQ(m.resultant(-95, 0.05), 0.2);
  EXPECT_DOUBLE_EQ(m.resultant(-30, 5.0), 0.9);
  EXPECT_DOUBLE_EQ(m.resultant(kNaN, 0.5), 0.4);
  // The wrapped normal of the same mean resultant length: sd = sqrt(-2 ln R).
  EXPECT_NEAR(m.sd(-75, 0.05), 1.7941, 1e-4);  // sqrt(-2 ln 0.2) = sqrt(3.2189)
  EXPECT_NEAR(m.sd(-65, 0.5), 0.4590, 1e-4);   // sqrt(-2 ln 0.9) = sqrt(0.21072)
}

TEST(PhaseResidualModel, RefusesBadTables) {
  EXPECT_THROW(PhaseResidualModel({-80, -90}, {0, 1}, {0.5}, {1}, 0.5), std::invalid_argument);  // edges go down
  EXPECT_THROW(PhaseResidualModel({-80}, {0, 1}, {}, {}, 0.5), std::invalid_argument);  // one edge
  EXPECT_THROW(PhaseResidualModel({-80, -70}, {0, 1}, {0.5, 0.5}, {1, 1}, 0.5), std::invalid_argument);  // size
  EXPECT_THROW(PhaseResidualModel({-80, -70}, {0, 1}, {0.0}, {1}, 0.5), std::invalid_argument);  // R = 0
  EXPECT_THROW(PhaseResidualModel({-80, -70}, {0, 1}, {1.5}, {1}, 0.5), std::invalid_argument);  // R > 1
  EXPECT_THROW(PhaseResidualModel({-80, -70}, {0, 1}, {0.5}, {-1}, 0.5), std::invalid_argument);  // samples < 0
  EXPECT_THROW(PhaseResidualModel({-80, -70}, {0, 1}, {0.5}, {1}, 0.0), std::invalid_argument);  // overall 0
}

TEST(PhaseResidualModel, FileRoundTripAndStrictLoading) {
  const std::string path = rfid_core_test::tempPath("phase_model.yaml");
  twoByTwo().save(path, "test");
  const PhaseResidualModel back = PhaseResidualModel::load(path);
  EXPECT_EQ(back.rssEdges(), twoByTwo().rssEdges());
  EXPECT_EQ(back.baselineEdges(), twoByTwo().baselineEdges());
  EXPECT_EQ(back.resultants(), twoByTwo().resultants());
  EXPECT_EQ(back.samples(), twoByTwo().samples());
  EXPECT_DOUBLE_EQ(back.overall(), 0.4);
  // An unknown key, a wrong size and a fractional count are refused, naming the file.
  const std::string bad = rfid_core_test::tempPath("phase_model_bad.yaml");
  const std::string body = "  rss_edges: [-80, -70]\n  baseline_edges: [0, 1]\n  overall: 0.5\n";
  rfid_core_test::writeText(bad, "phase_residual_model:\n" + body + "  resultant: [0.5]\n  samples: [3]\n  kappa: 2\n");
  EXPECT_THROW(PhaseResidualModel::load(bad), rfid_core::ConfigError);
  rfid_core_test::writeText(bad, "phase_residual_model:\n" + body + "  resultant: [0.5, 0.6]\n  samples: [3, 3]\n");
  try {
    PhaseResidualModel::load(bad);
    FAIL() << "a wrong size must be refused";
  } catch (const rfid_core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  rfid_core_test::writeText(bad, "phase_residual_model:\n" + body + "  resultant: [0.5]\n  samples: [2.5]\n");
  EXPECT_THROW(PhaseResidualModel::load(bad), rfid_core::ConfigError);
}

TEST(PhaseResidualLearner, MeanCosinePerBinAndSparseBinsFromTheirNeighbour) {
  PhaseResidualLearner learner({-80, -70, -60, -50}, {0.0, 0.1, 1.0});
  // Row 0, column 0: theta 0 and pi/2 -> mean cos (1 + 0) / 2 = 0.5; column 2: theta 0 and 2 pi / 3 ->
  // (1 - 0.5) / 2 = 0.25. Column 1 gets one pair only (sparse at min_samples 2).
  learner.add(-75, 0.05, 0.0);
  learner.add(-75, 0.05, M_PI / 2);
  learner.add(-55, 0.05, 0.0);
  learner.add(-55, 0.05, 2.0 * M_PI / 3);
  learner.add(-65, 0.05, M_PI);
  // Row 1: theta pi twice: mean cos -1 -> clamped to the smallest resultant 0.01.
  learner.add(-75, 0.5, M_PI);
  learner.add(-75, 0.5, -M_PI);
  // Unknown RSS counts for the overall value only.
  learner.add(kNaN, 0.05, 0.0);
  EXPECT_EQ(learner.pairs(), 8);
  const PhaseResidualModel m = learner.fit(2);
  EXPECT_NEAR(m.resultant(-75, 0.05), 0.5, 1e-12);
  EXPECT_NEAR(m.resultant(-55, 0.05), 0.25, 1e-12);
  // Column 1 (one pair) takes its nearest full neighbour; both are 1 bin away: the stronger (column 2).
  EXPECT_NEAR(m.resultant(-65, 0.05), 0.25, 1e-12);
  EXPECT_EQ(m.samples()[1], 1);
  EXPECT_NEAR(m.resultant(-75, 0.5), 0.01, 1e-12);
  // Row 1's other columns are empty: its only full bin (column 0) fills them.
  EXPECT_NEAR(m.resultant(-55, 0.5), 0.01, 1e-12);
  // Overall: (1 + 0 + 1 - 0.5 - 1 - 1 - 1 + 1) / 8 = -0.5 / 8 < 0 -> 0.01.
  EXPECT_NEAR(m.overall(), 0.01, 1e-12);
  EXPECT_THROW(PhaseResidualLearner({-80, -70}, {0, 1}).fit(1), std::runtime_error);
  EXPECT_THROW(PhaseResidualLearner({-70, -80}, {0, 1}), std::invalid_argument);  // edges go down
  EXPECT_THROW(PhaseResidualLearner({-80, -70}, {0.1}), std::invalid_argument);    // one edge
}

TEST(PhaseResidualLearner, EmptyRowTakesAllPairsValue) {
  PhaseResidualLearner learner({-80, -70}, {0.0, 0.1, 1.0});
  learner.add(-75, 0.05, 0.0);
  learner.add(-75, 0.05, M_PI / 2);  // row 0: 0.5; row 1 empty
  const PhaseResidualModel m = learner.fit(1);
  EXPECT_NEAR(m.resultant(-75, 0.5), 0.5, 1e-12);  // overall (1 + 0) / 2
}

TEST(PhaseTrack, PairCarriesTheWeakerReadsRss) {
  PhaseTrackParams params;
  PhaseTrack track;
  const auto read = [&](double t, double x, double rss) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = x;
    return track.add(PhaseRead{"a", 866.9e6, 1.0, t, pose, std::nullopt, rss}, params);
  };
  EXPECT_FALSE(read(0.0, 0.0, -60.0));
  auto p = read(0.5, 0.1, -70.0);
  ASSERT_TRUE(p);
  EXPECT_FLOAT_EQ(p->rss, -70.0f);  // min(-60, -70)
  p = read(0.6, 0.2, kNaN);         // pairs with t = 0 (-60): the one RSS known
  ASSERT_TRUE(p);
  EXPECT_FLOAT_EQ(p->rss, -60.0f);
}
