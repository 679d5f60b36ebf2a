#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "rfid_tag_mapper/KldSampler.h"

using rfid_tag_mapper::KldParams;
using rfid_tag_mapper::KldSampler;
using rfid_tag_mapper::SplitMix64;

TEST(KldSampler, RequiredDrawsFollowEquation7) {
  KldParams p;  // delta 0.01, epsilon 0.01
  KldSampler kld(p);
  EXPECT_DOUBLE_EQ(kld.requiredDraws(1), 0.0);
  EXPECT_NEAR(kld.requiredDraws(2), 6.634897 / 0.02, 1e-3);   // chi2(1, 0.99) / (2 eps)
  EXPECT_NEAR(kld.requiredDraws(11), 23.209251 / 0.02, 1e-3);  // chi2(10, 0.99)
  EXPECT_NEAR(kld.requiredDraws(101), 135.806723 / 0.02, 1e-2);
}

TEST(KldSampler, NeverSelectsAParticleTwice) {
  KldParams p;
  p.k_min = 300;
  KldSampler kld(p);
  SplitMix64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> w(5000);
    for (auto& v : w) v = std::pow(u(rng), 8.0);  // skewed: many duplicate draws
    const auto sel = kld.select(w, [](int i) { return static_cast<std::uint64_t>(i / 50); }, rng);
    const std::set<int> unique(sel.indices.begin(), sel.indices.end());
    EXPECT_EQ(unique.size(), sel.indices.size());
    EXPECT_GE(sel.indices.size(), 300u);
    for (int i : sel.indices) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, 5000);
    }
    EXPECT_GE(sel.draws, static_cast<long long>(sel.indices.size()) - 300);
  }
}

TEST(KldSampler, OneBinStopsAtKMin) {
  // k = 1 gives n_chi = 0: only k_min keeps particles.
  KldParams p;
  p.k_min = 25;
  KldSampler kld(p);
  SplitMix64 rng(1);
  const auto sel = kld.select(std::vector<double>(1000, 1.0), [](int) { return std::uint64_t{0}; }, rng);
  EXPECT_EQ(sel.indices.size(), 25u);
  EXPECT_EQ(sel.bins, 1);
}

TEST(KldSampler, RespectsNMax) {
  KldParams p;
  p.k_min = 2;  // k_min = 1 would stop at the first draw: one bin needs n_chi(1) = 0 draws
  p.n_max = 50;
  KldSampler kld(p);
  SplitMix64 rng(3);
  // Every particle its own bin: n_chi grows past 1000 while n_max = 50 stops the draws.
  const auto sel = kld.select(std::vector<double>(1000, 1.0), [](int i) { return static_cast<std::uint64_t>(i); }, rng);
  EXPECT_EQ(sel.draws, 50);
  EXPECT_LE(sel.indices.size(), 50u);
  EXPECT_GE(sel.indices.size(), 40u);  // 50 draws from 1000 equal weights repeat rarely
}

TEST(KldSampler, KMinIsKeptEvenWhenTheWeightIsConcentrated) {
  KldParams p;
  p.k_min = 100;
  p.n_max = 1000;
  KldSampler kld(p);
  SplitMix64 rng(5);
  std::vector<double> w(1000, 1e-12);
  for (int i = 0; i < 10; ++i) w[i * 100] = 1.0;
  const auto sel = kld.select(w, [](int i) { return static_cast<std::uint64_t>(i); }, rng);
  EXPECT_EQ(sel.indices.size(), 100u);
  const std::set<int> chosen(sel.indices.begin(), sel.indices.end());
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(chosen.count(i * 100)) << "heavy particle " << i * 100;
  EXPECT_EQ(sel.draws, 1000);  // n_max reached on duplicates of the heavy particles
}

TEST(KldSampler, ZeroWeightsAreNeverSelected) {
  KldParams p;
  p.k_min = 1000;
  KldSampler kld(p);
  SplitMix64 rng(9);
  std::vector<double> w(400, 0.0);
  for (int i = 0; i < 400; i += 2) w[i] = 1.0;
  const auto sel = kld.select(w, [](int) { return std::uint64_t{0}; }, rng);
  EXPECT_EQ(sel.indices.size(), 200u);  // k_min capped by the particles that have weight
  for (int i : sel.indices) EXPECT_EQ(i % 2, 0);
}

// The geometric skipping must reproduce the literal loop: draw with replacement, skip duplicates.
TEST(KldSampler, SameDistributionAsTheLiteralLoop) {
  KldParams p;
  p.k_min = 5;
  p.epsilon = 0.2;
  p.n_max = 100000;
  const int n = 200;
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = (i % 7 == 0) ? 20.0 : 1.0 + i % 3;
  const auto bin_of = [](int i) { return static_cast<std::uint64_t>(i / 20); };
  KldSampler fast(p), literal_kld(p);
  SplitMix64 rng(11);
  const int trials = 3000;
  double sum_fast = 0, sum_fast2 = 0, sum_lit = 0, sum_lit2 = 0, draws_fast = 0, draws_lit = 0;
  std::discrete_distribution<int> draw(w.begin(), w.end());
  for (int t = 0; t < trials; ++t) {
    const auto sel = fast.select(w, bin_of, rng);
    sum_fast += sel.indices.size();
    sum_fast2 += double(sel.indices.size()) * sel.indices.size();
    draws_fast += sel.draws;
    std::vector<bool> chosen(n, false);
    std::set<std::uint64_t> bins;
    long long draws = 0, kept = 0;
    while (true) {
      const int i = draw(rng);
      ++draws;
      if (!chosen[i]) {
        chosen[i] = true;
        ++kept;
        bins.insert(bin_of(i));
      }
      const double n_chi = std::ceil(literal_kld.requiredDraws(static_cast<int>(bins.size())));
      if (draws >= p.n_max || (kept >= p.k_min && draws >= n_chi) || kept == n) break;
    }
    sum_lit += kept;
    sum_lit2 += double(kept) * kept;
    draws_lit += draws;
  }
  const double mean_fast = sum_fast / trials, mean_lit = sum_lit / trials;
  const double var = 0.5 * (sum_fast2 / trials - mean_fast * mean_fast + sum_lit2 / trials - mean_lit * mean_lit);
  const double se = std::sqrt(2.0 * var / trials);
  EXPECT_GT(mean_fast, 10.0);  // the test is about a real number of selections
  EXPECT_NEAR(mean_fast, mean_lit, 4.0 * se + 1e-9) << "kept: fast " << mean_fast << " literal " << mean_lit;
  EXPECT_NEAR(draws_fast / trials, draws_lit / trials, 0.05 * draws_lit / trials);
}
