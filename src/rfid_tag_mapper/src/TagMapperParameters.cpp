#include "rfid_tag_mapper/TagMapperParameters.h"

#include <rfid_core/YamlMap.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

namespace rfid_tag_mapper {

namespace {

const char* const kOwner = "tag_mapper";
// Particles of a new tag in 2D unless `particles` is given (the paper's 2D filter).
constexpr int kParticles2D = 1000;

// "unit; meaning" (the table's documentation starts with the unit).
std::string doc(const std::string& unit, const std::string& meaning) { return unit.empty() ? meaning : unit + "; " + meaning; }

// `e`, calling `after` once it has stored a value (for a default that follows another parameter).
rfid_core::ParameterEntry thenCall(rfid_core::ParameterEntry e, std::function<void()> after) {
  e.set = [set = e.set, after = std::move(after)](const YAML::Node& value, const rfid_core::ParameterEntry::Fail& fail) {
    set(value, fail);
    after();
  };
  return e;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

rfid_core::ParameterTable TagMapperParameters::table() {
  rfid_core::ParameterTable t(kOwner);
  TagFilterParams& f = mapper.filter;
  // --- inputs
  t.addText("model_file", outputs.model_file, true,
            "REQUIRED: antenna model YAML written by learn_antenna_model (rfid_sensor_model)");
  t.addText("map_frame", pipeline.map_frame, false, "frame of the map and of the published estimates");
  t.addChoice("pose_source", pipeline.pose_source, {"tf", "amcl"},
              "tf: tf map -> <antenna frame> at each read's stamp; amcl: /amcl_pose + /odom");
  t.addText("base_frame", pipeline.base_frame, false, "robot frame (pose_source amcl: static tf base_frame -> antenna frames)");
  t.add("tf_wait", pipeline.tf_wait, 0.0, 10.0, doc("s", "an inventory waits at most this long for its poses"));
  t.add("amcl_latency", pipeline.amcl_latency, 0.0, 10.0,
        doc("s", "pose_source amcl: a round waits for an AMCL update after it, or until odometry is this far past it"));
  t.add("queue_size", pipeline.queue_size, 1, 1000000,
        doc("rounds", "waiting for the filters; when full the oldest is dropped (queue_overflow)"));
  t.add("max_future", pipeline.max_future, 0.0, 3600.0,
        doc("s", "rounds (reads) stamped more than this ahead of the clock are dropped"));
  // The node's tf buffer keeps 120 s: a round older than that can never get a pose, so max_age stays below it.
  t.add("max_age", pipeline.max_age, 0.0, 110.0,
        doc("s", "rounds (reads) older than this are dropped (0 = off; the tf buffer keeps 120 s)"));
  t.add("time_jump_tolerance", pipeline.time_jump_tolerance, 0.0, 3600.0,
        doc("s", "the clock or the stamps going back by more than this is a jump (reset)"));
  t.add("stalled_clock_wait", pipeline.stalled_clock_wait, 0.05, 60.0,
        doc("s", "(wall) a clock standing still this long ends the wait for poses"));
  t.addTexts("antennas", mapper.antennas, "antenna frames to use; [] = every antenna");
  t.add("rss_min", mapper.rss_min, -200.0, 50.0, doc("dBm", "reads with RSS outside [rss_min, rss_max] are counted and skipped"));
  t.add("rss_max", mapper.rss_max, -200.0, 50.0, doc("dBm", "above rss_min"));
  // --- the per-tag particle filter. `particles` follows `dims` until a source gives it; `dims` comes first,
  // so that a source giving both keeps its `particles` (every reader stores the entries in table order).
  rfid_core::ParameterTable filter(kOwner);
  filter.addChoice<FilterDims>("dims", f.dims, {{"3", FilterDims::k3D}, {"2", FilterDims::k2D}},
                               "\"3\": 3D filter; \"2\": fixed height");
  filter.add("particles", f.particles, 1, 10000000, "particles of a new tag (1000 when dims is \"2\" and particles is not set)");
  t.addEntry(thenCall(filter.entries()[0], [this] {
    if (!particles_given) mapper.filter.particles = mapper.filter.dims == FilterDims::k2D ? kParticles2D : TagFilterParams{}.particles;
  }));
  t.addEntry(thenCall(filter.entries()[1], [this] { particles_given = true; }));
  t.add("z_min", f.z_min, -100.0, 100.0, doc("m", "height range of a new 3D tag"));
  t.add("z_max", f.z_max, -100.0, 100.0, doc("m", "at least z_min"));
  t.add("z_levels", f.z_levels, 0, 1000, "0: continuous heights; n >= 2: n equally spaced heights in [z_min, z_max]");
  t.add("fixed_height", f.fixed_height, -100.0, 100.0, doc("m", "height of every particle in 2D"));
  t.add("init_range", f.init_range, 0.0, 1000.0,
        doc("m", "x/y radius of a new tag around the antenna; 0 = the model's maximum range"));
  t.add("collapse_detections", f.collapse_detections, 1, 1000,
        "detections in a row that contradict every particle -> re-initialise");
  t.add("negative_information", mapper.negative_information, "Sect. VI: non-detections of the round's other antennas");
  t.add("likelihood_exponent", mapper.likelihood_exponent, 1e-3, 1.0,
        "scales every log-likelihood; 1 = the paper's Bayes update");
  t.add("min_update_distance", mapper.min_update_distance, 0.0, 100.0,
        doc("m", "an antenna updates a tag again only after moving this far; 0 = every round"));
  // --- the observation model: correlated reads
  t.addChoice<UpdateRule>("update", mapper.update, {{"decorrelated", UpdateRule::kDecorrelated}, {"paper", UpdateRule::kPaper}},
                          "decorrelated: a pair's reads over one stretch of travel are one observation; paper: Eq. 3");
  t.add("decorrelation_length", mapper.decorrelation_length, 1e-3, 100.0, doc("m", "antenna travel per independent observation"));
  t.add("decorrelation_angle", mapper.decorrelation_angle, 1e-3, 10.0, doc("rad", "antenna turn per independent observation"));
  t.add("spread_floor", mapper.spread_floor_cells, 0.0, 10.0,
        doc("cells", "published sd floor per axis, times the model's cell edge / sqrt(12)"));
  t.add("resample_ess", f.rss_resample_ess, 0.0, 1.0,
        "decorrelated update: resample a cloud when its effective sample size falls below this share (0 = never, as the paper)");
  t.add("roughening", f.rss_roughening, 0.0, 10.0, "jitter of those resampled copies, times the cloud's sd * N^(-1/d)");
  // --- phase (issue 16)
  t.addChoice<ObservationModel>(
      "observation", mapper.observation,
      {{"rss", ObservationModel::kRss}, {"phase", ObservationModel::kPhase}, {"rss+phase", ObservationModel::kRssPhase}},
      "rss: the antenna model; phase: phase differences of read pairs only; rss+phase: both (RSS coarse, phase fine)");
  t.addText("odom_frame", pipeline.odom_frame, true, "phase baselines from the odometry motion between two reads (\"\" = the map poses)");
  t.addChoice<double>("phase/period", mapper.phase.track.period, {{"2pi", 2.0 * M_PI}, {"pi", M_PI}},
                      "the reported phase is modulo this (pi: readers with the pi ambiguity, ThingMagic)");
  t.add("phase/max_baseline_time", mapper.phase.track.max_baseline_time, 1e-3, 60.0,
        doc("s", "reads of one tag, antenna and channel further apart are not paired"));
  t.add("phase/min_baseline", mapper.phase.track.min_baseline, 0.0, 10.0,
        doc("m", "antenna travel a pair needs (shorter ones tell little, mostly jitter)"));
  t.add("phase/noise", f.phase_noise.phase_sd, 0.0, 3.0, doc("rad", "phase noise per read (sd); unused with phase/model_file"));
  t.addText("phase/model_file", mapper.phase.model_file, true,
            "learned reader noise + multipath by RSS and baseline (map_tags --learn-phase-model); \"\" = phase/noise");
  t.add("phase/position_sd", f.phase_noise.position_sd, 0.0, 10.0,
        doc("m", "absolute antenna position error (sd): a common shift of both reads"));
  t.add("phase/baseline_sd", f.phase_noise.baseline_sd_per_m, 0.0, 1.0,
        doc("m/m", "error of the old antenna position relative to the new (odometry)"));
  t.add("phase/outlier_probability", f.phase_outlier_probability, 0.0, 0.99, "uniform share of the robust von Mises mixture");
  t.add("phase/weight", mapper.phase.weight, 1e-6, 1.0, "the pairs of one (antenna, channel) in one round share this (tempering)");
  t.add("phase/spread_floor", mapper.phase.spread_floor, 0.0, 10.0,
        doc("m", "published sd floor per axis in the phase modes (replaces spread_floor)"));
  t.add("phase/resample_ess", f.resample_ess, 0.0, 1.0, "resample when the effective sample size falls below this share (0 = never)");
  t.add("phase/roughening", f.roughening, 0.0, 10.0, "jitter of the resampled copies, times the cloud's sd * N^(-1/d)");
  t.add("phase/gate_sd", f.phase_gate_sd, 0.0, 100.0,
        doc("m", "rss+phase applies phase once the cloud's largest sd is at most this; 0 = always"));
  // --- moved tags
  t.add("moved/after", f.moved_after, 0.0, 1e6, "observations in a row that do not fit -> moved; 0 = off");
  t.add("moved/p_detect", f.moved_p_detect, 0.0, 0.99, "p(d | estimate) below which a detection does not fit");
  t.add("moved/min_detections", f.moved_min_detections, 1, 1000000, "only tags with at least this many detections");
  t.add("moved/max_std", f.moved_max_std, 1e-3, 100.0, doc("m", "only tags whose largest sd is at most this"));
  // --- KLD-sampling
  t.add("kld/enabled", mapper.kld.enabled, "KLD-sampling (Sect. V)");
  t.add("kld/delta", mapper.kld.delta, 1e-9, 0.5, "1 - delta: probability that the KL error stays below epsilon");
  t.add("kld/epsilon", mapper.kld.epsilon, 1e-6, 1.0, "KL error bound");
  t.add("kld/bin_size", mapper.kld.bin_size, 0.01, 100.0, doc("m", "edge of the cubic bins"));
  t.add("kld/k_min", mapper.kld.k_min, 1, 10000000, "never fewer particles");
  t.add("kld/n_max", mapper.kld.n_max, 1, 100000000, "never more draws");
  // --- compact Gaussians
  t.add("compact/enabled", f.compact_enabled, "keep converged tags as compact Gaussians");
  t.add("compact/converge_std", f.converge_std, 1e-3, 10.0, doc("m", "largest standard deviation of a converged tag"));
  t.add("compact/min_detections", f.converge_min_detections, 1, 1000000, "detections before a tag may converge");
  t.add("compact/disagree_p_detect", f.disagree_p_detect, 0.0, 0.99, "a detection with p(d | mean) below this disagrees");
  t.add("compact/expand_after", f.expand_after, 1, 1000, "disagreeing detections in a row -> particles again");
  t.add("compact/expand_particles", f.expand_particles, 1, 10000000, "particles of a re-expanded tag");
  t.add("compact/expand_inflation", f.expand_inflation, 1.0, 100.0, "the re-expanded cloud is this many times wider than the Gaussian");
  // --- dormant tags (store scale)
  t.add("dormant/after", f.dormant_after, 0.0, 1e6,
        doc("s", "of stamp time without a detection before a particle cloud is thinned (0 = never)"));
  t.add("dormant/particles", f.dormant_particles, 16, 1000000,
        "particles a dormant cloud keeps (mean and covariance kept; drawn back up at its next detection)");
  // --- scale
  t.add("shard_count", mapper.shard_count, 1, 100000, "mappers sharing a site");
  t.add("shard_index", mapper.shard_index, 0, 99999, "this one keeps tags with fnv1a64(EPC) % shard_count == shard_index");
  t.add("threads", mapper.threads, 1, 64, "worker threads (results do not depend on it)");
  t.add("batch_rounds", mapper.batch_rounds, 1, 100000, doc("rounds", "queued before the workers run (results do not depend on it)"));
  t.add("seed", mapper.seed, 2147483647, "random seed");
  // --- outputs (node only)
  t.add("publish_rate", outputs.publish_rate, 0.01, 100.0, doc("Hz", "/rfid/tag_map, /rfid/tag_markers, /rfid/tag_particles"));
  t.addTexts("particle_tags", outputs.particle_tags, "tags whose particles go to /rfid/tag_particles; [\"*\"] = all");
  t.add("particles_max_points", outputs.particles_max_points, 0, 10000000, "points of /rfid/tag_particles at most");
  t.add("marker_sigma", outputs.marker_sigma, 0.1, 10.0, "covariance ellipsoids span +- this many standard deviations");
  t.addText("map_file", outputs.map_file, true, "autosave / resume file (\"\" = off)");
  t.add("autosave_period", outputs.autosave_period, 0.0, 86400.0, doc("s", "of wall time (0 = off)"));
  t.add("resume", outputs.resume, "load map_file at start if it exists");
  t.add("diagnostics_period", outputs.diagnostics_period, 0.05, 60.0, doc("s", "of wall time between /diagnostics updates"));
  return t;
}

void TagMapperParameters::validate() const {
  TagMapperParameters copy = *this;
  copy.table().validate();
  const auto fail = [](const std::string& name, const std::string& problem) {
    throw rfid_core::ParameterError(kOwner, name, problem);
  };
  // Ranges that depend on another parameter.
  const TagFilterParams& f = mapper.filter;
  if (f.z_max < f.z_min) fail("z_max", "value " + number(f.z_max) + " is below z_min = " + number(f.z_min));
  if (f.z_levels == 1) fail("z_levels", "value 1 is not allowed (0: continuous, or >= 2)");
  if (mapper.shard_index >= mapper.shard_count) {
    fail("shard_index", "value " + std::to_string(mapper.shard_index) + " is outside the allowed range [0, shard_count - 1] = [0, " +
                            std::to_string(mapper.shard_count - 1) + "]");
  }
  if (!(mapper.rss_max > mapper.rss_min)) {
    fail("rss_max", "value " + number(mapper.rss_max) + " must be above rss_min = " + number(mapper.rss_min));
  }
}

void loadTagMapperParameters(const std::string& path, TagMapperParameters& p) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  p.table().readAll(root);
}

}  // namespace rfid_tag_mapper
