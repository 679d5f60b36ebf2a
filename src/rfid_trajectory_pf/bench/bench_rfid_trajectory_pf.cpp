// Speed of the trajectory filter's correction step (thread CPU time, reported as manual time) (candidate search in the inverted index, reweighting
// through the ancestry tree's level-ancestor queries, resampling when due) as a function of the number of
// particles N and of the number t of earlier fingerprints.
//
// The history is synthetic but shaped like a robot's: it drives along a line of "places" (0.3 m apart,
// one inventory per place, ~20 tag/antenna keys seen per place, shared with the neighbouring places) in
// out-and-back legs of 100 places, so that each fingerprint has similarity candidates from the outbound
// pass, corrections and resamplings happen, and the lineages coalesce as in a real run.
//   BM_CorrectionStep/N/t:        exploration — the robot keeps reaching new places (a warehouse day):
//                                 every key's posting list stays short, whatever t.
//   BM_CorrectionStepRevisit/N/t: the same 300 places over and over (one building all day): posting lists
//                                 grow with t, the index's cost with them (still ≪ the paper's linear scan).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rfid_sensor_model/FingerprintModel.h"
#include "rfid_trajectory_pf/TrajectoryFilter.h"

using namespace rfid_trajectory_pf;

namespace {

std::shared_ptr<const rfid_sensor_model::FingerprintModel> model() {
  // p(Z = k | d): Gaussian in d whose width shrinks with k, shaped like Vorst & Zell's Fig. 2.
  const int k_max = 30, bins = 101;
  const double step = 0.1;
  std::vector<double> table;
  for (int k = 0; k <= k_max; ++k) {
    const double sigma = 3.0 / (1.0 + 0.3 * k);
    for (int i = 0; i < bins; ++i) table.push_back(std::exp(-0.5 * std::pow(i * step / sigma, 2)) / sigma);
  }
  // The Jaccard tables (rows = Jaccard bins) of the same shape: the default similarity reads them.
  auto m = std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table);
  m->setJaccard(std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table));
  m->setTagJaccard(std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table));
  return m;
}

class SyntheticHistory {
 public:
  explicit SyntheticHistory(long period) : period_(period) {}

  // Place index and odometry increment of step t: legs of 100 places out, 100 back.
  long place(long t) const {
    const long leg = t / 100, i = t % 100;
    const long base = (leg / 2) * 100;  // each out-and-back pair advances by 100 new places
    const long p = (leg % 2 == 0) ? base + i : base + 99 - i;
    return period_ > 0 ? p % period_ : p;
  }
  // Increment from place(t - 1) to place(t) in the robot frame (heading +x out, -x back).
  Pose2 increment(long t) const {
    if (t % 200 == 100) return {0.0, 0.0, M_PI};   // end of the outbound leg: turn on the spot
    if (t % 200 == 0 && t > 0) {                    // on to the next pair of legs
      const double dx = 0.3 * static_cast<double>(place(t) - place(t - 1));
      return {-dx, 0.0, M_PI};                      // facing -x: drive there, then turn round
    }
    return {0.3, 0.0, 0.0};
  }
  rfid_sensor_model::Fingerprint fingerprint(long t, double stamp) {
    rfid_sensor_model::Fingerprint f;
    f.stamp = stamp;
    const long p = place(t);
    for (long q = p - 2; q <= p + 2; ++q)
      for (int tag = 0; tag < 2; ++tag)
        for (std::uint16_t ant = 0; ant < 2; ++ant)
          if (drop_(rng_) > 0.2)
            f.keys.push_back(rfid_sensor_model::makeTagAntennaKey(static_cast<std::uint32_t>((q + 10) * 2 + tag), ant));
    f.normalize();
    return f;
  }

 private:
  long period_;
  std::mt19937 rng_{9};
  std::uniform_real_distribution<double> drop_{0.0, 1.0};
};

// The shipped defaults (TrajectoryFilterParams: EQU, ESS guard 0.5, e_min 5, candidates >= 60 s old, heading
// cue), or the paper's rule (EQU, no guard, e_min 5, candidates >= 10 s old, no heading cue).
void runCorrection(benchmark::State& state, long period, bool paper) {
  const int n = static_cast<int>(state.range(0));
  const long history = state.range(1);
  TrajectoryFilterParams p;
  p.particles = n;
  if (paper) {
    p.similarity = Similarity::kEqu;
    p.min_ess_ratio = 0.0;
    p.e_min = 5;
    p.candidate_min_age = 10.0;
    p.heading_cue = false;
  }
  // What the numbers time: the correction step's thread CPU time (candidate search; on steps with a
  // candidate also reweighting, normalisation, the ESS guard and resampling when due), not the prediction.
  state.SetLabel(std::string("Time: correction step CPU per step; us_per_reweighting: per step with a candidate; ") +
                 (paper ? "paper's rule (equ)" : "defaults (" + similarityName(p.similarity) + ")"));
  TrajectoryFilter filter(model(), p);
  // The history's two antennas, mounted as Vorst's pairs (45° to either side): with the defaults the
  // heading cue searches each round twice more (keys moved by ±90°) and weighs the turn of what it finds.
  filter.setAntennaMount(0, {M_PI / 4, 0.95});
  filter.setAntennaMount(1, {-M_PI / 4, 0.95});
  SyntheticHistory world(period);
  filter.reset({}, 0.0);
  long t = 0;
  double stamp = 0.0;
  for (; t < history; ++t) {
    stamp += 0.7;
    const auto f = world.fingerprint(t, stamp);
    filter.step(stamp, world.increment(t), &f);
  }
  std::size_t corrections = 0, candidates = 0, rotated = 0;
  double corrected_seconds = 0.0;
  for (auto _ : state) {
    stamp += 0.7;
    const auto f = world.fingerprint(t, stamp);
    const auto report = filter.step(stamp, world.increment(t), &f);
    ++t;
    corrections += report.corrected;
    rotated += report.corrected && report.candidates_rotated > 0;
    candidates += report.candidates;
    if (report.corrected) corrected_seconds += report.correction_seconds;
    state.SetIterationTime(report.correction_seconds);
  }
  state.counters["fingerprints"] = static_cast<double>(filter.index().size());
  state.counters["corrected_share"] = static_cast<double>(corrections) / state.iterations();
  // Time of the steps that reweighted (had a similarity candidate); "Time" averages over all steps.
  state.counters["us_per_reweighting"] = corrections > 0 ? 1e6 * corrected_seconds / corrections : 0.0;
  state.counters["postings_visited"] = static_cast<double>(filter.index().lastPostingsVisited());
  state.counters["live_nodes"] = static_cast<double>(filter.tree().liveNodes());
  state.counters["resamplings"] = static_cast<double>(filter.resamplings());
  state.counters["rotated_share"] = corrections > 0 ? static_cast<double>(rotated) / corrections : 0.0;
}

void BM_CorrectionStep(benchmark::State& state) { runCorrection(state, 0, false); }
void BM_CorrectionStepRevisit(benchmark::State& state) { runCorrection(state, 300, false); }
void BM_CorrectionStepPaper(benchmark::State& state) { runCorrection(state, 0, true); }

}  // namespace

// BM_CorrectionStep/1000 after 10,000 earlier fingerprints is the headline number (issue target 0.3 ms).
BENCHMARK(BM_CorrectionStep)
    ->ArgNames({"N", "t"})
    ->Args({1000, 10000})
    ->Args({1000, 1000})
    ->Args({1000, 100000})
    ->Args({30, 10000})
    ->Args({100, 10000})
    ->Args({300, 10000})
    ->Args({3000, 10000})
    ->Iterations(400)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CorrectionStepPaper)
    ->ArgNames({"N", "t"})
    ->Args({1000, 1000})
    ->Args({1000, 10000})
    ->Args({1000, 100000})
    ->Iterations(400)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CorrectionStepRevisit)
    ->ArgNames({"N", "t"})
    ->Args({1000, 1000})
    ->Args({1000, 10000})
    ->Args({1000, 100000})
    ->Iterations(400)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
