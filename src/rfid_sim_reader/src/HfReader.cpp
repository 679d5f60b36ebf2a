#include "rfid_sim_reader/HfReader.h"

#include <stdexcept>

#include "rfid_core/ConfigError.h"

#include <algorithm>

namespace rfid_sim_reader {

void HfReaderParams::validate() {
  try {
    table().validate();
  } catch (const std::invalid_argument& e) {  // the simulator refuses every bad configuration as ConfigError
    throw rfid_core::ConfigError(e.what());
  }
}

rfid_core::ParameterTable HfReaderParams::table() {
  rfid_core::ParameterTable t("hf reader '" + model + "'");
  t.add("radius_m", radius_m, 0.001, 1.0, "m, detection circle radius; Heß & Röhrig: 0.100 at 15 mm height");
  t.add("poll_period_s", poll_period_s, 0.001, 10.0, "s, reader poll period");
  t.add("latency_s", latency_s, 0.0, 1.0, "s, mean delay sample -> host");
  t.add("latency_jitter_s", latency_jitter_s, 0.0, 1.0, "s, uniform +- jitter of the delay");
  t.add("detection_probability", detection_probability, 0.0, 1.0, "probability of a read inside the area");
  t.add("placement_sigma_m", placement_sigma_m, 0.0, 0.1, "m, tag placement noise per axis");
  t.add("radius_sigma_m", radius_sigma_m, 0.0, 0.05, "m, per-tag spread of the detection radius");
  t.add("mount_offset_sigma_m", mount_offset_sigma_m, 0.0, 0.05, "m, field centre vs antenna frame per axis (per environment)");
  t.add("tilt_deg", tilt_deg, 0.0, 30.0, "deg, antenna tilt about its y axis");
  t.add("mount_height_m", mount_height_m, 0.0, 0.2, "m, antenna above the floor");
  t.add("read_time_s", read_time_s, 0.0, 0.2, "s, transaction time: the tag must be in the field at start and end");
  t.add("duplicate_probability", duplicate_probability, 0.0, 1.0, "probability a result is delivered twice");
  return t;
}

HfReaderParams hfReaderPreset(const std::string& name) {
  // Sources (README "HF floor reader"): radius, height: Heß & Röhrig; detection probability "nearly 1":
  // Heß & Röhrig; read time: ISO 15693 single-slot inventory at 26.5 kbit/s (~10-20 ms, standard);
  // radius spread, mounting offset, tilt, duplicates, latency: chosen (no recording of this reader).
  if (name == "kts_srr1356") return HfReaderParams{};
  throw rfid_core::ConfigError("unknown hf reader preset '" + name + "' (known: kts_srr1356)");
}

HfReader::HfReader(HfReaderParams params, const World& world, std::uint64_t environment_seed, std::uint64_t run_seed)
    : params_(std::move(params)), world_(world), rng_(Random::mix(run_seed, Random::hash("hf_reader"))) {
  params_.validate();
  if (params_.latency_jitter_s > params_.latency_s)
    throw rfid_core::ConfigError("hf reader: latency_jitter_s must not exceed latency_s");
  for (const Tag& tag : world_.tags) {
    Random r(Random::mix(environment_seed, Random::hash("placement:" + tag.epc)));
    Eigen::Vector3d p = tag.position;
    p.x() += params_.placement_sigma_m * r.normal();
    p.y() += params_.placement_sigma_m * r.normal();
    true_positions_.push_back(p);
    radius_.push_back(std::max(0.2 * params_.radius_m, params_.radius_m + params_.radius_sigma_m * r.normal()));
  }
  Random mount(Random::mix(environment_seed, Random::hash("hf_mount:" + params_.model)));
  offset_.x() = params_.mount_offset_sigma_m * mount.normal();
  offset_.y() = params_.mount_offset_sigma_m * mount.normal();
  // A tilted loop couples to the floor ahead of its origin: its centre moves by h tan(tilt) along x.
  offset_.x() += params_.mount_height_m * std::tan(params_.tilt_deg * M_PI / 180.0);
  grid_ = std::make_unique<TagGrid>(true_positions_, 0.5);
}

bool HfReader::insideField(std::size_t tag, const Eigen::Isometry3d& antenna) const {
  // Field frame on the floor: the antenna's x axis projected (for the downward-looking floor antenna its
  // x points down; then its z is the robot heading: use the projected z if x is vertical).
  Eigen::Vector3d ax = antenna.linear().col(0);
  if (std::hypot(ax.x(), ax.y()) < 0.5) ax = antenna.linear().col(2);
  Eigen::Vector2d u(ax.x(), ax.y());
  u = u.norm() > 1e-9 ? Eigen::Vector2d(u.normalized()) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d centre = antenna.translation().head<2>() + offset_.x() * u + offset_.y() * v;
  const Eigen::Vector2d d = true_positions_[tag].head<2>() - centre;
  // The tilt stretches the footprint along u by 1 / cos(tilt).
  const double stretch = 1.0 / std::cos(params_.tilt_deg * M_PI / 180.0);
  const double a = d.dot(u) / stretch, b = d.dot(v);
  return a * a + b * b <= radius_[tag] * radius_[tag];
}

SimFloorRead HfReader::poll(double t, const Eigen::Isometry3d& antenna, const Eigen::Isometry3d& antenna_before) {
  SimFloorRead out;
  out.sample_time = t;
  out.stamp = t + params_.latency_s + params_.latency_jitter_s * (2.0 * rng_.uniform() - 1.0);
  const Eigen::Vector2d center = antenna.translation().head<2>();
  candidates_.clear();
  const double reach = 2.0 * params_.radius_m + 2.0 * params_.mount_offset_sigma_m * 4.0 + 0.05;
  grid_->query(center, reach, candidates_);
  // With a 250 mm grid and R = 100 mm at most one tag is inside; if a denser floor puts several there,
  // the reader's anticollision returns the strongest coupling, i.e. the nearest.
  std::size_t best = 0;
  double best_d = 1e9;
  bool any = false;
  for (std::size_t i : candidates_) {
    if (!insideField(i, antenna) || !insideField(i, antenna_before)) continue;
    const double d = (true_positions_[i].head<2>() - center).norm();
    if (!any || d < best_d || (d == best_d && i < best)) best = i, best_d = d, any = true;
  }
  if (!any) return out;
  if (!rng_.bernoulli(params_.detection_probability)) return out;
  out.detected = true;
  out.epc = world_.tags[best].epc;
  out.duplicate = rng_.bernoulli(params_.duplicate_probability);
  return out;
}

}  // namespace rfid_sim_reader
