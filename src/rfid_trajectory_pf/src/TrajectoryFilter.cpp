#include "rfid_trajectory_pf/TrajectoryFilter.h"

#include "rfid_core/ParameterTable.h"

#include <algorithm>
#include <ctime>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>
#include <stdexcept>

#include "rfid_core/SystematicResampler.h"

namespace rfid_trajectory_pf {


Similarity parseSimilarity(const std::string& name) {
  if (name == "equ") return Similarity::kEqu;
  if (name == "jaccard") return Similarity::kJaccard;
  if (name == "tag_jaccard") return Similarity::kTagJaccard;
  throw std::invalid_argument("parameter similarity = '" + name + "' is none of equ, jaccard, tag_jaccard");
}

std::string similarityName(Similarity s) {
  switch (s) {
    case Similarity::kJaccard: return "jaccard";
    case Similarity::kTagJaccard: return "tag_jaccard";
    case Similarity::kEqu: break;
  }
  return "equ";
}

void TrajectoryFilterParams::addParameters(rfid_core::ParameterTable& t) {
  t.add("particles", particles, 1, 10000000, "N, particles (paper: 1000)");
  t.add("e_min", e_min, 1, 10000, "minimal shared keys of a similarity candidate (paper: 5 tag/antenna pairs)");
  t.add("s_max", s_max, 1, 10000, "candidates used per correction (paper: 1)");
  t.add("resample_threshold", resample_threshold, 0.0, 1.0, "resample when N_eff < threshold x N (paper: 0.05)");
  t.add("candidate_min_age", candidate_min_age, 0.0, 1e9, "s; younger fingerprints are no candidates");
  t.add("candidate_axis_tolerance", candidate_axis_tolerance, 1e-6, M_PI / 2,
        "rad; a candidate is used if the heading change since it lies within this of 0 or pi (pi/2: all)");
  t.add("oblivion_age", oblivion_age, 0.0, 1e12, "s; > 0 forgets older fingerprints (0: keep all)");
  t.add("seed", seed, 2147483647, "random seed of the filter");
  t.addChoice<Similarity>("similarity", similarity,
                          {{"equ", Similarity::kEqu}, {"jaccard", Similarity::kJaccard},
                           {"tag_jaccard", Similarity::kTagJaccard}},
                          "fingerprint similarity (equ: the paper)");
  t.add("min_ess_ratio", min_ess_ratio, 0.0, 0.999,
        "tempers a correction so that N_eff stays >= this x N_eff before (0: off, the paper)");
  t.add("min_evidence_ratio", min_evidence_ratio, 0.0, 0.999,
        "skips a candidate no particle supports, relative to the model's peak (0: off, the paper)");
  t.add("heading_cue", heading_cue,
        "also match revisits at another heading by the antennas that saw the shared tags (needs the antennas' tf)");
  t.add("heading_cue_sigma", heading_cue_sigma, 1e-3, M_PI,
        "rad; spread of the heading cue's relative-heading term (about the antenna beam's half width)");
  t.add("heading_cue_tolerance", heading_cue_tolerance, 1e-3, M_PI / 2 - 1e-3,
        "rad; two antennas whose yaws differ by less look the same way");
  motion.addParameters(t, "motion/");
}

void TrajectoryFilterParams::validate() const {
  TrajectoryFilterParams copy = *this;
  rfid_core::ParameterTable t("trajectory filter");
  copy.addParameters(t);
  t.validate();
}

TrajectoryFilter::TrajectoryFilter(std::shared_ptr<const rfid_sensor_model::FingerprintModel> model,
                                   const TrajectoryFilterParams& params)
    : model_(std::move(model)), params_(params), motion_((params.validate(), params.motion)) {
  if (!model_) throw std::invalid_argument("TrajectoryFilter: no fingerprint model");
  switch (params_.similarity) {
    case Similarity::kEqu: table_ = model_.get(); break;
    case Similarity::kJaccard: table_ = model_->jaccard().get(); break;
    case Similarity::kTagJaccard: table_ = model_->tagJaccard().get(); break;
  }
  if (table_ == nullptr)
    throw std::invalid_argument("parameter similarity = " + similarityName(params_.similarity) +
                                ": the fingerprint model has no Jaccard tables (learned before they existed: "
                                "relearn it with learn_fingerprint_model, or use similarity equ)");
  row_max_.assign(table_->kMax() + 1, 0.0);
  for (int k = 0; k <= table_->kMax(); ++k)
    for (int c = 0; c < table_->distanceBins(); ++c)
      row_max_[k] = std::max(row_max_[k], table_->table()[static_cast<std::size_t>(k) * table_->distanceBins() + c]);
  reset(Pose2{}, 0.0);
}

void TrajectoryFilter::reset(const Pose2& initial, double stamp) {
  tree_.clear();
  index_ = FingerprintIndex{};
  rng_.seed(params_.seed);
  const int n = params_.particles;
  const auto root = tree_.createRoot(initial);
  leaves_.assign(n, root);
  for (int i = 1; i < n; ++i) tree_.retain(root);
  weights_.assign(n, 1.0 / n);
  stamps_.assign(1, stamp);
  best_ = 0;
  resamplings_ = corrections_ = 0;
}

StepReport TrajectoryFilter::step(double stamp, const Pose2& u,
                                  const rfid_sensor_model::Fingerprint* fingerprint) {
  if (!(stamp > stamps_.back()))
    throw std::invalid_argument("TrajectoryFilter::step: stamp " + std::to_string(stamp) +
                                " not after the previous step " + std::to_string(stamps_.back()));
  for (auto& leaf : leaves_) {
    const auto child = tree_.createChild(leaf, motion_.sample(tree_.pose(leaf), u, rng_));
    tree_.release(leaf);
    leaf = child;
  }
  stamps_.push_back(stamp);
  StepReport report;
  report.stamp = stamp;
  if (fingerprint != nullptr && !fingerprint->keys.empty()) correct(*fingerprint, report);
  report.effective_sample_size = effectiveSampleSize();
  return report;
}

namespace {
// CPU time of this thread: on a shared machine the wall clock would count other processes' time slices.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

void TrajectoryFilter::correct(const rfid_sensor_model::Fingerprint& fingerprint, StepReport& report) {
  const double start = threadCpuSeconds();
  const double stamp = stamps_.back();
  const auto step_now = static_cast<std::uint32_t>(stamps_.size() - 1);
  if (params_.oblivion_age > 0.0) {
    std::uint32_t first = index_.oldestRemembered();
    while (first < index_.size() && index_.stamp(first) < stamp - params_.oblivion_age) ++first;
    index_.forgetBefore(first);
  }
  // Candidates must be older than candidate_min_age: the ids are in time order, so this is a prefix.
  std::uint32_t end_id = index_.size();
  while (end_id > 0 && index_.stamp(end_id - 1) > stamp - params_.candidate_min_age) --end_id;
  const rfid_sensor_model::Fingerprint* query = &fingerprint;
  if (params_.similarity == Similarity::kTagJaccard) {
    // Tag keys: the antenna bits cleared, so a tag read by any antenna is one key.
    query_.stamp = fingerprint.stamp;
    query_.keys.clear();
    for (const auto key : fingerprint.keys) query_.keys.push_back(key & ~rfid_sensor_model::TagAntennaKey{0xFFFF});
    query_.normalize();
    query = &query_;
  }
  const auto ranking =
      params_.similarity == Similarity::kEqu ? CandidateRanking::kEqu : CandidateRanking::kJaccard;
  index_.findCandidates(*query, params_.e_min, params_.s_max, end_id, candidates_, ranking);
  const int query_size = static_cast<int>(query->keys.size());
  candidate_turns_.assign(candidates_.size(), 0.0);
  candidate_query_sizes_.assign(candidates_.size(), query_size);
  if (params_.heading_cue && !cue_turns_.empty()) findRotatedCandidates(*query, end_id);
  index_.add(*query, step_now);

  // π/2 (to the 10 digits a parameter file holds) keeps every candidate: no need to walk the tree for it.
  if (params_.candidate_axis_tolerance < M_PI / 2 - 1e-9) dropTurnedCandidates(report);
  report.candidates = static_cast<int>(candidates_.size());
  if (!candidates_.empty()) {
    report.best_equ = candidates_.front().equ;
    report.best_candidate_stamp = index_.stamp(candidates_.front().fingerprint);
    const int n = particleCount();
    log_likelihoods_.assign(n, 0.0);
    candidate_likelihoods_.resize(n);
    int used = 0;
    const double cue_kappa = 1.0 / (params_.heading_cue_sigma * params_.heading_cue_sigma);
    constexpr double kCueFloor = 0.05;  // ε: a wrong antenna mapping costs a factor 20 at most
    for (std::size_t ci = 0; ci < candidates_.size(); ++ci) {
      const auto& c = candidates_[ci];
      const int c_query_size = candidate_query_sizes_[ci];
      const double turn = candidate_turns_[ci];
      tree_.ancestorsAt(leaves_, index_.step(c.fingerprint), ancestors_);
      double evidence = 0.0;
      for (int i = 0; i < n; ++i) {
        const Pose2& then = tree_.pose(ancestors_[i]);
        const Pose2& now = tree_.pose(leaves_[i]);
        double l = likelihood(c, c_query_size, distance(then, now));
        if (turn != 0.0)
          l *= kCueFloor + (1.0 - kCueFloor) * std::exp(cue_kappa * (std::cos(now.theta - then.theta - turn) - 1.0));
        evidence += weights_[i] * (candidate_likelihoods_[i] = l);
      }
      if (params_.min_evidence_ratio > 0.0 &&
          evidence < params_.min_evidence_ratio * row_max_[std::clamp(row(c, c_query_size), 0, table_->kMax())]) {
        ++report.candidates_skipped_misfit;
        continue;
      }
      ++used;
      if (turn != 0.0) ++report.candidates_rotated;
      for (int i = 0; i < n; ++i) log_likelihoods_[i] += std::log(candidate_likelihoods_[i]);
    }
    report.candidates = used;
    if (used == 0) {
      report.correction_seconds = threadCpuSeconds() - start;
      return;
    }
    // w · L^α, with L scaled by its largest value (one exp per particle); α = 1 unless the ESS guard
    // finds that this correction would cut N_eff below min_ess_ratio of its value.
    const double max_ll = *std::max_element(log_likelihoods_.begin(), log_likelihoods_.end());
    const auto reweight = [&](double alpha, std::vector<double>& out) {
      out.resize(n);
      double sum = 0.0, sum_sq = 0.0;
      for (int i = 0; i < n; ++i) {
        const double v = weights_[i] * std::exp(alpha * (log_likelihoods_[i] - max_ll));
        out[i] = v;
        sum += v;
        sum_sq += v * v;
      }
      return std::make_pair(sum, sum_sq);
    };
    auto [sum, sum_sq] = reweight(1.0, scratch_weights_);
    double alpha = 1.0;
    if (params_.min_ess_ratio > 0.0 && !(sum * sum >= params_.min_ess_ratio * effectiveSampleSize() * sum_sq)) {
      alpha = guardExponent(sum, sum_sq);
      std::tie(sum, sum_sq) = reweight(alpha, scratch_weights_);
    }
    report.exponent = alpha;
    if (sum > 1e-250) {
      for (int i = 0; i < n; ++i) weights_[i] = scratch_weights_[i] / sum;
    } else {  // every product underflowed: the same in log space
      for (int i = 0; i < n; ++i) scratch_weights_[i] = std::log(weights_[i]) + alpha * log_likelihoods_[i];
      const double max_log = *std::max_element(scratch_weights_.begin(), scratch_weights_.end());
      double total = 0.0;
      for (int i = 0; i < n; ++i) total += (weights_[i] = std::exp(scratch_weights_[i] - max_log));
      for (auto& w : weights_) w /= total;
    }
    report.corrected = true;
    ++corrections_;
    updateBest();
    if (effectiveSampleSize() < params_.resample_threshold * n) {
      resample();
      report.resampled = true;
    }
  }
  report.correction_seconds = threadCpuSeconds() - start;
}

int TrajectoryFilter::row(const SimilarityCandidate& c, int query_size) const {
  if (params_.similarity == Similarity::kEqu) return c.equ;
  return rfid_sensor_model::FingerprintModel::jaccardRow(c.equ, query_size, c.size, table_->kMax());
}

double TrajectoryFilter::likelihood(const SimilarityCandidate& c, int query_size, double d) const {
  return table_->likelihood(row(c, query_size), d);
}

double TrajectoryFilter::guardExponent(double sum1, double sum_sq1) const {
  const int n = particleCount();
  const double max_ll = *std::max_element(log_likelihoods_.begin(), log_likelihoods_.end());
  // log N_eff of w · L^α (w normalized), one exp per particle.
  const auto log_ess = [&](double alpha) {
    double s = 0.0, s2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double v = weights_[i] * std::exp(alpha * (log_likelihoods_[i] - max_ll));
      s += v;
      s2 += v * v;
    }
    return s2 > 0.0 ? 2.0 * std::log(s) - std::log(s2) : -1e300;
  };
  const double log_target = std::log(params_.min_ess_ratio * effectiveSampleSize());
  // α = 1 from the caller's pass (Σ v and Σ v², the same arithmetic as log_ess(1)), found infeasible.
  double hi = 1.0, g_hi = (sum_sq1 > 0.0 ? 2.0 * std::log(sum1) - std::log(sum_sq1) : -1e300) - log_target;
  if (g_hi >= 0.0) return 1.0;
  // log N_eff falls monotonically and smoothly with α. First guess from a Gaussian log-likelihood, for
  // which N_eff(α) / N_eff(0) = exp(-α² Var_w(log L)) (one pass, no exp); then false position (Illinois)
  // on the bracket, keeping the feasible end, until N_eff is within 2 % above the target.
  double mean = 0.0, var = 0.0;
  for (int i = 0; i < n; ++i) mean += weights_[i] * log_likelihoods_[i];
  for (int i = 0; i < n; ++i) var += weights_[i] * (log_likelihoods_[i] - mean) * (log_likelihoods_[i] - mean);
  double lo = 0.0, g_lo = -std::log(params_.min_ess_ratio);  // α = 0: N_eff unchanged
  double guess = var > 0.0 ? std::sqrt(g_lo / var) : 0.5;
  guess = std::clamp(guess, 1e-4, 0.999);
  const double g_guess = log_ess(guess) - log_target;
  if (g_guess >= 0.0) {
    lo = guess;
    g_lo = g_guess;
  } else {
    hi = guess;
    g_hi = g_guess;
  }
  int side = 0;
  for (int k = 0; k < 8 && g_lo > 0.02 && hi - lo > 1e-4; ++k) {
    const double mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    const double g = log_ess(mid) - log_target;
    if (g >= 0.0) {
      lo = mid;
      g_lo = g;
      if (side == 1) g_hi *= 0.5;
      side = 1;
    } else {
      hi = mid;
      g_hi = g;
      if (side == -1) g_lo *= 0.5;
      side = -1;
    }
  }
  return lo;
}

std::vector<StampedPose2D> TrajectoryFilter::smoothedTrajectory() const {
  const std::size_t steps = stamps_.size();
  std::vector<Pose2> increments(steps);  // weighted mean increment from step j - 1 to j
  // One entry per distinct node of the current depth with the summed weight of the particles below it.
  std::vector<AncestryTree::NodeId> nodes(leaves_.begin(), leaves_.end()), next;
  std::vector<double> mass(weights_.begin(), weights_.end()), next_mass;
  std::vector<int> slot(tree_.poolSize(), -1);
  Pose2 root;
  for (std::size_t depth = steps; depth-- > 0;) {
    next.clear();
    next_mass.clear();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      int& s = slot[nodes[k]];
      if (s < 0) {
        s = static_cast<int>(next.size());
        next.push_back(nodes[k]);
        next_mass.push_back(0.0);
      }
      next_mass[s] += mass[k];
    }
    for (const auto id : next) slot[id] = -1;
    nodes.swap(next);
    mass.swap(next_mass);
    if (depth == 0) {
      root = tree_.pose(nodes.front());  // one root: every particle starts there
      break;
    }
    double dx = 0, dy = 0, dth = 0, total = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Pose2 u = between(tree_.pose(tree_.parent(nodes[k])), tree_.pose(nodes[k]));
      dx += mass[k] * u.x;
      dy += mass[k] * u.y;
      dth += mass[k] * u.theta;  // increments are small turns: no wrap-around to average across
      total += mass[k];
    }
    increments[depth] = {dx / total, dy / total, dth / total};
    for (auto& id : nodes) id = tree_.parent(id);
  }
  std::vector<StampedPose2D> out(steps);
  out[0] = {stamps_[0], root};
  for (std::size_t j = 1; j < steps; ++j) out[j] = {stamps_[j], compose(out[j - 1].pose, increments[j])};
  return out;
}

void TrajectoryFilter::dropTurnedCandidates(StepReport& report) {
  const int n = particleCount();
  std::size_t keep = 0;
  for (std::size_t ci = 0; ci < candidates_.size(); ++ci) {
    const auto& c = candidates_[ci];
    const auto keep_it = [&] {
      candidates_[keep] = c;
      candidate_turns_[keep] = candidate_turns_[ci];
      candidate_query_sizes_[keep] = candidate_query_sizes_[ci];
      ++keep;
    };
    if (candidate_turns_[ci] != 0.0) {  // the heading cue's: turned by construction, and weighed by the turn
      keep_it();
      continue;
    }
    tree_.ancestorsAt(leaves_, index_.step(c.fingerprint), ancestors_);
    double sc = 0.0, ss = 0.0;  // weighted circular mean of the heading change
    for (int i = 0; i < n; ++i) {
      const double turn = tree_.pose(leaves_[i]).theta - tree_.pose(ancestors_[i]).theta;
      sc += weights_[i] * std::cos(turn);
      ss += weights_[i] * std::sin(turn);
    }
    const double turn = std::abs(std::atan2(ss, sc));  // [0, π]
    if (std::min(turn, M_PI - turn) <= params_.candidate_axis_tolerance) {
      keep_it();
    } else {
      ++report.candidates_skipped_turn;
    }
  }
  candidates_.resize(keep);
  candidate_turns_.resize(keep);
  candidate_query_sizes_.resize(keep);
}

void TrajectoryFilter::setAntennaMount(int antenna, const AntennaMount& mount) {
  if (antenna < 0 || antenna > 0xFFFF)
    throw std::invalid_argument("TrajectoryFilter::setAntennaMount: antenna id " + std::to_string(antenna) +
                                " outside [0, 65535]");
  if (!std::isfinite(mount.yaw) || !std::isfinite(mount.z))
    throw std::invalid_argument("TrajectoryFilter::setAntennaMount: antenna " + std::to_string(antenna) +
                                ": yaw and z must be finite");
  if (static_cast<std::size_t>(antenna) >= mounts_.size()) {
    mounts_.resize(antenna + 1);
    mount_known_.resize(antenna + 1, false);
  }
  mounts_[antenna] = {wrapAngle(mount.yaw), mount.z};
  mount_known_[antenna] = true;
  rebuildHeadingCue();
}

void TrajectoryFilter::rebuildHeadingCue() {
  const double tol = params_.heading_cue_tolerance;
  const int count = static_cast<int>(mounts_.size());
  cue_turns_.clear();
  cue_maps_.clear();
  // tag_jaccard drops the antenna of every read: it matches revisits at any heading already, with no
  // antenna left to tell the turn.
  if (!params_.heading_cue || params_.similarity == Similarity::kTagJaccard) return;
  for (int a = 0; a < count; ++a)
    for (int b = 0; b < count; ++b) {
      if (a == b || !mount_known_[a] || !mount_known_[b]) continue;
      // Read by a before and by b now, looking the same way: θ_now + ψ_b = θ_then + ψ_a.
      const double turn = wrapAngle(mounts_[a].yaw - mounts_[b].yaw);
      if (std::abs(turn) <= tol) continue;  // the keys as read already match these
      const bool known = std::any_of(cue_turns_.begin(), cue_turns_.end(),
                                     [&](double t) { return std::abs(wrapAngle(turn - t)) <= tol; });
      if (!known) cue_turns_.push_back(turn);
    }
  std::sort(cue_turns_.begin(), cue_turns_.end());
  cue_maps_.assign(cue_turns_.size(), std::vector<int>(count, -1));
  for (std::size_t h = 0; h < cue_turns_.size(); ++h)
    for (int b = 0; b < count; ++b) {
      if (!mount_known_[b]) continue;
      int best = -1;
      double best_dz = 0.0, best_dyaw = 0.0;
      for (int a = 0; a < count; ++a) {
        if (!mount_known_[a]) continue;
        const double dyaw = std::abs(wrapAngle(mounts_[b].yaw + cue_turns_[h] - mounts_[a].yaw));
        if (dyaw > tol) continue;
        const double dz = std::abs(mounts_[a].z - mounts_[b].z);
        if (best < 0 || dz < best_dz - 1e-9 || (dz < best_dz + 1e-9 && dyaw < best_dyaw)) {
          best = a;
          best_dz = dz;
          best_dyaw = dyaw;
        }
      }
      cue_maps_[h][b] = best;
    }
}

void TrajectoryFilter::findRotatedCandidates(const rfid_sensor_model::Fingerprint& query, std::uint32_t end_id) {
  const auto ranking =
      params_.similarity == Similarity::kEqu ? CandidateRanking::kEqu : CandidateRanking::kJaccard;
  constexpr rfid_sensor_model::TagAntennaKey kAntennaBits = 0xFFFF;
  const std::size_t identity_count = candidates_.size();  // the keys as read: ranked, best first
  for (std::size_t h = 0; h < cue_turns_.size(); ++h) {
    const auto& map = cue_maps_[h];
    rotated_query_.stamp = query.stamp;
    rotated_query_.keys.clear();
    for (const auto key : query.keys) {
      const auto antenna = static_cast<std::size_t>(key & kAntennaBits);
      if (antenna < map.size() && map[antenna] >= 0)
        rotated_query_.keys.push_back((key & ~kAntennaBits) | static_cast<rfid_sensor_model::TagAntennaKey>(map[antenna]));
    }
    rotated_query_.normalize();
    const int rotated_size = static_cast<int>(rotated_query_.keys.size());
    if (rotated_size < params_.e_min) continue;
    // A moved query shares at most its own size: if the keys as read already filled every slot with at
    // least that many (ties go to them), the search cannot change the choice. EQU ranking only; the
    // Jaccard score also depends on the sizes.
    if (ranking == CandidateRanking::kEqu && static_cast<int>(identity_count) >= params_.s_max &&
        candidates_[identity_count - 1].equ >= rotated_size)
      continue;
    index_.findCandidates(rotated_query_, params_.e_min, params_.s_max, end_id, rotated_candidates_, ranking);
    for (const auto& c : rotated_candidates_) {
      candidates_.push_back(c);
      candidate_turns_.push_back(cue_turns_[h]);
      candidate_query_sizes_.push_back(static_cast<int>(rotated_query_.keys.size()));
    }
  }
  // The s_max best over every turn, by the same ranking as the index's; ties to the keys as read, then to
  // the older fingerprint. One fingerprint counts once, with its best mapping.
  const std::size_t total = candidates_.size();
  auto& order = merge_order_;
  order.resize(total);
  std::iota(order.begin(), order.end(), 0);
  const auto score = [&](std::size_t i) {
    const auto& c = candidates_[i];
    if (ranking == CandidateRanking::kEqu) return static_cast<double>(c.equ);
    return static_cast<double>(c.equ) / static_cast<double>(candidate_query_sizes_[i] + c.size - c.equ);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double sa = score(a), sb = score(b);
    if (sa != sb) return sa > sb;
    const bool ra = candidate_turns_[a] != 0.0, rb = candidate_turns_[b] != 0.0;
    if (ra != rb) return !ra;
    return candidates_[a].fingerprint < candidates_[b].fingerprint;
  });
  auto& kept = merged_candidates_;
  auto& turns = merged_turns_;
  auto& sizes = merged_query_sizes_;
  kept.clear();
  turns.clear();
  sizes.clear();
  for (const std::size_t i : order) {
    if (static_cast<int>(kept.size()) >= params_.s_max) break;
    const bool seen = std::any_of(kept.begin(), kept.end(),
                                  [&](const SimilarityCandidate& k) { return k.fingerprint == candidates_[i].fingerprint; });
    if (seen) continue;
    kept.push_back(candidates_[i]);
    turns.push_back(candidate_turns_[i]);
    sizes.push_back(candidate_query_sizes_[i]);
  }
  candidates_.swap(kept);
  candidate_turns_.swap(turns);
  candidate_query_sizes_.swap(sizes);
}

double TrajectoryFilter::effectiveSampleSize() const { return rfid_core::effectiveSampleSize(weights_); }

void TrajectoryFilter::updateBest() {
  best_ = static_cast<int>(std::max_element(weights_.begin(), weights_.end()) - weights_.begin());
}

void TrajectoryFilter::resample() {
  const int n = particleCount();
  std::uniform_real_distribution<double> uniform(0.0, 1.0 / n);
  rfid_core::SystematicResampler::resample(weights_, uniform(rng_), sources_);
  resampled_.resize(n);
  int new_best = -1;
  for (int i = 0; i < n; ++i) {
    resampled_[i] = leaves_[sources_[i]];
    tree_.retain(resampled_[i]);
    if (sources_[i] == best_ && new_best < 0) new_best = i;
  }
  tree_.releaseAll(leaves_);
  leaves_.swap(resampled_);
  weights_.assign(n, 1.0 / n);
  // The most likely particle has weight >= 1/N and so always survives systematic resampling.
  best_ = new_best >= 0 ? new_best : 0;
  ++resamplings_;
}

std::vector<StampedPose2D> TrajectoryFilter::particleTrajectory(int i) const {
  const auto poses = tree_.path(leaves_.at(i));
  std::vector<StampedPose2D> out(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) out[k] = {stamps_[k], poses[k]};
  return out;
}

void TrajectoryFilter::meanAndCovariance(Pose2& mean, double cov[9]) const {
  double mx = 0, my = 0, mc = 0, ms = 0;
  const int n = particleCount();
  for (int i = 0; i < n; ++i) {
    const Pose2& p = tree_.pose(leaves_[i]);
    mx += weights_[i] * p.x;
    my += weights_[i] * p.y;
    mc += weights_[i] * std::cos(p.theta);
    ms += weights_[i] * std::sin(p.theta);
  }
  mean = {mx, my, std::atan2(ms, mc)};
  std::fill(cov, cov + 9, 0.0);
  for (int i = 0; i < n; ++i) {
    const Pose2& p = tree_.pose(leaves_[i]);
    const double e[3] = {p.x - mean.x, p.y - mean.y, wrapAngle(p.theta - mean.theta)};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) cov[3 * r + c] += weights_[i] * e[r] * e[c];
  }
}

}  // namespace rfid_trajectory_pf
