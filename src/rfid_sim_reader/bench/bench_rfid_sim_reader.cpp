// Speed of the simulator's hot paths: one UHF inventory round in a small and in a 12,000-tag world,
// and a whole offline Liu run (what generate_dataset does, minus bag writing).
#include "rfid_sim_reader/DataPaths.h"
#include "rfid_sim_reader/Simulation.h"
#include "rfid_sim_reader/UhfReader.h"

#include <benchmark/benchmark.h>

using namespace rfid_sim_reader;

namespace {
void roundIn(benchmark::State& state, const char* world_name, const char* scenario_name, Pose2 pose) {
  const World world = loadWorld(resolveWorld(world_name));
  const Scenario sc = loadScenario(resolveScenario(scenario_name));
  UhfReader reader(sc.uhf, world, 1, 1);
  std::vector<int> order;
  for (std::size_t i = 0; i < sc.uhf_antennas.size(); ++i) order.push_back(static_cast<int>(i));
  double t = 0.0;
  long reads = 0;
  for (auto _ : state) {
    const SimInventory inv = reader.inventoryRound(t, order, [&](int a, double) {
      return pose.isometry() * sc.uhf_antennas[static_cast<std::size_t>(a)].pose;
    });
    reads += static_cast<long>(inv.reads.size());
    t = inv.stamp;
  }
  state.counters["reads_per_round"] = benchmark::Counter(static_cast<double>(reads) / state.iterations());
}

void BM_UhfRoundLiuLab(benchmark::State& s) { roundIn(s, "liu_lab", "liu_b110", {5.0, 1.6, 0.0}); }
void BM_UhfRoundWarehouse(benchmark::State& s) { roundIn(s, "warehouse", "warehouse_inventory", {17.0, 4.75, 0.0}); }

void BM_OfflineLiuRun(benchmark::State& state) {
  const World world = loadWorld(resolveWorld("liu_lab"));
  Scenario sc = loadScenario(resolveScenario("liu_b110"));
  SimulationSink sink;
  for (auto _ : state) benchmark::DoNotOptimize(Simulation(world, sc, 1).run(sink).reads);
}
}  // namespace

BENCHMARK(BM_UhfRoundLiuLab)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UhfRoundWarehouse)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OfflineLiuRun)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
