#include "rfid_trajectory_pf/TrajectoryConfigFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace rfid_trajectory_pf {

namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(path_ + ": key '" + key + "': " + what);
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(key, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }

  // Integers within [lo, hi]; "5.0" is accepted, "5.5" is not.
  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    const double v = number(n, key);
    if (v != std::floor(v)) fail(key, "expected an integer, got '" + n.Scalar() + "'");
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(key, "value " + n.Scalar() + " is outside the allowed range [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return static_cast<long long>(v);
  }

  bool boolean(const YAML::Node& n, const std::string& key) const {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
    return v;
  }

  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a string");
    return n.Scalar();
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

using Setter = std::function<void(const Reader&, const YAML::Node&, const std::string&)>;

// Walks a mapping; every key must have a setter (sub-mappings are handled by their setters).
void readMapping(const Reader& r, const YAML::Node& map, const std::string& prefix,
                 const std::map<std::string, Setter>& setters) {
  if (!map.IsMap()) r.fail(prefix.empty() ? "(top level)" : prefix.substr(0, prefix.size() - 1), "expected a mapping");
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) r.fail(prefix + "?", "keys must be plain names");
    const std::string key = prefix + entry.first.Scalar();
    const auto it = setters.find(key);
    if (it == setters.end()) r.fail(key, "unknown key");
    it->second(r, entry.second, key);
  }
}

}  // namespace

TrajectoryConfig loadTrajectoryConfig(const std::string& path, const TrajectoryEstimatorParams& base) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  TrajectoryConfig config;
  config.estimator = base;
  auto& p = config.estimator;
  auto& f = p.filter;
  auto& m = f.motion;
  auto& o = p.odometry;
  const Reader r(path);
  if (root.IsNull()) return config;  // an empty file changes nothing

  auto num = [](double& target) {
    return Setter([&target](const Reader& r, const YAML::Node& n, const std::string& k) { target = r.number(n, k); });
  };
  auto integer = [](int& target, long long lo, long long hi) {
    return Setter([&target, lo, hi](const Reader& r, const YAML::Node& n, const std::string& k) {
      target = static_cast<int>(r.integer(n, k, lo, hi));
    });
  };
  // Node-only keys: checked for their type, not used by the estimator.
  const Setter any_bool = [](const Reader& r, const YAML::Node& n, const std::string& k) { r.boolean(n, k); };
  const Setter any_text = [](const Reader& r, const YAML::Node& n, const std::string& k) { r.text(n, k); };
  const Setter any_number = [](const Reader& r, const YAML::Node& n, const std::string& k) { r.number(n, k); };

  std::map<std::string, Setter> motion = {
      {"motion/rot_per_rot", num(m.rot_per_rot)},     {"motion/rot_per_trans", num(m.rot_per_trans)},
      {"motion/trans_per_trans", num(m.trans_per_trans)}, {"motion/trans_per_rot", num(m.trans_per_rot)},
      {"motion/min_rot_std", num(m.min_rot_std)},     {"motion/min_trans_std", num(m.min_trans_std)},
      {"motion/from_model", [&p](const Reader& r, const YAML::Node& n, const std::string& k) {
         p.motion_from_model = r.boolean(n, k);
       }}};
  std::map<std::string, Setter> odometry = {{"odometry/max_gap", num(o.max_gap)},
                                            {"odometry/max_speed", num(o.max_speed)},
                                            {"odometry/max_turn_rate", num(o.max_turn_rate)},
                                            {"odometry/horizon", num(o.horizon)}};
  std::map<std::string, Setter> top = {
      {"model", [&config](const Reader& r, const YAML::Node& n, const std::string& k) { config.model = r.text(n, k); }},
      {"particles", integer(f.particles, 1, 10000000)},
      {"e_min", integer(f.e_min, 1, 10000)},
      {"s_max", integer(f.s_max, 1, 10000)},
      {"resample_threshold", num(f.resample_threshold)},
      {"candidate_min_age", num(f.candidate_min_age)},
      {"candidate_axis_tolerance", num(f.candidate_axis_tolerance)},
      {"oblivion_age", num(f.oblivion_age)},
      {"seed", [&f](const Reader& r, const YAML::Node& n, const std::string& k) {
         f.seed = static_cast<std::uint64_t>(r.integer(n, k, 0, 2147483647));
       }},
      {"rot_noise_scale", num(p.rot_noise_scale)},
      {"odometry_wait", num(p.odometry_wait)},
      {"max_pending", integer(p.max_pending, 1, 1000000)},
      {"density_tolerance", num(p.density_tolerance)},
      {"min_ess_ratio", num(f.min_ess_ratio)},
      {"min_evidence_ratio", num(f.min_evidence_ratio)},
      {"similarity", [&f](const Reader& r, const YAML::Node& n, const std::string& k) {
         try {
           f.similarity = parseSimilarity(r.text(n, k));
         } catch (const std::invalid_argument& e) {
           r.fail(k, e.what());
         }
       }},
      {"estimate", [&p](const Reader& r, const YAML::Node& n, const std::string& k) {
         try {
           p.estimate = parseTrajectoryEstimate(r.text(n, k));
         } catch (const std::invalid_argument& e) {
           r.fail(k, e.what());
         }
       }},
      {"motion", [&motion](const Reader& r, const YAML::Node& n, const std::string&) {
         readMapping(r, n, "motion/", motion);
       }},
      {"odometry", [&odometry](const Reader& r, const YAML::Node& n, const std::string&) {
         readMapping(r, n, "odometry/", odometry);
       }},
      {"antennas", [&p](const Reader& r, const YAML::Node& n, const std::string& k) {
         if (!n.IsSequence()) r.fail(k, "expected a list of antenna frames");
         p.antennas.clear();
         for (std::size_t i = 0; i < n.size(); ++i) p.antennas.push_back(r.text(n[i], k + "[" + std::to_string(i) + "]"));
       }},
      {"map_frame", any_text},
      {"odom_frame", any_text},
      {"publish_tf", any_bool},
      {"publish_particles", any_bool},
      {"path_every", any_number},
      {"time_jump_tolerance", any_number},
      {"future_tolerance", any_number},
      {"max_message_age", any_number},
  };
  readMapping(r, root, "", top);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {  // names the parameter and its range
    throw std::invalid_argument(path + ": " + e.what());
  }
  return config;
}

}  // namespace rfid_trajectory_pf
