#include "rfid_sim_reader/UhfReader.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_sim_reader {

namespace {
constexpr double kSpeedOfLight = 299792458.0;
constexpr double kDeg = M_PI / 180.0;
// Plane waves of the diffuse field per tag: enough for a Rayleigh-like sum (phase and amplitude), few
// enough to stay cheap (they are evaluated only for reported reads).
constexpr int kMultipathWaves = 16;

double freeSpaceLossDb(double distance, double frequency) {
  return 20.0 * std::log10(4.0 * M_PI * distance * frequency / kSpeedOfLight);
}

// Two-slope log-distance model: Friis up to the breakpoint, exponent n beyond it.
double pathLossDb(double distance, double frequency, double breakpoint, double exponent_far) {
  if (distance <= breakpoint) return freeSpaceLossDb(distance, frequency);
  return freeSpaceLossDb(breakpoint, frequency) + 10.0 * exponent_far * std::log10(distance / breakpoint);
}

// Distance at which pathLossDb reaches `loss`.
double distanceForLossDb(double loss, double frequency, double breakpoint, double exponent_far) {
  const double at_break = freeSpaceLossDb(breakpoint, frequency);
  if (loss <= at_break) return std::pow(10.0, loss / 20.0) * kSpeedOfLight / (4.0 * M_PI * frequency);
  return breakpoint * std::pow(10.0, (loss - at_break) / (10.0 * exponent_far));
}

// Power gain of a thin half-wave dipole at angle psi from its axis, relative to its maximum.
double dipoleRelativeGainDb(double cos_psi, double floor_db) {
  const double s2 = std::max(1e-12, 1.0 - cos_psi * cos_psi);
  const double f = std::cos(0.5 * M_PI * cos_psi);
  const double g = f * f / s2;
  return std::max(10.0 * std::log10(std::max(g, 1e-12)), floor_db);
}

// Power sum of two gains in dB.
double addPowerDb(double a_db, double b_db) {
  const double hi = std::max(a_db, b_db), lo = std::min(a_db, b_db);
  return hi + 10.0 * std::log10(1.0 + std::pow(10.0, (lo - hi) / 10.0));
}

Eigen::Vector3d randomUnit(Random& rng) {
  Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  return v.norm() > 1e-9 ? v.normalized() : Eigen::Vector3d::UnitZ();
}

// Whether segment a->b passes through the box (slab method).
bool segmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}
}  // namespace

UhfReader::UhfReader(UhfReaderParams params, const World& world, std::uint64_t environment_seed,
                     std::uint64_t run_seed)
    : params_(std::move(params)),
      world_(world),
      pattern_(params_.azimuth_beamwidth_deg * kDeg, params_.elevation_beamwidth_deg * kDeg, params_.front_to_back_db),
      shadowing_(params_.shadowing_sigma_db, params_.shadowing_correlation_m, 16,
                 params_.shadowing_angle_correlation_deg * kDeg),
      environment_seed_(environment_seed),
      hopper_(params_.channels_hz, params_.hop_pseudo_random > 0.5, params_.channel_dwell_s,
              Random::mix(environment_seed, Random::hash("hop_sequence:" + params_.model))),
      rng_(Random::mix(run_seed, Random::hash("uhf_reader:" + params_.model))) {
  params_.validate();
  std::vector<Eigen::Vector3d> positions;
  for (const Tag& tag : world_.tags) {
    const std::uint64_t tag_seed = Random::mix(environment_seed, Random::hash(tag.epc));
    Random r(tag_seed);
    Eigen::Vector3d axis = tag.axis;
    if (axis.squaredNorm() < 1e-12) {
      axis = randomUnit(r);
      if (tag.normal.squaredNorm() > 1e-12) {
        axis -= axis.dot(tag.normal) * tag.normal;  // the dipole lies in the surface
        axis = axis.norm() > 1e-9 ? axis.normalized() : tag.normal.unitOrthogonal();
      }
    }
    axis_.push_back(axis);
    const double mount = std::isnan(tag.mounting_loss_db)
                             ? std::max(0.0, params_.mounting_loss_mean_db + params_.mounting_loss_sigma_db * r.normal())
                             : tag.mounting_loss_db;
    mounting_loss_.push_back(mount);
    phase_offset_.push_back(r.uniform(0.0, 2.0 * M_PI));
    shadowing_.addTag(Random::mix(tag_seed, 0x5AD0));
    // Own generator: the draws above (and so every RSS of existing worlds) stay what they were.
    Random waves(Random::mix(tag_seed, 0x9A5E));
    for (int k = 0; k < kMultipathWaves; ++k) {
      const Eigen::Vector3d u = randomUnit(waves);
      multipath_waves_.emplace_back(u.x(), u.y(), u.z(), waves.uniform(0.0, 2.0 * M_PI));
    }
    positions.push_back(tag.position);
  }
  const double f_min = *std::min_element(params_.channels_hz.begin(), params_.channels_hz.end());
  const double best_loss = params_.tx_power_dbm - params_.cable_loss_db + params_.antenna_gain_dbi +
                           params_.tag_gain_dbi - params_.polarization_loss_db +
                           3.0 * std::hypot(params_.shadowing_sigma_db, params_.fading_sigma_db) -
                           params_.tag_sensitivity_dbm;
  max_range_ = std::max(1.0, distanceForLossDb(best_loss, f_min, params_.breakpoint_m, params_.path_loss_exponent_far));
  grid_ = std::make_unique<TagGrid>(positions, std::max(0.5, max_range_ / 2.0));
}

double UhfReader::obstacleLossDb(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  double loss = 0.0;
  for (const Obstacle& o : world_.obstacles) {
    // A tag sitting on or in a box (a shelf's goods) is not attenuated by that same box's front face
    // twice: only boxes whose interior the ray crosses away from the tag count.
    const bool tag_inside = (b.array() >= o.min.array()).all() && (b.array() <= o.max.array()).all();
    if (tag_inside) continue;
    if (segmentHitsBox(a, b, o.min, o.max)) loss += o.attenuation_db;
  }
  return loss;
}

double UhfReader::diffuseGainDb(double distance) const {
  if (params_.diffuse_gain_db <= -199.0) return -400.0;
  return params_.diffuse_gain_db - 10.0 * params_.diffuse_exponent * std::log10(std::max(distance, 1.0));
}

LinkBudget UhfReader::freeLink(std::size_t tag, const Eigen::Isometry3d& antenna, double frequency) const {
  const Tag& t = world_.tags[tag];
  const Eigen::Vector3d r = t.position - antenna.translation();
  LinkBudget b;
  b.distance_m = r.norm();
  const double d = std::max(b.distance_m, params_.min_distance_m);
  const Eigen::Vector3d dir_map = b.distance_m > 1e-9 ? Eigen::Vector3d(r / b.distance_m) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d dir_antenna = antenna.linear().transpose() * dir_map;
  double gain = params_.antenna_gain_dbi + pattern_.relativeGainDb(dir_antenna);
  gain += params_.tag_gain_dbi + dipoleRelativeGainDb(axis_[tag].dot(dir_map), params_.tag_pattern_floor_db);
  gain -= params_.polarization_loss_db + mounting_loss_[tag];
  if (t.normal.squaredNorm() > 0.0 && t.normal.dot(-dir_map) < 0.0) gain -= params_.backside_loss_db;
  b.direct_gain_db = gain - pathLossDb(d, frequency, params_.breakpoint_m, params_.path_loss_exponent_far);
  b.diffuse_db = diffuseGainDb(b.distance_m) - mounting_loss_[tag];
  b.direct_obstructed_db = b.direct_gain_db;
  b.path_gain_db = addPowerDb(b.direct_gain_db, b.diffuse_db);
  return b;
}

void UhfReader::completeLink(std::size_t tag, const Eigen::Isometry3d& antenna, bool with_shadowing,
                             LinkBudget& b) const {
  // Obstacles attenuate the direct path; the diffuse field reaches the tag around them.
  if (!world_.obstacles.empty()) {
    b.direct_obstructed_db = b.direct_gain_db - obstacleLossDb(antenna.translation(), world_.tags[tag].position);
    b.path_gain_db = addPowerDb(b.direct_obstructed_db, diffuseGainDb(b.distance_m) - mounting_loss_[tag]);
  }
  if (with_shadowing) b.path_gain_db += shadowing_.valueDb(tag, antenna.translation(), antenna.linear().col(0));
  b.tag_power_dbm = params_.tx_power_dbm - params_.cable_loss_db + b.path_gain_db;
  b.reply_power_dbm = b.tag_power_dbm + b.path_gain_db - params_.backscatter_loss_db - params_.cable_loss_db;
}

LinkBudget UhfReader::link(std::size_t tag, const Eigen::Isometry3d& antenna, double frequency,
                           bool with_shadowing) const {
  LinkBudget b = freeLink(tag, antenna, frequency);
  completeLink(tag, antenna, with_shadowing, b);
  return b;
}

double UhfReader::antennaChannelOffset(int antenna, double frequency_hz) const {
  const std::pair<int, long long> key(antenna, std::llround(frequency_hz));
  const auto it = channel_offsets_.find(key);
  if (it != channel_offsets_.end()) return it->second;
  Random r(Random::mix(Random::mix(environment_seed_, Random::hash("antenna_channel_phase")),
                       Random::mix(static_cast<std::uint64_t>(antenna), static_cast<std::uint64_t>(key.second))));
  return channel_offsets_[key] = r.uniform(0.0, 2.0 * M_PI);
}

std::complex<double> UhfReader::channelPhasor(std::size_t tag, const Eigen::Isometry3d& pose, double frequency) const {
  LinkBudget b = freeLink(tag, pose, frequency);
  if (!world_.obstacles.empty())
    b.direct_obstructed_db = b.direct_gain_db - obstacleLossDb(pose.translation(), world_.tags[tag].position);
  const double k = 2.0 * M_PI * frequency / kSpeedOfLight;
  std::complex<double> h = std::polar(std::pow(10.0, b.direct_obstructed_db / 20.0), -k * b.distance_m);
  if (params_.phase_multipath > 0.5 && params_.phase_multipath_share > 0.0 && b.diffuse_db > -300.0) {
    // Plane waves of equal power summing to the diffuse power on average (the RSS model adds that mean
    // power to the direct path's; here the same field is a phasor that moves with the antenna).
    const double a = std::sqrt(params_.phase_multipath_share / kMultipathWaves) * std::pow(10.0, b.diffuse_db / 20.0);
    const Eigen::Vector3d& p = pose.translation();
    const Eigen::Vector4d* w = &multipath_waves_[tag * kMultipathWaves];
    for (int i = 0; i < kMultipathWaves; ++i) h += std::polar(a, k * w[i].head<3>().dot(p) + w[i].w());
  }
  return h;
}

double UhfReader::meanPhase(std::size_t tag, int antenna, const Eigen::Isometry3d& pose, double frequency) const {
  // Monostatic: the reply crosses the same channel twice (reciprocity), the reader reports the delay as
  // a positive phase: -arg(h^2) = 4 pi f d / c for the direct path alone.
  // Written as the direct path's 4 pi f d / c (unwrapped) plus the bend of the diffuse field, the
  // argument of the phasor relative to the direct path's (0 without multipath).
  const double k = 2.0 * M_PI * frequency / kSpeedOfLight;
  const double d = (world_.tags[tag].position - pose.translation()).norm();
  const std::complex<double> relative = channelPhasor(tag, pose, frequency) * std::polar(1.0, k * d);
  const double round_trip = 2.0 * k * d - 2.0 * std::arg(relative);
  return round_trip + phase_offset_[tag] + antennaChannelOffset(antenna, frequency);
}

void UhfReader::dwell(int antenna, const Eigen::Isometry3d& pose, double t0, double duration, double frequency,
                      SimInventory& out) {
  const auto& p = params_;
  candidates_.clear();
  grid_->query(pose.translation().head<2>(), max_range_, candidates_);
  std::sort(candidates_.begin(), candidates_.end());  // bucket order must not leak into the draws
  struct Reply {
    std::size_t tag;
    double power;
    double distance;
    bool ghost;
  };
  std::vector<Reply> decoded;
  int powered = 0;
  const double fading_margin = 3.0 * p.fading_sigma_db;
  // Obstacles only attenuate and the shadowing field rarely exceeds 3 sigma: tags that cannot reach the
  // threshold even so are skipped before the costly parts (what keeps the warehouse fast).
  const double free_margin = fading_margin + 3.0 * p.shadowing_sigma_db;
  const double tx = p.tx_power_dbm - p.cable_loss_db;
  for (std::size_t i : candidates_) {
    LinkBudget b = freeLink(i, pose, frequency);
    if (tx + b.path_gain_db + free_margin < p.tag_sensitivity_dbm) continue;
    completeLink(i, pose, true, b);
    if (b.tag_power_dbm + fading_margin < p.tag_sensitivity_dbm) continue;
    const double fade = p.fading_sigma_db * rng_.normal();
    if (b.tag_power_dbm + fade < p.tag_sensitivity_dbm) continue;
    ++powered;
    const double reply = b.reply_power_dbm + 2.0 * fade;
    if (reply < p.reader_sensitivity_dbm) continue;
    decoded.push_back({i, reply, b.distance_m, false});
  }
  out.powered += powered;
  const double miss = std::min(p.miss_max, p.miss_probability + p.miss_per_tag * std::max(0, powered - 1));
  std::vector<Reply> kept;
  for (const Reply& r : decoded)
    if (!rng_.bernoulli(miss)) kept.push_back(r);
  const auto capacity = static_cast<std::size_t>(std::floor(duration / p.per_tag_time_s));
  if (kept.size() > capacity) {
    std::shuffle(kept.begin(), kept.end(), rng_.engine());
    kept.resize(capacity);
  }
  // Ghost reads: a far tag heard through a reflection, close to the sensitivity limit.
  const int ghosts = p.ghost_rate > 0.0 ? std::poisson_distribution<int>(p.ghost_rate)(rng_.engine()) : 0;
  if (ghosts > 0) {
    std::vector<std::size_t> far;
    grid_->query(pose.translation().head<2>(), 2.0 * max_range_, far);
    std::sort(far.begin(), far.end());
    for (int g = 0; g < ghosts && !far.empty(); ++g) {
      const std::size_t i = far[rng_.index(far.size())];
      bool already = false;
      for (const Reply& r : kept) already = already || r.tag == i;
      if (already) continue;
      kept.push_back({i, p.reader_sensitivity_dbm + rng_.uniform(0.0, 6.0),
                      (world_.tags[i].position - pose.translation()).norm(), true});
    }
  }
  std::vector<double> stamps;
  for (std::size_t k = 0; k < kept.size(); ++k) stamps.push_back(t0 + rng_.uniform(0.0, duration));
  std::sort(stamps.begin(), stamps.end());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Reply& r = kept[k];
    SimTagRead read;
    read.epc = world_.tags[r.tag].epc;
    read.antenna = antenna;
    read.frequency_hz = frequency;
    read.stamp = stamps[k];
    read.ghost = r.ghost;
    if (p.reports_rssi > 0.5) {
      double rssi = r.power + p.rssi_noise_db * rng_.normal();
      if (p.rssi_step_db > 0.0) rssi = std::round(rssi / p.rssi_step_db) * p.rssi_step_db;
      read.rssi_dbm = std::clamp(rssi, p.rssi_min_dbm, p.rssi_max_dbm);
    } else {
      read.rssi_dbm = std::numeric_limits<double>::quiet_NaN();
    }
    if (p.reports_phase > 0.5) {
      // The noise is drawn from the read stream exactly as before the phase model grew (one normal per
      // read with phase): RSS and detections of every scenario stay bit-identical.
      const double sigma = std::max(p.phase_noise_min_rad, p.phase_noise_rad + p.phase_noise_slope_rad_per_db *
                                                                          (p.phase_noise_reference_dbm - r.power));
      double phase = meanPhase(r.tag, antenna, pose, frequency) + sigma * rng_.normal();
      phase -= p.phase_range_rad * std::floor(phase / p.phase_range_rad);
      if (p.phase_step_rad > 0.0) phase = std::round(phase / p.phase_step_rad) * p.phase_step_rad;
      // Rounding (or the modulo of a tiny negative value) may reach the top of the range: that is 0.
      if (phase >= p.phase_range_rad - 1e-9) phase = 0.0;
      read.phase_rad = phase;
    } else {
      read.phase_rad = std::numeric_limits<double>::quiet_NaN();
    }
    out.reads.push_back(read);
  }
}

SimInventory UhfReader::inventoryRound(double start, const std::vector<int>& antennas, const AntennaPose& antenna_pose) {
  SimInventory inv;
  inv.start = start;
  inv.antennas = antennas;
  inv.tx_power_dbm = params_.tx_power_dbm;
  double t = start;
  for (int a : antennas) {
    const double duration =
        std::max(0.001, params_.dwell_time_s + params_.timing_jitter_s * (2.0 * rng_.uniform() - 1.0));
    const double frequency = hopper_.channelFor(t);
    // The robot moves a few centimetres during a dwell: the pose at its middle stands for it.
    dwell(a, antenna_pose(a, t + 0.5 * duration), t, duration, frequency, inv);
    t += duration + params_.antenna_switch_s;
  }
  inv.stamp = t + params_.round_overhead_s;
  return inv;
}

}  // namespace rfid_sim_reader
