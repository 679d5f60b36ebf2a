#include "rfid_tag_mapper/TagMapperParameters.h"

#include <rfid_core/ConfigError.h>
#include <rfid_core/YamlMap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace rfid_tag_mapper {

namespace {

using P = TagMapperParameters;

// Rows. `ref` returns a reference to the member (generic lambdas, so one accessor serves const and not).
template <class Ref>
ParameterEntry number(std::string name, double min, double max, std::string unit, std::string doc, Ref ref) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kDouble;
  e.min = min;
  e.max = max;
  e.unit = std::move(unit);
  e.doc = std::move(doc);
  e.get = [ref](const P& p) { return ParameterValue(static_cast<double>(ref(const_cast<P&>(p)))); };
  e.set = [ref](P& p, const ParameterValue& v) { ref(p) = std::get<double>(v); };
  return e;
}

template <class Ref>
ParameterEntry integer(std::string name, long long min, long long max, std::string unit, std::string doc, Ref ref) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kInt;
  e.min = static_cast<double>(min);
  e.max = static_cast<double>(max);
  e.unit = std::move(unit);
  e.doc = std::move(doc);
  e.get = [ref](const P& p) { return ParameterValue(static_cast<long long>(ref(const_cast<P&>(p)))); };
  e.set = [ref](P& p, const ParameterValue& v) {
    auto& member = ref(p);
    member = static_cast<std::decay_t<decltype(member)>>(std::get<long long>(v));
  };
  return e;
}

template <class Ref>
ParameterEntry boolean(std::string name, std::string doc, Ref ref) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kBool;
  e.doc = std::move(doc);
  e.get = [ref](const P& p) { return ParameterValue(static_cast<bool>(ref(const_cast<P&>(p)))); };
  e.set = [ref](P& p, const ParameterValue& v) { ref(p) = std::get<bool>(v); };
  return e;
}

template <class Ref>
ParameterEntry text(std::string name, std::string doc, Ref ref) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kString;
  e.doc = std::move(doc);
  e.get = [ref](const P& p) { return ParameterValue(std::string(ref(const_cast<P&>(p)))); };
  e.set = [ref](P& p, const ParameterValue& v) { ref(p) = std::get<std::string>(v); };
  return e;
}

template <class Ref>
ParameterEntry list(std::string name, std::string doc, Ref ref) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kStringList;
  e.doc = std::move(doc);
  e.get = [ref](const P& p) { return ParameterValue(std::vector<std::string>(ref(const_cast<P&>(p)))); };
  e.set = [ref](P& p, const ParameterValue& v) { ref(p) = std::get<std::vector<std::string>>(v); };
  return e;
}

// A choice stored as a string member, or (get/set) as an enum.
ParameterEntry choice(std::string name, std::vector<std::string> choices, std::string doc,
                      std::function<std::string(const P&)> get, std::function<void(P&, const std::string&)> set) {
  ParameterEntry e;
  e.name = std::move(name);
  e.type = ParameterType::kChoice;
  e.choices = std::move(choices);
  e.doc = std::move(doc);
  e.get = [get](const P& p) { return ParameterValue(get(p)); };
  e.set = [set](P& p, const ParameterValue& v) { set(p, std::get<std::string>(v)); };
  return e;
}

std::vector<ParameterEntry> makeTable() {
  std::vector<ParameterEntry> t;
  // --- inputs
  t.push_back(text("model_file", "REQUIRED: antenna model YAML written by learn_antenna_model (rfid_sensor_model)",
                   [](auto& p) -> auto& { return p.outputs.model_file; }));
  t.push_back(text("map_frame", "frame of the map and of the published estimates", [](auto& p) -> auto& { return p.pipeline.map_frame; }));
  t.push_back(choice("pose_source", {"tf", "amcl"}, "tf: tf map -> <antenna frame> at each read's stamp; amcl: /amcl_pose + /odom",
                     [](const P& p) { return p.pipeline.pose_source; }, [](P& p, const std::string& v) { p.pipeline.pose_source = v; }));
  t.push_back(text("base_frame", "robot frame (pose_source amcl: static tf base_frame -> antenna frames)",
                   [](auto& p) -> auto& { return p.pipeline.base_frame; }));
  t.push_back(number("tf_wait", 0.0, 10.0, "s", "an inventory waits at most this long for its poses",
                     [](auto& p) -> auto& { return p.pipeline.tf_wait; }));
  t.push_back(number("amcl_latency", 0.0, 10.0, "s", "pose_source amcl: a round waits until odometry is this far past it",
                     [](auto& p) -> auto& { return p.pipeline.amcl_latency; }));
  t.push_back(integer("queue_size", 1, 1000000, "rounds", "waiting for the filters; when full the oldest is dropped (queue_overflow)",
                      [](auto& p) -> auto& { return p.pipeline.queue_size; }));
  t.push_back(number("max_future", 0.0, 3600.0, "s", "rounds (reads) stamped more than this ahead of the clock are dropped",
                     [](auto& p) -> auto& { return p.pipeline.max_future; }));
  // The node's tf buffer keeps 120 s: a round older than that can never get a pose, so max_age stays below it.
  t.push_back(number("max_age", 0.0, 110.0, "s", "rounds (reads) older than this are dropped (0 = off; the tf buffer keeps 120 s)",
                     [](auto& p) -> auto& { return p.pipeline.max_age; }));
  t.push_back(number("time_jump_tolerance", 0.0, 3600.0, "s", "the clock or the stamps going back by more than this is a jump (reset)",
                     [](auto& p) -> auto& { return p.pipeline.time_jump_tolerance; }));
  t.push_back(number("stalled_clock_wait", 0.05, 60.0, "s", "(wall) a clock standing still this long ends the wait for poses",
                     [](auto& p) -> auto& { return p.pipeline.stalled_clock_wait; }));
  t.push_back(list("antennas", "antenna frames to use; [] = every antenna", [](auto& p) -> auto& { return p.mapper.antennas; }));
  t.push_back(number("rss_min", -200.0, 50.0, "dBm", "reads with RSS outside [rss_min, rss_max] are counted and skipped",
                     [](auto& p) -> auto& { return p.mapper.rss_min; }));
  t.push_back(number("rss_max", -200.0, 50.0, "dBm", "above rss_min", [](auto& p) -> auto& { return p.mapper.rss_max; }));
  // --- the per-tag particle filter
  t.push_back(choice("dims", {"3", "2"}, "\"3\": 3D filter; \"2\": fixed height",
                     [](const P& p) { return std::string(p.mapper.filter.dims == FilterDims::k2D ? "2" : "3"); },
                     [](P& p, const std::string& v) { p.mapper.filter.dims = v == "2" ? FilterDims::k2D : FilterDims::k3D; }));
  t.push_back(integer("particles", 1, 10000000, "", "particles of a new tag (1000 when dims is \"2\" and particles is not set)",
                      [](auto& p) -> auto& { return p.mapper.filter.particles; }));
  t.push_back(number("z_min", -100.0, 100.0, "m", "height range of a new 3D tag", [](auto& p) -> auto& { return p.mapper.filter.z_min; }));
  t.push_back(number("z_max", -100.0, 100.0, "m", "at least z_min", [](auto& p) -> auto& { return p.mapper.filter.z_max; }));
  t.push_back(integer("z_levels", 0, 1000, "", "0: continuous heights; n >= 2: n equally spaced heights in [z_min, z_max]",
                      [](auto& p) -> auto& { return p.mapper.filter.z_levels; }));
  t.push_back(number("fixed_height", -100.0, 100.0, "m", "height of every particle in 2D",
                     [](auto& p) -> auto& { return p.mapper.filter.fixed_height; }));
  t.push_back(number("init_range", 0.0, 1000.0, "m", "x/y radius of a new tag around the antenna; 0 = the model's maximum range",
                     [](auto& p) -> auto& { return p.mapper.filter.init_range; }));
  t.push_back(integer("collapse_detections", 1, 1000, "", "detections in a row that contradict every particle -> re-initialise",
                      [](auto& p) -> auto& { return p.mapper.filter.collapse_detections; }));
  t.push_back(boolean("negative_information", "Sect. VI: non-detections of the round's other antennas",
                      [](auto& p) -> auto& { return p.mapper.negative_information; }));
  t.push_back(number("likelihood_exponent", 1e-3, 1.0, "", "scales every log-likelihood; 1 = the paper's Bayes update",
                     [](auto& p) -> auto& { return p.mapper.likelihood_exponent; }));
  t.push_back(number("min_update_distance", 0.0, 100.0, "m", "an antenna updates a tag again only after moving this far; 0 = every round",
                     [](auto& p) -> auto& { return p.mapper.min_update_distance; }));
  // --- the observation model: correlated reads
  t.push_back(choice("update", {"decorrelated", "paper"}, "decorrelated: a pair's reads over one stretch of travel are one observation; paper: Eq. 3",
                     [](const P& p) { return std::string(p.mapper.update == UpdateRule::kPaper ? "paper" : "decorrelated"); },
                     [](P& p, const std::string& v) { p.mapper.update = v == "paper" ? UpdateRule::kPaper : UpdateRule::kDecorrelated; }));
  t.push_back(number("decorrelation_length", 1e-3, 100.0, "m", "antenna travel per independent observation",
                     [](auto& p) -> auto& { return p.mapper.decorrelation_length; }));
  t.push_back(number("decorrelation_angle", 1e-3, 10.0, "rad", "antenna turn per independent observation",
                     [](auto& p) -> auto& { return p.mapper.decorrelation_angle; }));
  t.push_back(number("spread_floor", 0.0, 10.0, "cells", "published sd floor per axis, times the model's cell edge / sqrt(12)",
                     [](auto& p) -> auto& { return p.mapper.spread_floor_cells; }));
  // --- moved tags
  // --- phase (issue 16)
  t.push_back(choice("observation", {"rss", "phase", "rss+phase"},
                     "rss: the antenna model; phase: phase differences of read pairs only; rss+phase: both (RSS coarse, phase fine)",
                     [](const P& p) {
                       return p.mapper.observation == ObservationModel::kRss     ? std::string("rss")
                              : p.mapper.observation == ObservationModel::kPhase ? std::string("phase")
                                                                                 : std::string("rss+phase");
                     },
                     [](P& p, const std::string& v) {
                       p.mapper.observation = v == "rss" ? ObservationModel::kRss
                                              : v == "phase" ? ObservationModel::kPhase : ObservationModel::kRssPhase;
                     }));
  t.push_back(text("odom_frame", "phase baselines from the odometry motion between two reads (\"\" = the map poses)",
                   [](auto& p) -> auto& { return p.pipeline.odom_frame; }));
  t.push_back(choice("phase.period", {"2pi", "pi"}, "the reported phase is modulo this (pi: readers with the pi ambiguity, ThingMagic)",
                     [](const P& p) { return p.mapper.phase.track.period < 4.0 ? std::string("pi") : std::string("2pi"); },
                     [](P& p, const std::string& v) { p.mapper.phase.track.period = v == "pi" ? M_PI : 2.0 * M_PI; }));
  t.push_back(number("phase.max_baseline_time", 1e-3, 60.0, "s", "reads of one tag, antenna and channel further apart are not paired",
                     [](auto& p) -> auto& { return p.mapper.phase.track.max_baseline_time; }));
  t.push_back(number("phase.min_baseline", 0.0, 10.0, "m", "antenna travel a pair needs (shorter ones tell little, mostly jitter)",
                     [](auto& p) -> auto& { return p.mapper.phase.track.min_baseline; }));
  t.push_back(number("phase.noise", 0.0, 3.0, "rad", "phase noise per read (sd)",
                     [](auto& p) -> auto& { return p.mapper.filter.phase_noise.phase_sd; }));
  t.push_back(number("phase.position_sd", 0.0, 10.0, "m", "absolute antenna position error (sd): a common shift of both reads",
                     [](auto& p) -> auto& { return p.mapper.filter.phase_noise.position_sd; }));
  t.push_back(number("phase.baseline_sd", 0.0, 1.0, "m/m", "error of the old antenna position relative to the new (odometry)",
                     [](auto& p) -> auto& { return p.mapper.filter.phase_noise.baseline_sd_per_m; }));
  t.push_back(number("phase.outlier_probability", 0.0, 0.99, "", "uniform share of the robust von Mises mixture",
                     [](auto& p) -> auto& { return p.mapper.filter.phase_outlier_probability; }));
  t.push_back(number("phase.weight", 1e-6, 1.0, "", "the pairs of one (antenna, channel) in one round share this (tempering)",
                     [](auto& p) -> auto& { return p.mapper.phase.weight; }));
  t.push_back(number("phase.spread_floor", 0.0, 10.0, "m", "published sd floor per axis in the phase modes (replaces spread_floor)",
                     [](auto& p) -> auto& { return p.mapper.phase.spread_floor; }));
  t.push_back(number("phase.resample_ess", 0.0, 1.0, "", "resample when the effective sample size falls below this share (0 = never)",
                     [](auto& p) -> auto& { return p.mapper.filter.resample_ess; }));
  t.push_back(number("phase.roughening", 0.0, 10.0, "", "jitter of the resampled copies, times the cloud's sd * N^(-1/d)",
                     [](auto& p) -> auto& { return p.mapper.filter.roughening; }));
  t.push_back(number("phase.gate_sd", 0.0, 100.0, "m", "rss+phase applies phase once the cloud's largest sd is at most this; 0 = always",
                     [](auto& p) -> auto& { return p.mapper.filter.phase_gate_sd; }));
  t.push_back(number("moved.after", 0.0, 1e6, "", "observations in a row that do not fit -> moved; 0 = off",
                     [](auto& p) -> auto& { return p.mapper.filter.moved_after; }));
  t.push_back(number("moved.p_detect", 0.0, 0.99, "", "p(d | estimate) below which a detection does not fit",
                     [](auto& p) -> auto& { return p.mapper.filter.moved_p_detect; }));
  t.push_back(integer("moved.min_detections", 1, 1000000, "", "only tags with at least this many detections",
                      [](auto& p) -> auto& { return p.mapper.filter.moved_min_detections; }));
  t.push_back(number("moved.max_std", 1e-3, 100.0, "m", "only tags whose largest sd is at most this",
                     [](auto& p) -> auto& { return p.mapper.filter.moved_max_std; }));
  // --- KLD-sampling
  t.push_back(boolean("kld.enabled", "KLD-sampling (Sect. V)", [](auto& p) -> auto& { return p.mapper.kld.enabled; }));
  t.push_back(number("kld.delta", 1e-9, 0.5, "", "1 - delta: probability that the KL error stays below epsilon",
                     [](auto& p) -> auto& { return p.mapper.kld.delta; }));
  t.push_back(number("kld.epsilon", 1e-6, 1.0, "", "KL error bound", [](auto& p) -> auto& { return p.mapper.kld.epsilon; }));
  t.push_back(number("kld.bin_size", 0.01, 100.0, "m", "edge of the cubic bins", [](auto& p) -> auto& { return p.mapper.kld.bin_size; }));
  t.push_back(integer("kld.k_min", 1, 10000000, "", "never fewer particles", [](auto& p) -> auto& { return p.mapper.kld.k_min; }));
  t.push_back(integer("kld.n_max", 1, 100000000, "", "never more draws", [](auto& p) -> auto& { return p.mapper.kld.n_max; }));
  // --- compact Gaussians
  t.push_back(boolean("compact.enabled", "keep converged tags as compact Gaussians",
                      [](auto& p) -> auto& { return p.mapper.filter.compact_enabled; }));
  t.push_back(number("compact.converge_std", 1e-3, 10.0, "m", "largest standard deviation of a converged tag",
                     [](auto& p) -> auto& { return p.mapper.filter.converge_std; }));
  t.push_back(integer("compact.min_detections", 1, 1000000, "", "detections before a tag may converge",
                      [](auto& p) -> auto& { return p.mapper.filter.converge_min_detections; }));
  t.push_back(number("compact.disagree_p_detect", 0.0, 0.99, "", "a detection with p(d | mean) below this disagrees",
                     [](auto& p) -> auto& { return p.mapper.filter.disagree_p_detect; }));
  t.push_back(integer("compact.expand_after", 1, 1000, "", "disagreeing detections in a row -> particles again",
                      [](auto& p) -> auto& { return p.mapper.filter.expand_after; }));
  t.push_back(integer("compact.expand_particles", 1, 10000000, "", "particles of a re-expanded tag",
                      [](auto& p) -> auto& { return p.mapper.filter.expand_particles; }));
  t.push_back(number("compact.expand_inflation", 1.0, 100.0, "", "the re-expanded cloud is this many times wider than the Gaussian",
                     [](auto& p) -> auto& { return p.mapper.filter.expand_inflation; }));
  // --- scale
  t.push_back(integer("shard_count", 1, 100000, "", "mappers sharing a site", [](auto& p) -> auto& { return p.mapper.shard_count; }));
  t.push_back(integer("shard_index", 0, 99999, "", "this one keeps tags with fnv1a64(EPC) % shard_count == shard_index",
                      [](auto& p) -> auto& { return p.mapper.shard_index; }));
  t.push_back(integer("threads", 1, 64, "", "worker threads (results do not depend on it)", [](auto& p) -> auto& { return p.mapper.threads; }));
  t.push_back(integer("batch_rounds", 1, 100000, "rounds", "queued before the workers run (results do not depend on it)",
                      [](auto& p) -> auto& { return p.mapper.batch_rounds; }));
  t.push_back(integer("seed", 0, 2147483647, "", "random seed", [](auto& p) -> auto& { return p.mapper.seed; }));
  // --- outputs (node only)
  t.push_back(number("publish_rate", 0.01, 100.0, "Hz", "/rfid/tag_map, /rfid/tag_markers, /rfid/tag_particles",
                     [](auto& p) -> auto& { return p.outputs.publish_rate; }));
  t.push_back(list("particle_tags", "tags whose particles go to /rfid/tag_particles; [\"*\"] = all",
                   [](auto& p) -> auto& { return p.outputs.particle_tags; }));
  t.push_back(integer("particles_max_points", 0, 10000000, "", "points of /rfid/tag_particles at most",
                      [](auto& p) -> auto& { return p.outputs.particles_max_points; }));
  t.push_back(number("marker_sigma", 0.1, 10.0, "", "covariance ellipsoids span +- this many standard deviations",
                     [](auto& p) -> auto& { return p.outputs.marker_sigma; }));
  t.push_back(text("map_file", "autosave / resume file (\"\" = off)", [](auto& p) -> auto& { return p.outputs.map_file; }));
  t.push_back(number("autosave_period", 0.0, 86400.0, "s", "of wall time (0 = off)", [](auto& p) -> auto& { return p.outputs.autosave_period; }));
  t.push_back(boolean("resume", "load map_file at start if it exists", [](auto& p) -> auto& { return p.outputs.resume; }));
  t.push_back(number("diagnostics_period", 0.05, 60.0, "s", "of wall time between /diagnostics updates",
                     [](auto& p) -> auto& { return p.outputs.diagnostics_period; }));
  return t;
}

std::string formatNumber(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

bool parseBool(const std::string& s, bool& out) {
  if (s == "true" || s == "on" || s == "1") {
    out = true;
    return true;
  }
  if (s == "false" || s == "off" || s == "0") {
    out = false;
    return true;
  }
  return false;
}

}  // namespace

std::string ParameterEntry::rosName() const {
  std::string out = name;
  std::replace(out.begin(), out.end(), '.', '/');
  return out;
}

std::string ParameterEntry::rangeText() const {
  if (type == ParameterType::kDouble || type == ParameterType::kInt) {
    const bool i = type == ParameterType::kInt;
    return "[" + formatNumber(min, i) + ", " + formatNumber(max, i) + "]";
  }
  if (type == ParameterType::kChoice) {
    std::string s = "one of:";
    for (std::size_t k = 0; k < choices.size(); ++k) s += (k == 0 ? " " : ", ") + choices[k];
    return s;
  }
  return "";
}

std::string ParameterEntry::format(const ParameterValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const long long* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&v)) return formatNumber(*d, false);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  std::string out = "[";
  const auto& l = std::get<std::vector<std::string>>(v);
  for (std::size_t k = 0; k < l.size(); ++k) out += (k == 0 ? "" : ", ") + l[k];
  return out + "]";
}

const std::vector<ParameterEntry>& tagMapperParameterTable() {
  static const std::vector<ParameterEntry> table = makeTable();
  return table;
}

const ParameterEntry* findTagMapperParameter(const std::string& name) {
  for (const auto& e : tagMapperParameterTable()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void checkTagMapperParameter(const ParameterEntry& e, const ParameterValue& v) {
  switch (e.type) {
    case ParameterType::kDouble: {
      const double x = std::get<double>(v);
      if (!(x >= e.min && x <= e.max)) {  // written so that NaN fails
        throw ParameterError(e.name, "value " + formatNumber(x, false) + " is outside the allowed range " + e.rangeText());
      }
      break;
    }
    case ParameterType::kInt: {
      const long long x = std::get<long long>(v);
      if (!(static_cast<double>(x) >= e.min && static_cast<double>(x) <= e.max)) {
        throw ParameterError(e.name, "value " + std::to_string(x) + " is outside the allowed range " + e.rangeText());
      }
      break;
    }
    case ParameterType::kChoice: {
      const std::string& s = std::get<std::string>(v);
      if (std::find(e.choices.begin(), e.choices.end(), s) == e.choices.end()) {
        throw ParameterError(e.name, "value '" + s + "' is not " + e.rangeText());
      }
      break;
    }
    default:
      break;
  }
}

void TagMapperParameters::validate() const {
  for (const auto& e : tagMapperParameterTable()) checkTagMapperParameter(e, e.get(*this));
  // Ranges that depend on another parameter.
  if (mapper.filter.z_max < mapper.filter.z_min) {
    throw ParameterError("z_max", "value " + formatNumber(mapper.filter.z_max, false) + " is below z_min = " +
                                      formatNumber(mapper.filter.z_min, false));
  }
  if (mapper.filter.z_levels == 1) throw ParameterError("z_levels", "value 1 is not allowed (0: continuous, or >= 2)");
  if (mapper.shard_index >= mapper.shard_count) {
    throw ParameterError("shard_index", "value " + std::to_string(mapper.shard_index) + " is outside the allowed range [0, shard_count - 1] = [0, " +
                                            std::to_string(mapper.shard_count - 1) + "]");
  }
  if (!(mapper.rss_max > mapper.rss_min)) {
    throw ParameterError("rss_max", "value " + formatNumber(mapper.rss_max, false) + " must be above rss_min = " +
                                        formatNumber(mapper.rss_min, false));
  }
  for (const auto* frame : {"map_frame", "base_frame"}) {
    if (std::get<std::string>(findTagMapperParameter(frame)->get(*this)).empty()) throw ParameterError(frame, "must not be empty");
  }
  // The core's own checks (never stricter than the table: test_tag_mapper_parameters.cpp).
  try {
    mapper.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("(core)", e.what());
  }
}

void setTagMapperParameter(TagMapperParameters& p, const ParameterEntry& e, const std::string& s) {
  ParameterValue v;
  switch (e.type) {
    case ParameterType::kDouble: {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != s.size()) throw ParameterError(e.name, "'" + s + "' is not a number");
      v = x;
      break;
    }
    case ParameterType::kInt: {
      std::size_t used = 0;
      long long x = 0;
      try {
        x = std::stoll(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != s.size()) throw ParameterError(e.name, "'" + s + "' is not an integer");
      v = x;
      break;
    }
    case ParameterType::kBool: {
      bool b = false;
      if (!parseBool(s, b)) throw ParameterError(e.name, "'" + s + "' is not true/false (or on/off)");
      v = b;
      break;
    }
    case ParameterType::kChoice:
    case ParameterType::kString:
      v = s;
      break;
    case ParameterType::kStringList: {
      std::vector<std::string> items;
      std::stringstream in(s);
      std::string item;
      while (std::getline(in, item, ',')) {
        if (!item.empty()) items.push_back(item);
      }
      v = items;
      break;
    }
  }
  checkTagMapperParameter(e, v);
  e.set(p, v);
}

void loadTagMapperParameters(const std::string& path, TagMapperParameters& p, std::set<std::string>* given) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  // Nested maps (kld, compact, moved) by prefix.
  std::map<std::string, rfid_core::YamlMap> maps;
  const auto mapOf = [&](const std::string& prefix) -> rfid_core::YamlMap& {
    if (prefix.empty()) return root;
    auto it = maps.find(prefix);
    if (it == maps.end()) it = maps.emplace(prefix, root.map(prefix)).first;
    return it->second;
  };
  try {
    for (const auto& e : tagMapperParameterTable()) {
      const auto dot = e.name.find('.');
      const std::string prefix = dot == std::string::npos ? "" : e.name.substr(0, dot);
      const std::string key = dot == std::string::npos ? e.name : e.name.substr(dot + 1);
      if (!prefix.empty() && !root.has(prefix)) continue;
      rfid_core::YamlMap& m = mapOf(prefix);
      if (!m.has(key)) continue;
      ParameterValue v;
      switch (e.type) {
        case ParameterType::kDouble: v = m.number(key); break;
        case ParameterType::kInt: {
          const double x = m.number(key);
          if (std::floor(x) != x || std::fabs(x) > 9e15) m.fail(m.node()[key], "'" + key + "' must be an integer");
          v = static_cast<long long>(x);
          break;
        }
        case ParameterType::kBool: v = m.boolean(key, false); break;
        case ParameterType::kChoice:
        case ParameterType::kString: v = m.text(key); break;
        case ParameterType::kStringList: {
          const YAML::Node seq = m.sequence(key);
          std::vector<std::string> items;
          for (const auto& item : seq) {
            if (!item.IsScalar()) m.fail(item, "'" + key + "' must be a list of strings");
            items.push_back(item.Scalar());
          }
          v = items;
          break;
        }
      }
      try {
        checkTagMapperParameter(e, v);
      } catch (const ParameterError& err) {
        m.fail(m.node()[key], err.what());
      }
      e.set(p, v);
      if (given != nullptr) given->insert(e.name);
    }
    for (auto& kv : maps) kv.second.finish();
    root.finish();
  } catch (const rfid_core::ConfigError& e) {
    throw std::runtime_error(e.what());
  }
}

void applyDependentDefaults(TagMapperParameters& p, const std::set<std::string>& given) {
  if (p.mapper.filter.dims == FilterDims::k2D && given.count("particles") == 0) p.mapper.filter.particles = 1000;
}

}  // namespace rfid_tag_mapper
