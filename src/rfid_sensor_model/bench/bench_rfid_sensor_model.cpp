// Speed of what the estimators call per particle (antenna model and fingerprint lookups, EQU) and of
// learning the fingerprint model from ~8000 fingerprints (Vorst & Zell: 8123 fingerprints, "a few seconds").
#include <benchmark/benchmark.h>

#include <random>

#include "rfid_sensor_model/AntennaModel.h"
#include "rfid_sensor_model/Fingerprint.h"
#include "rfid_sensor_model/FingerprintModel.h"
#include "rfid_sensor_model/FingerprintModelLearner.h"

using namespace rfid_sensor_model;

namespace {

AntennaModel syntheticAntennaModel() {
  AntennaGrid g;  // 40 x 32 x 16 cells of 0.25 m
  const int n = g.cells.prod();
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> p(n), mu(n), sd(n);
  for (int i = 0; i < n; ++i) {
    p[i] = u(rng);
    mu[i] = -80.0f + 40.0f * u(rng);
    sd[i] = 1.0f + 4.0f * u(rng);
  }
  return AntennaModel(ModelDims::k3D, ModelType::kCombined, g, p, mu, sd);
}

std::vector<Eigen::Vector3d> particles(int n) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-2.5, 8.5), y(-4.5, 4.5), z(-2.5, 2.5);
  std::vector<Eigen::Vector3d> v(n);
  for (auto& p : v) p = {x(rng), y(rng), z(rng)};
  return v;
}

// Fingerprints along a 28 m x 3 m corridor: tags every 0.25 m on both walls, four antennas, a tag within
// 3 m of the robot read with probability 0.5 by the antenna facing its wall: ~40 keys per fingerprint.
void corridorFingerprints(int n, std::vector<Fingerprint>& fs, std::vector<Eigen::Vector2d>& xs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 28.0), uy(0.5, 2.5);
  std::bernoulli_distribution read(0.5);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x(ux(rng), uy(rng));
    Fingerprint f;
    for (int t = 0; t < 224; ++t) {
      const Eigen::Vector2d tag((t / 2) * 0.25, (t % 2) * 3.0);
      if ((tag - x).norm() < 3.0 && read(rng)) f.keys.push_back(makeTagAntennaKey(t, (t % 2) * 2 + (i % 2)));
    }
    f.normalize();
    fs.push_back(std::move(f));
    xs.push_back(x);
  }
}

}  // namespace

static void BM_AntennaModelCombinedLikelihood(benchmark::State& state) {
  const AntennaModel m = syntheticAntennaModel();
  const auto ps = particles(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& p : ps) sum += m.detectionLikelihood(m.cellIndex(p), -61.0);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AntennaModelCombinedLikelihood)->Arg(1000)->Arg(48000);

static void BM_AntennaModelMissLikelihood(benchmark::State& state) {
  const AntennaModel m = syntheticAntennaModel();
  const auto ps = particles(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& p : ps) sum += m.missLikelihood(m.cellIndex(p));
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AntennaModelMissLikelihood)->Arg(48000);

static void BM_FingerprintLikelihood(benchmark::State& state) {
  std::vector<double> table(21 * 521);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = 1.0 / (1.0 + i % 97);
  const FingerprintModel m(20, 0.05, 521, table);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(0.0, 30.0);
  std::vector<double> ds(1000);
  for (auto& v : ds) v = d(rng);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < ds.size(); ++i) sum += m.likelihood(static_cast<int>(i % 25), ds[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_FingerprintLikelihood);

static void BM_Equ(benchmark::State& state) {
  std::vector<Fingerprint> fs;
  std::vector<Eigen::Vector2d> xs;
  corridorFingerprints(200, fs, xs);
  for (auto _ : state) {
    long long sum = 0;
    for (std::size_t i = 1; i < fs.size(); ++i) sum += equ(fs[i - 1], fs[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 199);
}
BENCHMARK(BM_Equ);

static void BM_FingerprintModelLearning(benchmark::State& state) {
  std::vector<Fingerprint> fs;
  std::vector<Eigen::Vector2d> xs;
  corridorFingerprints(static_cast<int>(state.range(0)), fs, xs);
  for (auto _ : state) {
    FingerprintModelLearner learner;
    for (std::size_t i = 0; i < fs.size(); ++i) learner.add(fs[i], xs[i]);
    benchmark::DoNotOptimize(learner.learn());
  }
  state.counters["pairs"] = static_cast<double>(fs.size()) * (fs.size() - 1) / 2.0;
}
BENCHMARK(BM_FingerprintModelLearning)->Arg(2000)->Arg(8000)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
