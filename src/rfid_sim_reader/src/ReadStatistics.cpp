#include "rfid_sim_reader/ReadStatistics.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/Quantile.h"

#include <algorithm>
#include <complex>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

namespace rfid_sim_reader {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSpeedOfLight = 299792458.0;

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

using rfid_core::quantile;  // the project's one type-7 rule

int binOf(const std::vector<double>& edges, double x) {
  if (!(x >= edges.front()) || !(x < edges.back())) return -1;
  return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin()) - 1;
}

std::vector<BinRow> emptyBins(const std::vector<double>& edges) {
  std::vector<BinRow> out;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) out.push_back({edges[i], edges[i + 1], 0, kNaN, kNaN});
  return out;
}

void fillBins(std::vector<BinRow>& bins, const std::vector<std::vector<double>>& values) {
  for (std::size_t i = 0; i < bins.size(); ++i) {
    bins[i].n = static_cast<long>(values[i].size());
    bins[i].mean = mean(values[i]);
    bins[i].sd = stddev(values[i]);
  }
}

const std::vector<double> kDistanceEdges = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 12.0};
const std::vector<double> kLagEdges = {0.0, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0, 3.0};
const std::vector<double> kAngleEdges = {0.0, 2.0, 5.0, 10.0, 20.0, 40.0, 90.0, 180.0};
// Pairs for the spatial correlation must point the same way (the field also depends on the heading).
constexpr double kSameHeadingDeg = 5.0;
// Pairs for the angular correlation must stand at the same place.
constexpr double kSamePlaceM = 0.02;
const std::vector<double> kDetectionEdges = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0};
const std::vector<double> kSpeedEdges = {0.0, 0.02, 0.1, 0.2, 0.4, 5.0};
// Phase pairs: the two time spans of issue 16, and the distance change that makes a pair "moving".
constexpr double kPhasePairShortS = 0.5;
constexpr double kPhasePairMaxS = 1.0;
constexpr double kPhasePairMovingM = 0.005;

// x wrapped into [-range / 2, range / 2).
double wrapToHalfRange(double x, double range) { return x - range * std::floor(x / range + 0.5); }

// Tolerances for a simulated recording against a real one (README "Calibration": chosen as what the
// estimators could notice, not fitted). relative: fraction of the reference value.
struct Tolerance {
  double value;
  bool relative;
};
const std::map<std::string, Tolerance>& tolerances() {
  static const std::map<std::string, Tolerance> t = {
      {"reads_per_s", {0.25, true}},         {"round_time_s", {0.2, true}},
      {"tags_per_round", {0.25, true}},      {"reads_per_tag_per_s", {0.25, true}},
      {"visit_duration_s", {0.5, true}},     {"rss_mean", {3.0, false}},
      {"rss_sd", {1.5, false}},              {"rss_p05", {3.0, false}},
      {"rss_p50", {3.0, false}},             {"rss_p95", {3.0, false}},
      {"rss_slope", {5.0, false}},           {"rss_bin_sd", {1.5, false}},
      {"rss_near_far", {3.0, false}},        {"rss_front_back", {4.0, false}},
      {"behind_fraction", {0.1, false}},     {"jitter_sd", {0.5, false}},
      {"residual_sd", {1.5, false}},         {"shadowing_share", {0.2, false}},
      {"correlation_length_m", {0.5, true}}, {"angle_correlation_deg", {0.5, true}}, {"range_p99_m", {0.2, true}},
      {"range_p50_m", {0.25, true}},         {"phase_jitter_rad", {0.1, false}},
      {"phase_pair_residual_05s", {0.1, false}}, {"phase_pair_residual_1s", {0.1, false}},
      {"phase_pair_moving_residual_05s", {0.1, false}}, {"phase_pair_moving_residual_1s", {0.1, false}},
  };
  return t;
}

// The length L of a squared-exponential correlation rho0 exp(-x^2 / (2 L^2)) fitted to a correlation
// table (least squares over bin centres up to max_x, weighted by sqrt(pairs); rho0 = the first bin):
// directly comparable with the simulator's shadowing_correlation_m / shadowing_angle_correlation_deg,
// and robust against the wiggles a single-crossing rule trips over.
double fittedLength(const std::vector<BinRow>& bins, double max_x) {
  if (bins.empty()) return kNaN;
  const double rho0 = bins.front().mean;
  if (!std::isfinite(rho0) || rho0 <= 0.05) return kNaN;
  double best = kNaN, best_cost = std::numeric_limits<double>::infinity();
  for (double L = 0.001 * max_x; L <= 2.0 * max_x; L *= 1.02) {
    double cost = 0.0;
    for (const auto& b : bins) {
      const double x = 0.5 * (b.lo + b.hi);
      if (x > max_x || !std::isfinite(b.mean)) continue;
      const double e = b.mean - rho0 * std::exp(-x * x / (2.0 * L * L));
      cost += std::sqrt(static_cast<double>(b.n)) * e * e;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = L;
    }
  }
  return best;
}

struct GroupKey {
  std::string epc, antenna;
  bool operator<(const GroupKey& o) const { return std::tie(epc, antenna) < std::tie(o.epc, o.antenna); }
};

}  // namespace

const StatisticRow* ReadStatistics::row(const std::string& key) const {
  for (const auto& r : rows)
    if (r.key == key) return &r;
  return nullptr;
}

Recording regroupRounds(const Recording& in, double window) {
  if (!(window > 0.0)) throw rfid_core::ConfigError("regroupRounds: window must be > 0");
  Recording out;
  out.tags = in.tags;
  std::set<std::string> antennas;
  bool had_empty = false;
  double first = std::numeric_limits<double>::infinity(), last = -first;
  std::vector<RecordedRead> reads;
  for (const auto& r : in.rounds) {
    antennas.insert(r.antennas.begin(), r.antennas.end());
    had_empty = had_empty || r.reads.empty();
    first = std::min(first, r.stamp);
    last = std::max(last, r.stamp);
    for (const auto& read : r.reads) reads.push_back(read);
  }
  std::stable_sort(reads.begin(), reads.end(), [](const RecordedRead& a, const RecordedRead& b) { return a.stamp < b.stamp; });
  if (reads.empty()) return out;
  const double t0 = reads.front().stamp;
  const double end = std::max(last, reads.back().stamp);
  const long windows = static_cast<long>(std::floor((end - t0) / window)) + 1;
  std::vector<RecordedRound> rounds(static_cast<std::size_t>(windows));
  for (long i = 0; i < windows; ++i) {
    rounds[static_cast<std::size_t>(i)].stamp = t0 + (static_cast<double>(i) + 1.0) * window;
    rounds[static_cast<std::size_t>(i)].antennas.assign(antennas.begin(), antennas.end());
  }
  for (const auto& r : reads) {
    const long i = std::min(windows - 1, static_cast<long>(std::floor((r.stamp - t0) / window)));
    rounds[static_cast<std::size_t>(i)].reads.push_back(r);
  }
  for (auto& r : rounds)
    if (had_empty || !r.reads.empty()) out.rounds.push_back(std::move(r));
  return out;
}

ReadStatistics computeReadStatistics(const Recording& rec, const StatisticsOptions& opt) {
  ReadStatistics s;
  auto add = [&](const std::string& key, const std::string& label, const std::string& unit, double value) {
    StatisticRow row{key, label, unit, value, kNaN, false};
    const auto t = tolerances().find(key);
    if (t != tolerances().end()) {
      row.tolerance = t->second.value;
      row.relative = t->second.relative;
    }
    s.rows.push_back(row);
  };

  // ---- Rounds and rates.
  long reads = 0, empty = 0;
  std::vector<double> stamps, tags_per_round;
  std::set<std::string> tags_read;
  for (const auto& r : rec.rounds) {
    stamps.push_back(r.stamp);
    reads += static_cast<long>(r.reads.size());
    if (r.reads.empty()) ++empty;
    std::set<std::string> distinct;
    for (const auto& read : r.reads) {
      distinct.insert(read.epc);
      tags_read.insert(read.epc);
    }
    if (!r.reads.empty()) tags_per_round.push_back(static_cast<double>(distinct.size()));
  }
  std::sort(stamps.begin(), stamps.end());
  std::vector<double> gaps;
  for (std::size_t i = 1; i < stamps.size(); ++i) gaps.push_back(stamps[i] - stamps[i - 1]);
  const double duration = stamps.size() >= 2 ? stamps.back() - stamps.front() : kNaN;
  s.rounds_complete = empty > 0;
  add("duration_s", "duration (first to last round)", "s", duration);
  add("rounds", "rounds", "", static_cast<double>(rec.rounds.size()));
  add("reads", "reads", "", static_cast<double>(reads));
  add("tags_read", "distinct tags read", "", static_cast<double>(tags_read.size()));
  // Over the span of the reads: a simulated bag keeps recording empty rounds after its last read, a real
  // driver log stops with it.
  double first_read = std::numeric_limits<double>::infinity(), last_read = -first_read;
  for (const auto& r : rec.rounds)
    for (const auto& read : r.reads) {
      first_read = std::min(first_read, read.stamp);
      last_read = std::max(last_read, read.stamp);
    }
  add("reads_per_s", "reads per second (first to last read)", "1/s",
      last_read > first_read ? reads / (last_read - first_read) : kNaN);
  add("round_time_s", "round time (median gap)", "s", quantile(gaps, 0.5));
  add("empty_round_fraction", "empty rounds", "fraction", rec.rounds.empty() ? kNaN : double(empty) / rec.rounds.size());
  add("tags_per_round", "tags per non-empty round", "", mean(tags_per_round));

  // ---- Per read: geometry. Reads sorted by stamp within each tag/antenna pair.
  struct Item {
    const RecordedRead* read;
    double distance = kNaN, azimuth = kNaN, elevation = kNaN, residual = kNaN;
    Eigen::Vector3d antenna_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d boresight = Eigen::Vector3d::UnitX();
  };
  std::map<GroupKey, std::vector<Item>> groups;
  for (const auto& r : rec.rounds)
    for (const auto& read : r.reads) {
      Item it;
      it.read = &read;
      const auto tag = rec.tags.find(read.epc);
      if (read.has_pose && tag != rec.tags.end()) {
        const Eigen::Vector3d rel = tag->second - read.antenna_pose.translation();
        it.distance = rel.norm();
        const Eigen::Vector3d u = read.antenna_pose.linear().transpose() * rel;
        it.azimuth = std::atan2(u.y(), u.x()) * 180.0 / M_PI;
        it.elevation = std::atan2(u.z(), std::hypot(u.x(), u.y())) * 180.0 / M_PI;
      }
      it.antenna_position = read.antenna_pose.translation();
      it.boresight = read.antenna_pose.linear().col(0);
      groups[{read.epc, read.antenna}].push_back(it);
    }
  for (auto& g : groups)
    std::stable_sort(g.second.begin(), g.second.end(), [](const Item& a, const Item& b) { return a.read->stamp < b.read->stamp; });

  // ---- Visits (read runs): a pair's reads with gaps <= visit_gap.
  double rate_reads = 0.0, rate_time = 0.0;
  std::vector<double> visit_durations;
  std::vector<std::vector<double>> run_durations(kSpeedEdges.size() - 1), run_lengths(kSpeedEdges.size() - 1);
  for (const auto& g : groups) {
    const auto& v = g.second;
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= v.size(); ++i) {
      if (i < v.size() && v[i].read->stamp - v[i - 1].read->stamp <= opt.visit_gap_s) continue;
      const std::size_t n = i - begin;
      const double dt = v[i - 1].read->stamp - v[begin].read->stamp;
      if (n >= 2 && dt > 0.0) {
        rate_reads += static_cast<double>(n - 1);
        rate_time += dt;
        visit_durations.push_back(dt);
        std::vector<double> speeds;
        for (std::size_t k = begin; k < i; ++k)
          if (std::isfinite(v[k].read->base_speed)) speeds.push_back(v[k].read->base_speed);
        const double speed = mean(speeds);
        const int b = binOf(kSpeedEdges, speed);
        if (b >= 0) {
          run_durations[b].push_back(dt);
          run_lengths[b].push_back(speed * dt);
        }
      }
      begin = i;
    }
  }
  add("reads_per_tag_per_s", "reads per tag and antenna per second while visible", "1/s",
      rate_time > 0.0 ? rate_reads / rate_time : kNaN);
  add("visit_duration_s", "read-run duration (median, runs of >= 2 reads)", "s", quantile(visit_durations, 0.5));
  s.runs_vs_speed = emptyBins(kSpeedEdges);
  for (std::size_t i = 0; i < s.runs_vs_speed.size(); ++i) {
    s.runs_vs_speed[i].n = static_cast<long>(run_durations[i].size());
    s.runs_vs_speed[i].mean = quantile(run_durations[i], 0.5);
    s.runs_vs_speed[i].sd = quantile(run_lengths[i], 0.5);
  }

  // ---- RSS distribution.
  std::vector<double> rss;
  for (const auto& g : groups)
    for (const auto& it : g.second)
      if (std::isfinite(it.read->rssi)) rss.push_back(it.read->rssi);
  add("rss_reported_fraction", "reads with RSS", "fraction", reads > 0 ? double(rss.size()) / reads : kNaN);
  add("rss_mean", "RSS mean", "dBm", mean(rss));
  add("rss_sd", "RSS standard deviation", "dB", stddev(rss));
  add("rss_p05", "RSS 5 % quantile", "dBm", quantile(rss, 0.05));
  add("rss_p50", "RSS median", "dBm", quantile(rss, 0.5));
  add("rss_p95", "RSS 95 % quantile", "dBm", quantile(rss, 0.95));
  add("rss_min", "RSS min", "dBm", rss.empty() ? kNaN : *std::min_element(rss.begin(), rss.end()));
  add("rss_max", "RSS max", "dBm", rss.empty() ? kNaN : *std::max_element(rss.begin(), rss.end()));
  if (!rss.empty()) {
    const double lo = std::floor(*std::min_element(rss.begin(), rss.end())) - 0.5;
    const double hi = std::ceil(*std::max_element(rss.begin(), rss.end())) + 0.5;
    for (double e = lo; e < hi - 1e-9; e += 1.0) s.rss_histogram.push_back({e, e + 1.0, 0, kNaN, kNaN});
    for (double x : rss) {
      const auto i = static_cast<std::size_t>(std::floor(x - lo));
      if (i < s.rss_histogram.size()) ++s.rss_histogram[i].n;
    }
  }

  // ---- RSS vs distance and bearing (needs tag positions and poses).
  std::vector<double> dist_all, logd, rss_geo;
  std::vector<std::vector<double>> by_distance(kDistanceEdges.size() - 1), by_azimuth(12);
  std::vector<double> near, far, front, back;
  long behind = 0, with_geometry = 0;
  for (const auto& g : groups)
    for (const auto& it : g.second) {
      if (!std::isfinite(it.distance)) continue;
      ++with_geometry;
      dist_all.push_back(it.distance);
      if (std::fabs(it.azimuth) > 90.0) ++behind;
      if (!std::isfinite(it.read->rssi)) continue;
      const int b = binOf(kDistanceEdges, it.distance);
      if (b >= 0) by_distance[b].push_back(it.read->rssi);
      const int a = std::clamp(static_cast<int>(std::floor((it.azimuth + 180.0) / 30.0)), 0, 11);
      by_azimuth[a].push_back(it.read->rssi);
      if (it.distance >= 0.3) {
        logd.push_back(std::log10(it.distance));
        rss_geo.push_back(it.read->rssi);
      }
      if (it.distance >= 0.5 && it.distance < 1.5) near.push_back(it.read->rssi);
      if (it.distance >= 3.0 && it.distance < 6.0) far.push_back(it.read->rssi);
      if (std::fabs(it.azimuth) < 30.0) front.push_back(it.read->rssi);
      if (std::fabs(it.azimuth) > 120.0) back.push_back(it.read->rssi);
    }
  s.rss_vs_distance = emptyBins(kDistanceEdges);
  fillBins(s.rss_vs_distance, by_distance);
  std::vector<double> az_edges;
  for (int i = 0; i <= 12; ++i) az_edges.push_back(-180.0 + 30.0 * i);
  s.rss_vs_azimuth = emptyBins(az_edges);
  fillBins(s.rss_vs_azimuth, by_azimuth);
  double slope = kNaN;
  if (logd.size() >= 10) {
    const double mx = mean(logd), my = mean(rss_geo);
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < logd.size(); ++i) {
      sxy += (logd[i] - mx) * (rss_geo[i] - my);
      sxx += (logd[i] - mx) * (logd[i] - mx);
    }
    if (sxx > 1e-9) slope = sxy / sxx;
  }
  std::vector<double> bin_sds;
  for (const auto& b : s.rss_vs_distance)
    if (b.n >= 20) bin_sds.push_back(b.sd);
  add("reads_with_geometry", "reads with tag position and pose", "fraction", reads > 0 ? double(with_geometry) / reads : kNaN);
  add("rss_slope", "RSS vs log10 distance (>= 0.3 m), least squares", "dB/decade", slope);
  add("rss_bin_sd", "RSS sd within a distance bin (mean over bins of >= 20 reads)", "dB", mean(bin_sds));
  add("rss_near_far", "RSS mean at 0.5-1.5 m minus at 3-6 m", "dB",
      near.size() >= 10 && far.size() >= 10 ? mean(near) - mean(far) : kNaN);
  add("rss_front_back", "RSS mean |azimuth| < 30 deg minus > 120 deg", "dB",
      front.size() >= 10 && back.size() >= 10 ? mean(front) - mean(back) : kNaN);
  add("behind_fraction", "reads with the tag behind the antenna (|azimuth| > 90 deg)", "fraction",
      with_geometry > 0 ? double(behind) / with_geometry : kNaN);
  add("range_p50_m", "read distance, median", "m", quantile(dist_all, 0.5));
  add("range_p99_m", "read distance, 99 % quantile (maximum range)", "m", quantile(dist_all, 0.99));
  add("range_max_m", "read distance, maximum", "m",
      dist_all.empty() ? kNaN : *std::max_element(dist_all.begin(), dist_all.end()));

  // ---- Jitter at a standstill: pooled within-episode sd of one pair's RSS while the robot stands.
  auto standing = [&](const RecordedRead& r) {
    return std::isfinite(r.base_speed) && r.base_speed < opt.standstill_speed && std::isfinite(r.base_yaw_rate) &&
           std::fabs(r.base_yaw_rate) < opt.standstill_yaw_rate;
  };
  double jitter_ss = 0.0;
  long jitter_dof = 0, standstill_reads = 0;
  for (const auto& g : groups) {
    std::vector<double> episode;
    double last = -1e18;
    auto flush = [&] {
      if (episode.size() >= 5) {
        const double m = mean(episode);
        for (double x : episode) jitter_ss += (x - m) * (x - m);
        jitter_dof += static_cast<long>(episode.size()) - 1;
      }
      episode.clear();
    };
    for (const auto& it : g.second) {
      const RecordedRead& r = *it.read;
      if (!standing(r)) continue;
      ++standstill_reads;
      if (!std::isfinite(r.rssi)) continue;
      if (r.stamp - last > opt.visit_gap_s) flush();
      episode.push_back(r.rssi);
      last = r.stamp;
    }
    flush();
  }
  add("standstill_reads", "reads at a standstill", "", static_cast<double>(standstill_reads));
  add("jitter_sd", "RSS jitter at a standstill (pooled sd per tag/antenna episode)", "dB",
      jitter_dof > 0 ? std::sqrt(jitter_ss / jitter_dof) : kNaN);

  // ---- Residuals: RSS minus a per-pair offset, a distance-bin and an azimuth-bin effect (backfitting).
  {
    std::vector<Item*> items;
    for (auto& g : groups)
      for (auto& it : g.second)
        if (std::isfinite(it.distance) && std::isfinite(it.read->rssi)) items.push_back(&it);
    std::map<GroupKey, double> offset;
    std::vector<double> dist_effect(kDistanceEdges.size(), 0.0), az_effect(12, 0.0);
    auto dbin = [&](const Item* it) { return std::max(0, binOf(kDistanceEdges, std::min(it->distance, 11.99))); };
    auto abin = [&](const Item* it) { return std::clamp(static_cast<int>(std::floor((it->azimuth + 180.0) / 30.0)), 0, 11); };
    for (int pass = 0; pass < 4 && !items.empty(); ++pass) {
      std::map<GroupKey, std::pair<double, long>> go;
      for (Item* it : items) {
        auto& acc = go[{it->read->epc, it->read->antenna}];
        acc.first += it->read->rssi - dist_effect[dbin(it)] - az_effect[abin(it)];
        ++acc.second;
      }
      for (auto& kv : go) offset[kv.first] = kv.second.first / kv.second.second;
      std::vector<double> ds(dist_effect.size(), 0.0), dn(dist_effect.size(), 0.0);
      for (Item* it : items) {
        ds[dbin(it)] += it->read->rssi - offset[{it->read->epc, it->read->antenna}] - az_effect[abin(it)];
        dn[dbin(it)] += 1.0;
      }
      for (std::size_t i = 0; i < ds.size(); ++i) dist_effect[i] = dn[i] > 0 ? ds[i] / dn[i] : 0.0;
      std::vector<double> as(12, 0.0), an(12, 0.0);
      for (Item* it : items) {
        as[abin(it)] += it->read->rssi - offset[{it->read->epc, it->read->antenna}] - dist_effect[dbin(it)];
        an[abin(it)] += 1.0;
      }
      for (std::size_t i = 0; i < as.size(); ++i) az_effect[i] = an[i] > 0 ? as[i] / an[i] : 0.0;
    }
    std::vector<double> residuals;
    for (Item* it : items) {
      it->residual = it->read->rssi - offset[{it->read->epc, it->read->antenna}] - dist_effect[dbin(it)] - az_effect[abin(it)];
      residuals.push_back(it->residual);
    }
    const double var = residuals.size() >= 2 ? std::pow(stddev(residuals), 2) : kNaN;
    add("residual_sd", "RSS residual sd (after pair offset, distance and bearing effects)", "dB",
        residuals.size() >= 2 ? std::sqrt(var) : kNaN);

    // Autocorrelation of the residuals over the antenna position (pairs of one tag and antenna pointing
    // the same way) and over the antenna's heading (pairs at the same place).
    s.autocorrelation = emptyBins(kLagEdges);
    s.angular_autocorrelation = emptyBins(kAngleEdges);
    // Per bin: sum of products and of both squares (a correlation coefficient per bin: the residual
    // spread differs with distance, a global variance would let near pairs exceed 1).
    struct Acc {
      double xy = 0.0, xx = 0.0, yy = 0.0;
      long n = 0;
      void add(double x, double y) {
        xy += x * y;
        xx += x * x;
        yy += y * y;
        ++n;
      }
      double corr() const { return n >= 30 && xx > 0.0 && yy > 0.0 ? xy / std::sqrt(xx * yy) : kNaN; }
    };
    std::vector<Acc> lag(kLagEdges.size() - 1), ang(kAngleEdges.size() - 1);
    const double same_heading = std::cos(kSameHeadingDeg * M_PI / 180.0);
    for (const auto& g : groups) {
      std::vector<const Item*> v;
      for (const auto& it : g.second)
        if (std::isfinite(it.residual)) v.push_back(&it);
      if (v.size() < 2) continue;
      const std::size_t step = std::max<std::size_t>(1, (v.size() + opt.max_pair_reads - 1) / opt.max_pair_reads);
      std::vector<const Item*> w;
      for (std::size_t i = 0; i < v.size(); i += step) w.push_back(v[i]);
      for (std::size_t i = 0; i < w.size(); ++i)
        for (std::size_t j = i + 1; j < w.size(); ++j) {
          const double h = (w[i]->antenna_position - w[j]->antenna_position).norm();
          const double c = std::clamp(w[i]->boresight.dot(w[j]->boresight), -1.0, 1.0);
          if (c >= same_heading) {
            const int b = binOf(kLagEdges, h);
            if (b >= 0) lag[b].add(w[i]->residual, w[j]->residual);
          }
          if (h < kSamePlaceM) {
            const int b = binOf(kAngleEdges, std::acos(c) * 180.0 / M_PI);
            if (b >= 0) ang[b].add(w[i]->residual, w[j]->residual);
          }
        }
    }
    for (std::size_t i = 0; i < s.autocorrelation.size(); ++i) {
      s.autocorrelation[i].n = lag[i].n;
      s.autocorrelation[i].mean = lag[i].corr();
    }
    for (std::size_t i = 0; i < s.angular_autocorrelation.size(); ++i) {
      s.angular_autocorrelation[i].n = ang[i].n;
      s.angular_autocorrelation[i].mean = ang[i].corr();
    }
    const double rho0 = s.autocorrelation.front().mean;
    add("shadowing_share", "residual correlation at lag < 1 cm, same heading (share of variance that stays in place)", "", rho0);
    add("correlation_length_m", "correlation length over displacement: rho0 exp(-h^2 / 2 L^2) fitted up to 1 m", "m",
        fittedLength(s.autocorrelation, 1.0));
    add("angle_correlation_deg", "correlation length over heading change (same place), fitted up to 90 deg", "deg",
        fittedLength(s.angular_autocorrelation, 90.0));
  }

  // ---- Detection probability vs distance (only if non-detections are known).
  s.detection = emptyBins(kDetectionEdges);
  if (s.rounds_complete && !rec.tags.empty()) {
    std::vector<double> hit(kDetectionEdges.size() - 1, 0.0), opp(kDetectionEdges.size() - 1, 0.0);
    for (const auto& r : rec.rounds) {
      std::set<std::pair<std::string, std::string>> seen;
      for (const auto& read : r.reads) seen.insert({read.epc, read.antenna});
      for (const auto& a : r.antennas) {
        const auto pose = r.antenna_poses.find(a);
        if (pose == r.antenna_poses.end()) continue;
        for (const auto& tag : rec.tags) {
          const double d = (tag.second - pose->second.translation()).norm();
          if (d > opt.detection_max_distance) continue;
          const int b = binOf(kDetectionEdges, d);
          if (b < 0) continue;
          opp[b] += 1.0;
          if (seen.count({tag.first, a})) hit[b] += 1.0;
        }
      }
    }
    for (std::size_t i = 0; i < s.detection.size(); ++i) {
      s.detection[i].n = static_cast<long>(opp[i]);
      s.detection[i].mean = opp[i] > 0 ? hit[i] / opp[i] : kNaN;
    }
  }
  auto detectionBetween = [&](double lo, double hi) {
    double h = 0.0, o = 0.0;
    for (const auto& b : s.detection)
      if (b.lo >= lo && b.hi <= hi && b.n > 0) {
        h += b.mean * b.n;
        o += b.n;
      }
    return o > 0 ? h / o : kNaN;
  };
  add("detection_0_2m", "detection probability per round and antenna, tags at 0-2 m", "", detectionBetween(0, 2));
  add("detection_2_4m", "detection probability, tags at 2-4 m", "", detectionBetween(2, 4));
  add("detection_4_8m", "detection probability, tags at 4-8 m", "", detectionBetween(4, 8));

  // ---- Phase.
  {
    std::vector<double> phases;
    for (const auto& g : groups)
      for (const auto& it : g.second)
        if (std::isfinite(it.read->phase)) phases.push_back(it.read->phase);
    add("phase_reported_fraction", "reads with phase", "fraction", reads > 0 ? double(phases.size()) / reads : kNaN);
    const double phase_max = phases.empty() ? kNaN : *std::max_element(phases.begin(), phases.end());
    add("phase_max_rad", "largest phase reported (pi: the reader reports phase modulo pi)", "rad", phase_max);
    // Phase modulo pi (as ThingMagic readers report it) is doubled before circular statistics.
    const double m = std::isfinite(phase_max) && phase_max <= M_PI + 0.05 ? 2.0 : 1.0;
    std::vector<double> jitters, slopes, theory;
    // Pair residuals (issue 16): reads of one tag, antenna and channel at most 0.5 s / 1 s apart; the
    // phase change minus what the change of the antenna-to-tag distance (from the recording's poses)
    // predicts, 4 pi f dd / c, wrapped to the reader's range (pi or 2 pi) and taken absolute. Pure chance
    // (uniform phase) gives a median of range / 4; "moving": pairs whose distance changed by >= 5 mm.
    const double wrap_range = m == 2.0 ? M_PI : 2.0 * M_PI;
    std::vector<double> pair_05, pair_1, moving_05, moving_1;
    for (const auto& g : groups) {
      std::map<double, std::vector<const Item*>> by_channel;
      for (const auto& it : g.second)
        if (std::isfinite(it.read->phase)) by_channel[it.read->frequency].push_back(&it);
      for (const auto& ch : by_channel) {
        // Jitter: circular sd within standstill episodes of >= 5 reads.
        std::vector<double> episode;
        double last = -1e18;
        auto flush = [&] {
          if (episode.size() >= 5) {
            std::complex<double> z(0.0, 0.0);
            for (double p : episode) z += std::polar(1.0, m * p);
            const double R = std::abs(z) / episode.size();
            jitters.push_back(std::sqrt(-2.0 * std::log(std::max(R, 1e-9))) / m);
          }
          episode.clear();
        };
        for (const Item* it : ch.second) {
          if (!standing(*it->read)) continue;
          if (it->read->stamp - last > opt.visit_gap_s) flush();
          episode.push_back(it->read->phase);
          last = it->read->stamp;
        }
        flush();
        if (ch.first > 0.0) {
          const auto& v = ch.second;
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i]->distance)) continue;
            for (std::size_t j = i + 1; j < v.size(); ++j) {
              const double dt = v[j]->read->stamp - v[i]->read->stamp;
              if (dt > kPhasePairMaxS) break;
              if (!(dt > 0.0) || !std::isfinite(v[j]->distance)) continue;
              const double dd = v[j]->distance - v[i]->distance;
              const double r = std::fabs(wrapToHalfRange(
                  v[j]->read->phase - v[i]->read->phase - 4.0 * M_PI * ch.first * dd / kSpeedOfLight, wrap_range));
              const bool moving = std::fabs(dd) >= kPhasePairMovingM;
              pair_1.push_back(r);
              if (moving) moving_1.push_back(r);
              if (dt <= kPhasePairShortS) {
                pair_05.push_back(r);
                if (moving) moving_05.push_back(r);
              }
            }
          }
        }
        // Slope of phase over distance: the k maximising |mean exp(i m (phase - k d))| over moving reads.
        std::vector<const Item*> moving;
        for (const Item* it : ch.second)
          if (std::isfinite(it->distance) && std::isfinite(it->read->base_speed) && it->read->base_speed >= 0.02)
            moving.push_back(it);
        if (moving.size() < 20 || ch.first <= 0.0) continue;
        double best_k = kNaN, best = -1.0;
        for (double k = 0.0; k <= 80.0; k += 0.05) {
          std::complex<double> z(0.0, 0.0);
          for (const Item* it : moving) z += std::polar(1.0, m * (it->read->phase - k * it->distance));
          if (std::abs(z) > best) {
            best = std::abs(z);
            best_k = k;
          }
        }
        slopes.push_back(best_k);
        theory.push_back(4.0 * M_PI * ch.first / kSpeedOfLight);
      }
    }
    add("phase_jitter_rad", "phase jitter at a standstill (median circular sd per channel episode)", "rad",
        quantile(jitters, 0.5));
    add("phase_slope_rad_per_m", "phase vs distance slope per channel (median)", "rad/m", quantile(slopes, 0.5));
    const bool any_pairs = !pair_1.empty();
    add("phase_pairs_05s", "phase pairs (same tag, antenna, channel) <= 0.5 s apart", "", any_pairs ? double(pair_05.size()) : kNaN);
    add("phase_pair_residual_05s", "phase pair residual abs(wrap(dphi - 4 pi f dd / c)), median, <= 0.5 s apart", "rad",
        quantile(pair_05, 0.5));
    add("phase_pair_residual_1s", "phase pair residual, median, <= 1 s apart", "rad", quantile(pair_1, 0.5));
    add("phase_pair_moving_residual_05s", "phase pair residual, median, <= 0.5 s apart, abs(dd) >= 5 mm", "rad",
        quantile(moving_05, 0.5));
    add("phase_pair_moving_residual_1s", "phase pair residual, median, <= 1 s apart, abs(dd) >= 5 mm", "rad",
        quantile(moving_1, 0.5));
    add("phase_pair_chance", "phase pair residual of pure chance (uniform phase): range / 4", "rad",
        any_pairs ? wrap_range / 4.0 : kNaN);
    add("phase_slope_theory", "4 pi f / c (monostatic round trip)", "rad/m", mean(theory));
  }

  for (const auto& g : groups)
    for (const auto& it : g.second)
      s.reads.push_back({it.read->stamp, it.read->rssi, it.distance, it.azimuth, it.elevation, it.read->base_speed,
                         it.residual, it.read->phase, it.read->frequency, it.read->epc, it.read->antenna});
  return s;
}

namespace {

std::string format(double v, int precision = 3) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream o;
  const double a = std::fabs(v);
  if (a >= 1000.0 || (a == std::floor(a) && a < 1e9 && precision > 0 && a >= 10.0))
    o << std::fixed << std::setprecision(a == std::floor(a) ? 0 : 1) << v;
  else
    o << std::setprecision(precision) << v;
  return o.str();
}

void binTable(std::ostringstream& o, const std::string& title, const std::string& x, const std::string& y,
              const std::vector<BinRow>& a, const std::vector<BinRow>* b, const std::string& na, const std::string& nb,
              bool with_sd, const std::string& sd_name = "sd") {
  o << "\n**" << title << "**\n\n| " << x << " | n " << na << " | " << y << " " << na;
  if (with_sd) o << " | " << sd_name << " " << na;
  if (b) {
    o << " | n " << nb << " | " << y << " " << nb;
    if (with_sd) o << " | " << sd_name << " " << nb;
  }
  o << " |\n|---|---|---" << (with_sd ? "|---" : "") << (b ? (with_sd ? "|---|---|---" : "|---|---") : "") << "|\n";
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool any = a[i].n > 0 || (b && i < b->size() && (*b)[i].n > 0);
    if (!any) continue;
    o << "| " << format(a[i].lo) << "–" << format(a[i].hi) << " | " << a[i].n << " | " << format(a[i].mean);
    if (with_sd) o << " | " << format(a[i].sd);
    if (b && i < b->size()) {
      o << " | " << (*b)[i].n << " | " << format((*b)[i].mean);
      if (with_sd) o << " | " << format((*b)[i].sd);
    }
    o << " |\n";
  }
}

}  // namespace

std::string markdownReport(const ReadStatistics& a, const std::string& na, const ReadStatistics* b,
                           const std::string& nb) {
  std::ostringstream o;
  o << "| statistic | unit | " << na;
  if (b) o << " | " << nb << " | difference | tolerance | within";
  o << " |\n|---|---|---" << (b ? "|---|---|---|---" : "") << "|\n";
  for (const auto& r : a.rows) {
    o << "| " << r.label << " | " << r.unit << " | " << format(r.value);
    if (b) {
      const StatisticRow* q = b->row(r.key);
      const double v = q ? q->value : kNaN;
      const double diff = v - r.value;
      std::string tol = "—", within = "—";
      if (std::isfinite(r.tolerance)) {
        tol = r.relative ? "±" + format(100.0 * r.tolerance) + " %" : "±" + format(r.tolerance);
        if (std::isfinite(diff)) {
          const double limit = r.relative ? r.tolerance * std::fabs(r.value) : r.tolerance;
          within = std::fabs(diff) <= limit ? "yes" : "**no**";
        }
      }
      o << " | " << format(v) << " | " << format(diff) << " | " << tol << " | " << within;
    }
    o << " |\n";
  }
  const std::vector<BinRow>* bb = nullptr;
  binTable(o, "RSS vs distance", "distance m", "mean dBm", a.rss_vs_distance, b ? &b->rss_vs_distance : bb, na, nb, true);
  binTable(o, "RSS vs azimuth in the antenna frame", "azimuth deg", "mean dBm", a.rss_vs_azimuth,
           b ? &b->rss_vs_azimuth : bb, na, nb, true);
  binTable(o, "Spatial autocorrelation of RSS residuals (pairs of one tag and antenna)", "lag m", "correlation",
           a.autocorrelation, b ? &b->autocorrelation : bb, na, nb, false);
  binTable(o, "Angular autocorrelation of RSS residuals (pairs at the same place, < 2 cm)", "heading change deg",
           "correlation", a.angular_autocorrelation, b ? &b->angular_autocorrelation : bb, na, nb, false);
  binTable(o, "Read runs vs robot speed (median duration s, median length m)", "speed m/s", "duration", a.runs_vs_speed,
           b ? &b->runs_vs_speed : bb, na, nb, true, "length");
  if (a.rounds_complete || (b && b->rounds_complete))
    binTable(o, "Detection probability per round and antenna vs distance", "distance m", "p(detect)", a.detection,
             b ? &b->detection : bb, na, nb, false);
  else
    o << "\nDetection probability vs distance: n/a (no empty rounds recorded, non-detections unknown).\n";
  return o.str();
}

void writeStatisticsCsv(const ReadStatistics& s, const std::string& prefix) {
  auto open = [](const std::string& path) {
    std::ofstream out(path);
    if (!out) throw rfid_core::ConfigError(path + ": cannot write");
    out << std::setprecision(10);
    return out;
  };
  {
    std::ofstream out = open(prefix + ".rows.csv");
    out << "key,unit,value,tolerance,relative\n";
    for (const auto& r : s.rows)
      out << r.key << ',' << r.unit << ',' << r.value << ',' << r.tolerance << ',' << (r.relative ? 1 : 0) << '\n';
  }
  {
    std::ofstream out = open(prefix + ".bins.csv");
    out << "table,lo,hi,n,mean,sd\n";
    auto put = [&](const std::string& name, const std::vector<BinRow>& bins) {
      for (const auto& b : bins) out << name << ',' << b.lo << ',' << b.hi << ',' << b.n << ',' << b.mean << ',' << b.sd << '\n';
    };
    put("rss_vs_distance", s.rss_vs_distance);
    put("rss_vs_azimuth", s.rss_vs_azimuth);
    put("autocorrelation", s.autocorrelation);
    put("angular_autocorrelation", s.angular_autocorrelation);
    put("detection", s.detection);
    put("runs_vs_speed", s.runs_vs_speed);
    put("rss_histogram", s.rss_histogram);
  }
  {
    std::ofstream out = open(prefix + ".reads.csv");
    out << "stamp,epc,antenna,rssi,distance,azimuth_deg,elevation_deg,speed,residual,phase,frequency\n";
    for (const auto& r : s.reads)
      out << std::fixed << std::setprecision(4) << r.stamp << ',' << r.epc << ',' << r.antenna << ',' << r.rssi << ','
          << r.distance << ',' << r.azimuth_deg << ',' << r.elevation_deg << ',' << r.speed << ',' << r.residual << ','
          << r.phase << ',' << std::setprecision(0) << r.frequency << '\n';
  }
}

}  // namespace rfid_sim_reader
