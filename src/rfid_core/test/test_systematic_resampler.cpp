#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rfid_core/SystematicResampler.h"

using rfid_core::SystematicResampler;

TEST(SystematicResampler, HandCheckedExample) {
  // Pointers at 0.1, 0.35, 0.6, 0.85 through cumulative weights 0.5, 0.75, 0.75, 1.0.
  const std::vector<double> w = {0.5, 0.25, 0.0, 0.25};
  std::vector<int> src;
  SystematicResampler::resample(w, 0.1, src);
  EXPECT_EQ(src, (std::vector<int>{0, 0, 1, 3}));
}

TEST(SystematicResampler, ThinsAndGrowsToAnyCount) {
  const std::vector<double> w = {0.5, 0.25, 0.0, 0.25};
  std::vector<int> src;
  // 2 pointers at 0.2, 0.7 (cumulative 0.5, 0.75, 0.75, 1.0).
  SystematicResampler::resample(w, 0.2, src, 2);
  EXPECT_EQ(src, (std::vector<int>{0, 1}));
  // 8 pointers at 0.05 + i/8: 0.05 .. 0.425 -> 0 (4 copies), 0.55, 0.675 -> 1, 0.8, 0.925 -> 3.
  SystematicResampler::resample(w, 0.05, src, 8);
  EXPECT_EQ(src, (std::vector<int>{0, 0, 0, 0, 1, 1, 3, 3}));
}

TEST(SystematicResampler, CopiesAreFloorOrCeilOfExpectation) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 500;
  std::vector<double> mean_copies(n, 0.0);
  std::vector<double> w(n);
  double sum = 0;
  for (auto& x : w) sum += (x = std::pow(u(rng), 4.0));
  for (auto& x : w) x /= sum;
  const int trials = 400;
  std::vector<int> src;
  for (int trial = 0; trial < trials; ++trial) {
    SystematicResampler::resample(w, u(rng) / n, src);
    ASSERT_EQ(src.size(), std::size_t(n));
    std::vector<int> copies(n, 0);
    for (int s : src) ++copies[s];
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(copies[i], std::floor(n * w[i] - 1e-9)) << i;
      ASSERT_LE(copies[i], std::ceil(n * w[i] + 1e-9)) << i;
      mean_copies[i] += copies[i] / double(trials);
    }
  }
  // Unbiased: the mean number of copies is N·w_i (within sampling error of a Bernoulli, 400 trials).
  for (int i = 0; i < n; ++i) EXPECT_NEAR(mean_copies[i], n * w[i], 0.08) << i;
}
