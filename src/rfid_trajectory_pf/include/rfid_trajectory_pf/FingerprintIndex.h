// The earlier fingerprints of a run, searchable by similarity (Vorst & Zell, Fig. 3). The paper compares
// the new fingerprint with all t earlier ones; here an inverted index (tag × antenna key → ids of the
// fingerprints containing it) counts EQU only for fingerprints that share at least one key, so a search
// costs the summed length of the posting lists of the keys in view, not t.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "rfid_sensor_model/Fingerprint.h"

namespace rfid_trajectory_pf {

struct SimilarityCandidate {
  std::uint32_t fingerprint = 0;  // id in the index (order of addition)
  int equ = 0;                    // EQU with the query
  int size = 0;                   // keys of the candidate fingerprint (for the Jaccard index)
};

// How candidates are ranked for the s_max slots.
enum class CandidateRanking {
  kEqu,      // most shared keys first (the paper)
  kJaccard,  // largest shared / (n_query + n_candidate - shared) first
};

class FingerprintIndex {
 public:
  // Adds a normalized fingerprint recorded at filter step `step`; returns its id (0, 1, 2, …).
  std::uint32_t add(const rfid_sensor_model::Fingerprint& fingerprint, std::uint32_t step);

  // The fingerprints with id in [oldestRemembered(), end_id) and EQU(query, ·) >= e_min, the s_max best:
  // highest EQU first, ties to the older fingerprint (a revisit after a long loop is what corrects drift).
  // `query` must be normalized.
  void findCandidates(const rfid_sensor_model::Fingerprint& query, int e_min, int s_max, std::uint32_t end_id,
                      std::vector<SimilarityCandidate>& out,
                      CandidateRanking ranking = CandidateRanking::kEqu) const;

  // Oblivion: fingerprints with id < first are never returned again and their postings are released.
  void forgetBefore(std::uint32_t first);
  std::uint32_t oldestRemembered() const { return oldest_; }

  std::uint32_t size() const { return static_cast<std::uint32_t>(steps_.size()); }
  std::uint32_t step(std::uint32_t id) const { return steps_[id]; }
  double stamp(std::uint32_t id) const { return stamps_[id]; }
  std::size_t keyCount() const { return postings_.size(); }
  std::size_t postingCount() const { return posting_count_; }
  // Postings visited by the last findCandidates (the cost of the search).
  std::size_t lastPostingsVisited() const { return last_visited_; }

 private:
  void compact();

  std::unordered_map<rfid_sensor_model::TagAntennaKey, std::vector<std::uint32_t>> postings_;
  std::vector<std::uint32_t> steps_;
  std::vector<double> stamps_;
  std::vector<std::uint32_t> sizes_;
  std::uint32_t oldest_ = 0;
  std::uint32_t compacted_up_to_ = 0;
  std::size_t posting_count_ = 0;
  mutable std::vector<std::uint16_t> counts_;
  mutable std::vector<std::uint32_t> touched_;
  mutable std::size_t last_visited_ = 0;
};

}  // namespace rfid_trajectory_pf
