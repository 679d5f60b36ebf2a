#include "rfid_trajectory_pf/FingerprintIndex.h"

#include <algorithm>
#include <limits>

namespace rfid_trajectory_pf {

std::uint32_t FingerprintIndex::add(const rfid_sensor_model::Fingerprint& fingerprint, std::uint32_t step) {
  const auto id = static_cast<std::uint32_t>(steps_.size());
  steps_.push_back(step);
  stamps_.push_back(fingerprint.stamp);
  sizes_.push_back(static_cast<std::uint32_t>(fingerprint.keys.size()));
  counts_.push_back(0);
  for (const auto key : fingerprint.keys) {
    auto& list = postings_[key];
    if (list.empty() || list.back() != id) {  // tolerate a key given twice
      list.push_back(id);
      ++posting_count_;
    }
  }
  return id;
}

void FingerprintIndex::findCandidates(const rfid_sensor_model::Fingerprint& query, int e_min, int s_max,
                                      std::uint32_t end_id, std::vector<SimilarityCandidate>& out,
                                      CandidateRanking ranking) const {
  out.clear();
  touched_.clear();
  last_visited_ = 0;
  end_id = std::min(end_id, size());
  if (end_id <= oldest_ || s_max <= 0) return;
  for (const auto key : query.keys) {
    const auto it = postings_.find(key);
    if (it == postings_.end()) continue;
    const auto& list = it->second;
    auto p = oldest_ > compacted_up_to_ ? std::lower_bound(list.begin(), list.end(), oldest_) : list.begin();
    for (; p != list.end() && *p < end_id; ++p) {
      ++last_visited_;
      if (counts_[*p]++ == 0) touched_.push_back(*p);
    }
  }
  const int threshold = std::max(e_min, 1);
  for (const auto id : touched_) {
    const int count = counts_[id];
    counts_[id] = 0;
    if (count >= threshold) out.push_back({id, count, static_cast<int>(sizes_[id])});
  }
  const long long n_query = static_cast<long long>(query.keys.size());
  const auto rank = [&](auto better) {
    if (out.size() > static_cast<std::size_t>(s_max)) {
      std::partial_sort(out.begin(), out.begin() + s_max, out.end(), better);
      out.resize(s_max);
    } else {
      std::sort(out.begin(), out.end(), better);
    }
  };
  if (ranking == CandidateRanking::kJaccard) {
    // a.equ / union_a > b.equ / union_b, cross-multiplied in integers (exact ties go to the older one).
    rank([n_query](const SimilarityCandidate& a, const SimilarityCandidate& b) {
      const long long lhs = static_cast<long long>(a.equ) * (n_query + b.size - b.equ);
      const long long rhs = static_cast<long long>(b.equ) * (n_query + a.size - a.equ);
      return lhs != rhs ? lhs > rhs : a.fingerprint < b.fingerprint;
    });
  } else {
    rank([](const SimilarityCandidate& a, const SimilarityCandidate& b) {
      return a.equ != b.equ ? a.equ > b.equ : a.fingerprint < b.fingerprint;
    });
  }
}

void FingerprintIndex::forgetBefore(std::uint32_t first) {
  oldest_ = std::max(oldest_, std::min(first, size()));
  // Releasing memory costs a pass over all postings: do it when a good part of them is forgotten.
  if (oldest_ - compacted_up_to_ >= std::max<std::uint32_t>(1024, (size() - compacted_up_to_) / 4)) compact();
}

void FingerprintIndex::compact() {
  for (auto it = postings_.begin(); it != postings_.end();) {
    auto& list = it->second;
    const auto keep = std::lower_bound(list.begin(), list.end(), oldest_);
    posting_count_ -= static_cast<std::size_t>(keep - list.begin());
    list.erase(list.begin(), keep);
    if (list.empty()) {
      it = postings_.erase(it);
    } else {
      list.shrink_to_fit();
      ++it;
    }
  }
  compacted_up_to_ = oldest_;
}

}  // namespace rfid_trajectory_pf
