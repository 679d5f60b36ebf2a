#include "rfid_sim_reader/Simulation.h"


#include "rfid_sim_reader/PoseHistory.h"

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

  SimulatedRobot robot(sc, seed_);
  std::unique_ptr<UhfReader> uhf;
  if (sc.has_uhf) uhf = std::make_unique<UhfReader>(sc.uhf, world_, env_seed, seed_);
  std::unique_ptr<HfReader> hf;
  if (sc.has_hf) hf = std::make_unique<HfReader>(sc.hf, world_, env_seed, seed_);

  // Readers look back at most one round (+ latency) into the past.
  PoseHistory history(60.0);
  history.push(t0, sc.start);
  auto truthAt = [&](double t) { return history.at(t); };

  SimulationSummary sum;
  sum.start = t0;
  EventQueue queue;
  double next_tf = t0;

  std::vector<int> antenna_order;
  for (std::size_t i = 0; i < sc.uhf_antennas.size(); ++i) antenna_order.push_back(static_cast<int>(i));
  const double max_round =
      sc.has_uhf ? sc.uhf_antennas.size() * (sc.uhf.dwell_time_s + sc.uhf.timing_jitter_s + sc.uhf.antenna_switch_s) +
                       sc.uhf.round_overhead_s
                 : 0.0;
  double next_round = t0;
  double next_poll = t0;
  const double horizon = max_round + (sc.has_hf ? sc.hf.latency_s + sc.hf.latency_jitter_s + 0.002 : 0.0) + 2.0 * dt;
  double finished_since = -1.0;

  // Hands one robot step to the sink (through the queue) and records the true pose.
  auto emit = [&](const RobotStep& st, double t) {
    const OdometrySample o = st.odometry;
    queue.push(t, [&sink, o] { sink.odometry(o); });
    if (st.amcl_updated) {
      ++sum.amcl_updates;
      const AmclSample a = st.amcl;
      queue.push(t, [&sink, a] { sink.amcl(a); });
    }
    if (st.has_map_to_odom && t >= next_tf - 1e-9) {
      MapToOdomSample m{t, st.map_to_odom};
      queue.push(t, [&sink, m] { sink.mapToOdom(m); });
      next_tf += 1.0 / sc.amcl.tf_rate;
    }
    sum.final_truth = o.truth;
    sum.final_odom = o.odom;
  };
  emit(robot.start(t0), t0);

  for (long k = 1;; ++k) {
    const double t = t0 + k * dt;
    const RobotStep st = robot.step(t, dt);
    sum.distance += st.distance;
    history.push(t, st.odometry.truth);
    ++sum.odometry_samples;
    emit(st, t);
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
        const SimFloorRead r = hf->poll(next_poll, truthAt(next_poll).isometry() * sc.hf_antenna.pose,
                                        truthAt(next_poll - sc.hf.read_time_s).isometry() * sc.hf_antenna.pose);
        ++sum.floor_polls;
        sum.floor_detections += r.detected ? 1 : 0;
        queue.push(r.stamp, [&sink, r] { sink.floorRead(r); });
        if (r.duplicate) {
          SimFloorRead copy = r;
          copy.stamp += 0.001;
          queue.push(copy.stamp, [&sink, copy] { sink.floorRead(copy); });
        }
        next_poll += sc.hf.poll_period_s;
      }
    }
    queue.releaseUntil(t - horizon);

    const bool enough_rounds = sc.min_inventories > 0 && sum.inventories >= sc.min_inventories;
    if (sc.min_inventories == 0 && robot.pathFinished() && finished_since < 0.0) finished_since = t;
    const bool path_done = finished_since >= 0.0 && t - finished_since >= 1.0;
    if (enough_rounds || path_done || t - t0 >= sc.max_duration) {
      sum.end = t;
      break;
    }
  }
  queue.releaseAll();
  return sum;
}

}  // namespace rfid_sim_reader
