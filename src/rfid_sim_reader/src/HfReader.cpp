#include "rfid_sim_reader/HfReader.h"

#include "rfid_sim_reader/ConfigError.h"

#include <algorithm>

namespace rfid_sim_reader {

ParameterTable HfReaderParams::table() {
  ParameterTable t("hf reader '" + model + "'");
  t.add("radius_m", radius_m, 0.001, 1.0, "m, detection circle radius; Heß & Röhrig: 0.100 at 15 mm height");
  t.add("poll_period_s", poll_period_s, 0.001, 10.0, "s, reader poll period");
  t.add("latency_s", latency_s, 0.0, 1.0, "s, mean delay sample -> host");
  t.add("latency_jitter_s", latency_jitter_s, 0.0, 1.0, "s, uniform +- jitter of the delay");
  t.add("detection_probability", detection_probability, 0.0, 1.0, "probability of a read inside the area");
  t.add("placement_sigma_m", placement_sigma_m, 0.0, 0.1, "m, tag placement noise per axis");
  return t;
}

HfReaderParams hfReaderPreset(const std::string& name) {
  if (name == "kts_srr1356") return HfReaderParams{};
  throw ConfigError("unknown hf reader preset '" + name + "' (known: kts_srr1356)");
}

HfReader::HfReader(HfReaderParams params, const World& world, std::uint64_t environment_seed, std::uint64_t run_seed)
    : params_(std::move(params)), world_(world), rng_(Random::mix(run_seed, Random::hash("hf_reader"))) {
  params_.validate();
  if (params_.latency_jitter_s > params_.latency_s)
    throw ConfigError("hf reader: latency_jitter_s must not exceed latency_s");
  for (const Tag& tag : world_.tags) {
    Random r(Random::mix(environment_seed, Random::hash("placement:" + tag.epc)));
    Eigen::Vector3d p = tag.position;
    p.x() += params_.placement_sigma_m * r.normal();
    p.y() += params_.placement_sigma_m * r.normal();
    true_positions_.push_back(p);
  }
  grid_ = std::make_unique<TagGrid>(true_positions_, 0.5);
}

SimFloorRead HfReader::poll(double t, const Eigen::Isometry3d& antenna) {
  SimFloorRead out;
  out.sample_time = t;
  out.stamp = t + params_.latency_s + params_.latency_jitter_s * (2.0 * rng_.uniform() - 1.0);
  const Eigen::Vector2d center = antenna.translation().head<2>();
  candidates_.clear();
  grid_->query(center, params_.radius_m, candidates_);
  if (candidates_.empty()) return out;
  // With a 250 mm grid and R = 100 mm at most one tag is inside; if a denser floor puts several there,
  // the reader's anticollision returns the strongest coupling, i.e. the nearest.
  std::size_t best = candidates_.front();
  double best_d = 1e9;
  for (std::size_t i : candidates_) {
    const double d = (true_positions_[i].head<2>() - center).norm();
    if (d < best_d || (d == best_d && i < best)) best = i, best_d = d;
  }
  if (!rng_.bernoulli(params_.detection_probability)) return out;
  out.detected = true;
  out.epc = world_.tags[best].epc;
  return out;
}

}  // namespace rfid_sim_reader
