#include "rfid_sim_reader/Simulation.h"

#include "rfid_sim_reader/AmclStandIn.h"
#include "rfid_sim_reader/DiffDriveOdometry.h"
#include "rfid_sim_reader/MecanumOdometry.h"

#include <cmath>
#include <functional>
#include <map>
#include <memory>

namespace rfid_sim_reader {

std::uint64_t environmentSeed(const World& world, const Scenario& scenario) {
  return Random::mix(Random::hash("world:" + world.name), scenario.environment_seed);
}

Simulation::Simulation(const World& world, const Scenario& scenario, std::uint64_t seed)
    : world_(world), scenario_(scenario), seed_(seed) {}

namespace {

// Time-ordered release of samples: readers finish a round after the poses it used, so their output is
// held until every earlier sample has been released.
class EventQueue {
 public:
  void push(double t, std::function<void()> f) { events_.emplace(std::make_pair(t, seq_++), std::move(f)); }
  void releaseUntil(double t) {
    while (!events_.empty() && events_.begin()->first.first <= t) {
      auto f = std::move(events_.begin()->second);
      events_.erase(events_.begin());
      f();
    }
  }
  void releaseAll() { releaseUntil(std::numeric_limits<double>::infinity()); }

 private:
  std::multimap<std::pair<double, long>, std::function<void()>> events_;
  long seq_ = 0;
};

}  // namespace

SimulationSummary Simulation::run(SimulationSink& sink) {
  const Scenario& sc = scenario_;
  const double dt = 1.0 / sc.odom_rate;
  const double t0 = sc.start_time;
  const std::uint64_t env_seed = environmentSeed(world_, sc);

  PathFollower follower(sc.follower, sc.waypoints);
  DiffDriveOdometry diff(sc.diff_noise, seed_);
  MecanumOdometry mecanum(sc.mecanum_noise, seed_);
  AmclStandIn amcl(sc.amcl, seed_);
  std::unique_ptr<UhfReader> uhf;
  if (sc.has_uhf) uhf = std::make_unique<UhfReader>(sc.uhf, world_, env_seed, seed_);
  std::unique_ptr<HfReader> hf;
  if (sc.has_hf) hf = std::make_unique<HfReader>(sc.hf, world_, env_seed, seed_);

  std::vector<Pose2> history{sc.start};
  auto truthAt = [&](double t) {
    const double k = (t - t0) / dt;
    if (k <= 0.0) return history.front();
    const auto i = static_cast<std::size_t>(std::floor(k));
    if (i + 1 >= history.size()) return history.back();
    const double f = k - static_cast<double>(i);
    const Pose2& a = history[i];
    const Pose2& b = history[i + 1];
    return Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrapAngle(a.yaw + f * wrapAngle(b.yaw - a.yaw))};
  };

  SimulationSummary sum;
  sum.start = t0;
  EventQueue queue;
  Pose2 truth = sc.start;
  Pose2 odom;  // odom frame starts at the robot's start pose
  Pose2 map_to_odom = sc.start;
  bool have_map_to_odom = false;
  double next_tf = t0;

  std::vector<int> antenna_order;
  for (std::size_t i = 0; i < sc.uhf_antennas.size(); ++i) antenna_order.push_back(static_cast<int>(i));
  const double max_round =
      sc.has_uhf ? sc.uhf_antennas.size() * (sc.uhf.dwell_time_s + sc.uhf.timing_jitter_s + sc.uhf.antenna_switch_s) +
                       sc.uhf.round_overhead_s
                 : 0.0;
  double next_round = t0;
  double next_poll = t0;
  const double horizon = max_round + (sc.has_hf ? sc.hf.latency_s + sc.hf.latency_jitter_s : 0.0) + 2.0 * dt;
  double finished_since = -1.0;

  auto emitAmcl = [&](double t) {
    if (!sc.amcl_enabled || !amcl.update(truth)) return;
    ++sum.amcl_updates;
    AmclSample a{t, amcl.estimate(), {sc.amcl.sigma_xy, sc.amcl.sigma_xy, sc.amcl.sigma_yaw}};
    // map->odom such that map->odom->base_link is the AMCL estimate at this instant.
    map_to_odom = amcl.estimate().compose(odom.inverse());
    have_map_to_odom = true;
    queue.push(t, [&sink, a] { sink.amcl(a); });
  };

  OdometrySample first{t0, odom, truth, {}, {}, 0.0};
  queue.push(t0, [&sink, first] { sink.odometry(first); });
  emitAmcl(t0);

  for (long k = 1;; ++k) {
    const double t = t0 + k * dt;
    const Twist2 cmd = follower.command(truth, dt);
    const BodyIncrement inc = incrementOf(cmd, dt);
    sum.distance += std::hypot(inc.dx, inc.dy);
    truth = integrate(truth, inc);
    history.push_back(truth);
    OdometrySample o;
    o.stamp = t;
    o.truth = truth;
    o.true_twist = cmd;
    BodyIncrement measured;
    if (sc.mecanum) {
      const MecanumMeasurement m = mecanum.measure(inc);
      measured = m.odometry;
      o.coupling_error = mecanum.couplingError();
    } else {
      measured = diff.measure(inc);
    }
    odom = integrate(odom, measured);
    o.odom = odom;
    o.odom_twist = {measured.dx / dt, measured.dy / dt, measured.dyaw / dt};
    queue.push(t, [&sink, o] { sink.odometry(o); });
    ++sum.odometry_samples;
    emitAmcl(t);
    if (have_map_to_odom && t >= next_tf) {
      MapToOdomSample m{t, map_to_odom};
      queue.push(t, [&sink, m] { sink.mapToOdom(m); });
      next_tf += 1.0 / sc.amcl.tf_rate;
    }
    if (uhf) {
      while (next_round + max_round <= t) {
        auto pose = [&](int a, double when) {
          return truthAt(when).isometry() * sc.uhf_antennas[static_cast<std::size_t>(a)].pose;
        };
        auto inv = std::make_shared<SimInventory>(uhf->inventoryRound(next_round, antenna_order, pose));
        ++sum.inventories;
        sum.reads += static_cast<long>(inv->reads.size());
        for (const auto& r : inv->reads) sum.ghost_reads += r.ghost ? 1 : 0;
        next_round = inv->stamp;
        queue.push(inv->stamp, [&sink, inv] { sink.inventory(*inv); });
      }
    }
    if (hf) {
      while (next_poll <= t) {
        const SimFloorRead r = hf->poll(next_poll, truthAt(next_poll).isometry() * sc.hf_antenna.pose);
        ++sum.floor_polls;
        sum.floor_detections += r.detected ? 1 : 0;
        queue.push(r.stamp, [&sink, r] { sink.floorRead(r); });
        next_poll += sc.hf.poll_period_s;
      }
    }
    queue.releaseUntil(t - horizon);

    const bool enough_rounds = sc.min_inventories > 0 && sum.inventories >= sc.min_inventories;
    if (sc.min_inventories == 0 && follower.finished() && finished_since < 0.0) finished_since = t;
    const bool path_done = finished_since >= 0.0 && t - finished_since >= 1.0;
    if (enough_rounds || path_done || t - t0 >= sc.max_duration) {
      sum.end = t;
      break;
    }
  }
  queue.releaseAll();
  sum.final_truth = truth;
  sum.final_odom = odom;
  return sum;
}

}  // namespace rfid_sim_reader
