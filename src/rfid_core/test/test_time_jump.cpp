// TimeJumpDetector and DropCounters: the two pieces every node uses to survive bag loops and bad input.
#include <gtest/gtest.h>

#include <limits>

#include "rfid_core/DropCounters.h"
#include "rfid_core/TimeJumpDetector.h"

using rfid_core::DropCounters;
using rfid_core::TimeJumpDetector;
using R = TimeJumpDetector::Result;

TEST(TimeJumpDetector, LoopRestartIsOneJumpAndSmallReorderIsNot) {
  TimeJumpDetector d(1.0);
  EXPECT_EQ(d.observe(100.0), R::kFirst);
  EXPECT_EQ(d.observe(100.5), R::kForward);
  EXPECT_EQ(d.observe(99.6), R::kSmallBackward);  // 0.9 s back: within tolerance
  EXPECT_DOUBLE_EQ(d.latest(), 100.5);            // a small step back does not move the latest time
  EXPECT_EQ(d.observe(160.0), R::kForward);
  EXPECT_EQ(d.observe(100.0), R::kJumpBack);  // the bag starts again
  EXPECT_EQ(d.jumps(), 1u);
  EXPECT_EQ(d.observe(100.1), R::kForward);  // and time runs on from the new start
}

TEST(TimeJumpDetector, ZeroAndNonFiniteTimesAreInvalidAndForgotten) {
  TimeJumpDetector d(0.5);
  EXPECT_EQ(d.observe(0.0), R::kInvalid);  // use_sim_time before the first /clock
  EXPECT_FALSE(d.started());
  EXPECT_EQ(d.observe(std::numeric_limits<double>::quiet_NaN()), R::kInvalid);
  EXPECT_EQ(d.observe(-3.0), R::kInvalid);
  EXPECT_EQ(d.observe(5.0), R::kFirst);
  EXPECT_EQ(d.observe(0.0), R::kInvalid);  // /clock reset to 0 is not taken as a time
  EXPECT_EQ(d.observe(4.4), R::kJumpBack);
  d.reset();
  EXPECT_EQ(d.observe(1.0), R::kFirst);
  EXPECT_THROW(TimeJumpDetector(-1.0), std::invalid_argument);
}

TEST(DropCounters, CountsPerKindInFirstSeenOrder) {
  DropCounters c;
  c.declare("unknown_antenna");
  EXPECT_EQ(c.summary(), "unknown_antenna 0");
  EXPECT_TRUE(c.add("nan_rss"));
  EXPECT_FALSE(c.add("nan_rss", 2));
  EXPECT_TRUE(c.add("unknown_antenna"));  // declared, but the first actual drop
  EXPECT_EQ(c.count("nan_rss"), 3u);
  EXPECT_EQ(c.count("missing_pose"), 0u);
  EXPECT_EQ(c.total(), 4u);
  EXPECT_EQ(c.summary(), "unknown_antenna 1, nan_rss 3");
  c.clear();
  EXPECT_EQ(c.total(), 0u);
  EXPECT_EQ(c.entries().size(), 2u);
}
