#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "rfid_trajectory_pf/FingerprintIndex.h"

using namespace rfid_trajectory_pf;
using rfid_sensor_model::Fingerprint;

namespace {
Fingerprint randomFingerprint(std::mt19937& rng, int pool, int size, double stamp) {
  std::uniform_int_distribution<int> tag(0, pool - 1), ant(0, 3);
  Fingerprint f;
  f.stamp = stamp;
  for (int i = 0; i < size; ++i)
    f.keys.push_back(rfid_sensor_model::makeTagAntennaKey(tag(rng), static_cast<std::uint16_t>(ant(rng))));
  f.normalize();
  return f;
}

// The paper's Fig. 3: EQU with every earlier fingerprint, keep >= e_min, best s_max.
std::vector<SimilarityCandidate> scan(const std::vector<Fingerprint>& all, const Fingerprint& q, int e_min,
                                      int s_max, std::uint32_t begin, std::uint32_t end) {
  std::vector<SimilarityCandidate> out;
  for (std::uint32_t j = begin; j < end; ++j) {
    const int e = rfid_sensor_model::equ(q, all[j]);
    if (e >= e_min) out.push_back({j, e});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SimilarityCandidate& a, const SimilarityCandidate& b) { return a.equ > b.equ; });
  if (out.size() > std::size_t(s_max)) out.resize(s_max);
  return out;
}
}  // namespace

TEST(FingerprintIndex, HandCheckedCandidates) {
  FingerprintIndex index;
  Fingerprint a, b, c, q;
  a.keys = {1, 2, 3, 4, 5, 6};
  b.keys = {4, 5, 6, 7};
  c.keys = {1, 2, 3, 4, 5, 6, 7};
  q.keys = {2, 3, 4, 5, 6, 7, 8};
  index.add(a, 0);
  index.add(b, 1);
  index.add(c, 2);
  std::vector<SimilarityCandidate> out;
  index.findCandidates(q, 4, 10, index.size(), out);  // EQU: a 5, b 4, c 6
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].fingerprint, 2u);
  EXPECT_EQ(out[0].equ, 6);
  EXPECT_EQ(out[1].fingerprint, 0u);
  EXPECT_EQ(out[2].equ, 4);
  index.findCandidates(q, 5, 1, index.size(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingerprint, 2u);
  index.findCandidates(q, 5, 10, 2, out);  // c too recent
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingerprint, 0u);
  index.forgetBefore(1);  // a forgotten
  index.findCandidates(q, 4, 10, 2, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingerprint, 1u);
  // Cost: keys 2..7 of q have postings {a,c},{a,c},{a,b,c}x3,{b,c} before id 2, minus forgotten a.
  EXPECT_EQ(index.lastPostingsVisited(), 4u);
}

TEST(FingerprintIndex, JaccardRankingPrefersTheCloserRoundOverTheBiggerOne) {
  FingerprintIndex index;
  Fingerprint big, small, q;
  big.keys = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // shares 5 with q: J = 5 / (6 + 12 - 5) = 5/13
  small.keys = {1, 2, 3, 4};                           // shares 4 with q: J = 4 / (6 + 4 - 4) = 4/6
  q.keys = {1, 2, 3, 4, 5, 20};
  index.add(big, 0);
  index.add(small, 1);
  std::vector<SimilarityCandidate> out;
  index.findCandidates(q, 2, 1, index.size(), out);  // EQU (the paper): the big round
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingerprint, 0u);
  EXPECT_EQ(out[0].size, 12);
  index.findCandidates(q, 2, 1, index.size(), out, CandidateRanking::kJaccard);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fingerprint, 1u);
  EXPECT_EQ(out[0].equ, 4);
  EXPECT_EQ(out[0].size, 4);
}

TEST(FingerprintIndex, MatchesBruteForceScan) {
  std::mt19937 rng(11);
  FingerprintIndex index;
  std::vector<Fingerprint> all;
  std::uniform_int_distribution<int> size(0, 30);
  int compared = 0;
  for (int t = 0; t < 3000; ++t) {
    const Fingerprint f = randomFingerprint(rng, 300, size(rng), t);
    if (t % 50 == 49) {
      for (int e_min : {1, 3, 5}) {
        for (int s_max : {1, 3, 1000}) {
          const std::uint32_t end = index.size() - std::min<std::uint32_t>(index.size(), 10);
          std::vector<SimilarityCandidate> got;
          index.findCandidates(f, e_min, s_max, end, got);
          const auto want = scan(all, f, e_min, s_max, index.oldestRemembered(), end);
          ASSERT_EQ(got.size(), want.size()) << t;
          for (std::size_t i = 0; i < got.size(); ++i) {
            EXPECT_EQ(got[i].fingerprint, want[i].fingerprint);
            EXPECT_EQ(got[i].equ, want[i].equ);
          }
          compared += static_cast<int>(got.size());
        }
      }
    }
    if (t == 2000) index.forgetBefore(1500);  // oblivion mid-run, also checked against the scan
    index.add(f, t);
    all.push_back(f);
  }
  EXPECT_GT(compared, 1000);  // the comparison covered real candidates
}
