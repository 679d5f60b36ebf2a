// Speed of one estimator step on realistic input: 100 Hz odometry at 0.3 m/s on a 250 mm grid, a poll every
// third step (30 ms, the simulated KTS reader), a tag in about half of the polls (πR² / pitch² ≈ 0.5).
#include <benchmark/benchmark.h>

#include <vector>

#include "rfid_floor_localizer/FloorMap.h"
#include "rfid_floor_localizer/Mcpf.h"
#include "rfid_floor_localizer/Qefir.h"
#include "rfid_floor_localizer/Qekf.h"

using namespace rfid_floor_localizer;
using rfid_sensor_model::DetectionArea;

namespace {

FloorMap navifloor() {
  FloorGridDefinition g;
  g.origin = Eigen::Vector2d(0.125, 0.125);
  g.rows = 25;
  g.columns = 40;
  g.uid_prefix = "E0040150000";
  g.uid_first = 1;
  g.uid_digits = 5;
  return FloorMap::fromGrid(g);
}

// A diagonal drive across the floor, 5° to the grid, with the reader's observations of the true pose.
std::vector<FloorStep> driveSteps(const FloorMap& map, int n) {
  std::vector<FloorStep> steps;
  PoseVector truth(0.5, 0.5, 5.0 * M_PI / 180.0);
  for (int k = 0; k < n; ++k) {
    FloorStep s;
    s.u << 0.003, 0.0, 0.0, 0.0;
    s.dt = 0.01;
    truth = MecanumMotionModel::apply(truth, s.u);
    if (truth.x() > 9.5) truth = PoseVector(0.5, truth.y() + 0.3 > 5.5 ? 0.5 : truth.y() + 0.3, truth.z());
    if (k % 3 == 0) {
      s.observation = ReaderObservation::kNoTag;
      map.forEachTagNear(truth.head<2>(), 0.1, [&](const FloorTag& t) {
        if ((t.position - truth.head<2>()).norm() <= 0.1) {
          s.observation = ReaderObservation::kTag;
          s.tag_position = t.position;
        }
      });
    }
    steps.push_back(s);
  }
  return steps;
}

const FloorMap& floorMap() {
  static const FloorMap map = navifloor();
  return map;
}

const std::vector<FloorStep>& steps() {
  static const std::vector<FloorStep> s = driveSteps(floorMap(), 20000);
  return s;
}

const Eigen::Matrix3d kInitialCovariance = Eigen::Vector3d(0.0025, 0.0025, 0.005).asDiagonal();

void BM_QekfStep(benchmark::State& state) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1));
  Qekf f(motion, meas);
  f.initialize(PoseVector(0.5, 0.5, 0.08), kInitialCovariance);
  std::size_t i = 0;
  for (auto _ : state) {
    f.step(steps()[i]);
    i = (i + 1) % steps().size();
    benchmark::DoNotOptimize(f.pose());
  }
}
BENCHMARK(BM_QekfStep);

void BM_QefirStep(benchmark::State& state) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1));
  QefirParams params;
  params.horizon = static_cast<int>(state.range(0));
  Qefir f(motion, meas, params);
  f.initialize(PoseVector(0.5, 0.5, 0.08), kInitialCovariance);
  std::size_t i = 0;
  for (; i < static_cast<std::size_t>(params.horizon); ++i) f.step(steps()[i]);  // past the bootstrap
  for (auto _ : state) {
    f.step(steps()[i]);
    i = (i + 1) % steps().size();
    benchmark::DoNotOptimize(f.pose());
  }
}
BENCHMARK(BM_QefirStep)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800);

// One odometry step of the MCPF, averaged over the realistic mix of not polled / no tag / tag steps.
void BM_McpfStep(benchmark::State& state) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1));
  McpfParams params;
  params.particles = static_cast<int>(state.range(0));
  Mcpf f(motion, meas, floorMap(), params);
  f.initialize(PoseVector(0.5, 0.5, 0.08), kInitialCovariance);
  std::size_t i = 0;
  for (auto _ : state) {
    f.step(steps()[i]);
    i = (i + 1) % steps().size();
    benchmark::DoNotOptimize(f.weights().data());
  }
  state.counters["odometry_Hz_on_one_core"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_McpfStep)->Arg(100)->Arg(1000)->Arg(10000);

// The same, one kind of step at a time.
void BM_McpfStepKind(benchmark::State& state) {
  const MecanumMotionModel motion;
  const FloorMeasurementModel meas(DetectionArea::circle(0.1));
  Mcpf f(motion, meas, floorMap(), McpfParams{});
  f.initialize(PoseVector(1.125, 1.125, 0.08), kInitialCovariance);
  FloorStep s;
  s.u << 0.0, 0.0, 0.0, 0.0;
  s.dt = 0.01;
  s.observation = static_cast<ReaderObservation>(state.range(0));
  s.tag_position = Eigen::Vector2d(1.125, 1.125);
  for (auto _ : state) {
    f.step(s);
    benchmark::DoNotOptimize(f.weights().data());
  }
  state.SetLabel(state.range(0) == 0 ? "not polled" : state.range(0) == 1 ? "no tag" : "tag");
}
BENCHMARK(BM_McpfStepKind)->Arg(0)->Arg(1)->Arg(2);

void BM_FloorMapFind(benchmark::State& state) {
  const FloorMap& map = floorMap();
  std::vector<std::string> uids;
  for (const auto& t : map.tags()) uids.push_back(t.uid);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.find(uids[i]));
    i = (i + 7) % uids.size();
  }
}
BENCHMARK(BM_FloorMapFind);

}  // namespace

BENCHMARK_MAIN();
