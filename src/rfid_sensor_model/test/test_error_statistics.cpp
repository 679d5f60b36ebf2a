#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rfid_sensor_model/ErrorStatistics.h"
#include "rfid_core/ProgressBar.h"

using namespace rfid_sensor_model;

TEST(ErrorStatistics, HandCheckedNumbers) {
  const ErrorStatistics s({4.0, 1.0, 3.0, 2.0, 10.0});
  EXPECT_DOUBLE_EQ(s.mean(), 4.0);
  // deviations 0, -3, -1, -2, 6: squares sum 50, / 4 = 12.5
  EXPECT_DOUBLE_EQ(s.stddev(), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.rmse(), std::sqrt(130.0 / 5.0));
  EXPECT_DOUBLE_EQ(s.median(), 3.0);
  EXPECT_DOUBLE_EQ(s.min(), 1.0);
  EXPECT_DOUBLE_EQ(s.max(), 10.0);
  // sorted 1 2 3 4 10; q = 90: rank 3.6 -> 4 + 0.6 * 6 = 7.6 (numpy.percentile gives the same)
  EXPECT_DOUBLE_EQ(s.percentile(90.0), 7.6);
  EXPECT_DOUBLE_EQ(s.percentile(0.0), 1.0);
  EXPECT_DOUBLE_EQ(s.percentile(100.0), 10.0);
  EXPECT_DOUBLE_EQ(s.cdf(2.5), 0.4);
  EXPECT_DOUBLE_EQ(s.cdf(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.cdf(10.0), 1.0);
  EXPECT_THROW(s.percentile(101.0), std::invalid_argument);
  const ErrorSummary sum = s.summary();
  EXPECT_EQ(sum.count, 5u);
  EXPECT_DOUBLE_EQ(sum.p95, 8.8);
  EXPECT_NE(sum.toString().find("median=3.000"), std::string::npos) << sum.toString();
}

TEST(ErrorStatistics, EvenCountMedianAndCdfCurveWithTies) {
  ErrorStatistics s;
  for (double v : {0.5, 0.2, 0.2, 0.9}) s.add(v);
  EXPECT_DOUBLE_EQ(s.median(), 0.35);
  const auto curve = s.cdfCurve();
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[0], std::make_pair(0.2, 0.5));
  EXPECT_EQ(curve[1], std::make_pair(0.5, 0.75));
  EXPECT_EQ(curve[2], std::make_pair(0.9, 1.0));
  s.add(0.1);  // the sorted cache must be invalidated
  EXPECT_DOUBLE_EQ(s.min(), 0.1);
}

TEST(ErrorStatistics, EmptyAndInvalid) {
  ErrorStatistics s;
  EXPECT_TRUE(std::isnan(s.mean()));
  EXPECT_TRUE(std::isnan(s.median()));
  s.add(1.0);
  EXPECT_TRUE(std::isnan(s.stddev()));
  EXPECT_THROW(s.add(NAN), std::invalid_argument);
  EXPECT_THROW(ErrorStatistics({1.0, INFINITY}), std::invalid_argument);
}

TEST(ProgressBar, SilentWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    rfid_core::ProgressBar bar("learning", 100, f);
    EXPECT_FALSE(bar.enabled());
    for (int i = 0; i <= 100; ++i) bar.update(i);
  }
  EXPECT_EQ(std::ftell(f), 0L);
  std::fclose(f);
}
