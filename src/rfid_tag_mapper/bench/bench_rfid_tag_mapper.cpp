// Speed and size of the tag filter. The numbers go to doc/RESULTS.md; nothing here asserts a time.
//   BM_Update3D/48000   one 3D measurement update (combined model, 20480-cell grid), paper: 52 ms
//   BM_Update2D/1000    one 2D measurement update, paper: ~1 ms
//   BM_Kld3D/13000      first KLD-sampling of a fresh 13000-particle tag after one update
//   BM_Memory2D         2000 tags x 1000 particles (2D): particle memory, paper: 45.7 MB
//   BM_Round3D/48000    one whole inventory round through TagMapper::processRound + flush: 2 reads of the
//                       tag by antenna "a" (RSS lookups: a table per RSS value), grouping by tag and antenna,
//                       the decorrelation weights, the moved and collapse checks, antenna "b"'s non-detection
//                       (negative information); the counter detections_per_s and the time / 2 give the cost
//                       per detection (the miss included)
//   BM_Round2D/1000     the same for a 2D tag with 1000 particles
//   BM_PhaseRound3D/48000  BM_Round3D's round with observation rss+phase: also each read's phase pair (pairing,
//                       kappa, the wrapped von Mises over every particle), the effective sample size and,
//                       when below half, the regularised resampling; time / 2 = per detection, full path
//   BM_PhasePair3D/48000   one phase pair applied to 48000 3D particles, nothing else
//   BM_PlainPass3D/N, BM_PlainPass2D/N  one plain pass over the same particle arrays (read every particle,
//                       sum the weights): the memory-bound floor the update costs are compared with
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <memory>
#include <random>

#include "rfid_tag_mapper/TagFilter.h"
#include "rfid_tag_mapper/TagMapper.h"

using namespace rfid_tag_mapper;

namespace {

// A model shaped like a learned one: p(d) and mean RSS fall with distance and off-boresight angle.
std::shared_ptr<rfid_sensor_model::AntennaModel> syntheticModel(bool three_d) {
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(-2.0, -4.0, three_d ? -2.0 : 0.0);
  grid.cell_size = Eigen::Vector3d(0.25, 0.25, three_d ? 0.25 : 1.0);
  grid.cells = Eigen::Vector3i(40, 32, three_d ? 16 : 1);
  const int n = grid.cells.prod();
  std::vector<float> p(n), mean(n), sd(n, 3.0f);
  for (int c = 0; c < n; ++c) {
    const int ix = c % 40, iy = (c / 40) % 32, iz = c / (40 * 32);
    const Eigen::Vector3d q = grid.min_corner + Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5).cwiseProduct(grid.cell_size);
    const double r = three_d ? q.norm() : q.head<2>().norm();
    const double cosang = q.x() / std::max(r, 1e-3);
    p[c] = static_cast<float>(std::clamp(0.9 * std::exp(-r / 2.5) * std::max(cosang, 0.0), 0.0, 1.0));
    mean[c] = static_cast<float>(-40.0 - 20.0 * std::log10(std::max(r, 0.2)) - 10.0 * (1.0 - cosang));
  }
  return std::make_shared<rfid_sensor_model::AntennaModel>(
      three_d ? rfid_sensor_model::ModelDims::k3D : rfid_sensor_model::ModelDims::k2D,
      rfid_sensor_model::ModelType::kCombined, grid, p, mean, sd);
}

Eigen::Isometry3d antennaPose() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.3, -0.2, 0.9);
  t.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// Updates as in a real run: the antenna moves along a path and the RSS changes from read to read, so every
// update touches other cells of another of 46 likelihood tables (a fixed pose would keep them in L1).
void runUpdate(benchmark::State& state, bool three_d) {
  CellLikelihoodTable table(syntheticModel(three_d));
  TagFilterParams p;
  p.compact_enabled = false;  // particles throughout, as these benchmarks were measured
  p.dims = three_d ? FilterDims::k3D : FilterDims::k2D;
  p.particles = static_cast<int>(state.range(0));
  TagFilter f(p, 1);
  f.initializeUniform(Eigen::Vector3d(0.0, 0.0, 0.9), table.model().maxRange());
  std::vector<Eigen::Isometry3d> poses(97);
  std::vector<std::shared_ptr<const CellLikelihoodTable::Table>> tables;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = antennaPose();
    poses[i].translation().x() += -3.0 + 0.0625 * i;
    poses[i].linear() = Eigen::AngleAxisd(0.4 + 0.02 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  for (int rss = -80; rss <= -35; ++rss) tables.push_back(table.detection(rss));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        f.applyLogLikelihood(table.model(), poses[k % poses.size()], tables[k % tables.size()]->data()));
    ++k;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["bytes_per_particle"] = static_cast<double>(f.memoryBytes() - sizeof(TagFilter)) / f.size();
}

void BM_Update3D(benchmark::State& state) { runUpdate(state, true); }
void BM_Update2D(benchmark::State& state) { runUpdate(state, false); }

void BM_Kld3D(benchmark::State& state) {
  CellLikelihoodTable table(syntheticModel(true));
  TagFilterParams p;
  p.compact_enabled = false;  // particles throughout, as these benchmarks were measured
  p.particles = static_cast<int>(state.range(0));
  KldSampler kld(KldParams{});
  TagFilter f(p, 1);
  const Eigen::Isometry3d pose = antennaPose();
  long long kept = 0;
  for (auto _ : state) {
    state.PauseTiming();
    f.initializeUniform(Eigen::Vector3d(0.0, 0.0, 0.9), table.model().maxRange());
    f.applyLogLikelihood(table.model(), pose, table.detection(-62.0)->data());
    state.ResumeTiming();
    kept += f.reduce(kld).indices.size();
  }
  state.counters["kept"] = static_cast<double>(kept) / state.iterations();
}

void BM_Memory2D(benchmark::State& state) {
  const int tags = 2000, particles = 1000;
  for (auto _ : state) {
    std::vector<std::unique_ptr<TagFilter>> filters;
    filters.reserve(tags);
    TagFilterParams p;
    p.compact_enabled = false;
    p.dims = FilterDims::k2D;
    p.particles = particles;
    const auto shared = std::make_shared<const TagFilterParams>(p);  // as TagMapper shares them
    std::size_t bytes = 0;
    for (int i = 0; i < tags; ++i) {
      filters.push_back(std::make_unique<TagFilter>(shared, i));
      filters.back()->initializeUniform(Eigen::Vector3d(i * 0.1, 0.0, 1.0), 6.0);
      bytes += filters.back()->memoryBytes();
    }
    state.counters["particle_MB"] = bytes / 1e6;
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = usage.ru_maxrss / 1e3;
    benchmark::DoNotOptimize(filters.data());
  }
}

// A mapper with one tag of N particles (KLD and compact Gaussians off, so that the cloud keeps N) fed
// rounds along the same 97-pose path; each round: 2 detections by "a" with RSS from 46 values, a miss by "b".
void runRound(benchmark::State& state, bool three_d, ObservationModel observation = ObservationModel::kRss) {
  TagMapperParams p;
  p.filter.compact_enabled = false;
  p.observation = observation;
  p.filter.dims = three_d ? FilterDims::k3D : FilterDims::k2D;
  p.filter.particles = static_cast<int>(state.range(0));
  p.filter.init_range = 4.0;
  p.kld.enabled = false;
  p.batch_rounds = 1;
  TagMapper mapper(p);
  mapper.setModel(syntheticModel(three_d));
  std::vector<Eigen::Isometry3d> path(97);
  for (std::size_t i = 0; i < path.size(); ++i) {
    path[i] = antennaPose();
    path[i].translation().x() += -3.0 + 0.0625 * i;
    path[i].linear() = Eigen::AngleAxisd(0.4 + 0.02 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  std::size_t k = 0;
  const TagMapper::PoseLookup poses = [&](const std::string& frame, double) -> std::optional<Eigen::Isometry3d> {
    Eigen::Isometry3d t = path[k % path.size()];
    if (frame == "b") t.linear() = t.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  };
  rfid_sensor_model::InventoryRound round;
  round.antennas = {"a", "b"};
  round.reads.resize(2);
  for (auto& r : round.reads) {
    r.epc = "E200000000000001";
    r.antenna = "a";
    r.frequency = 866.9e6;  // one channel: every read pairs with the read 1.2 s (12 rounds) back
  }
  for (auto _ : state) {
    round.stamp = 1.0 + 0.1 * k;
    round.reads[0].rssi = -80.0 + static_cast<double>((7 * k) % 46);
    round.reads[1].rssi = -80.0 + static_cast<double>((7 * k + 3) % 46);
    round.reads[0].phase = std::fmod(0.7 * k, 2.0 * M_PI);
    round.reads[1].phase = std::fmod(0.7 * k + 0.1, 2.0 * M_PI);
    mapper.processRound(round, poses);
    ++k;
  }
  state.SetItemsProcessed(state.iterations() * 2);  // detections
  state.counters["detections_per_s"] = benchmark::Counter(2.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["particles"] = mapper.filter("E200000000000001")->size();
  state.counters["reinitialisations"] = static_cast<double>(mapper.stats().reinitializations);
  state.counters["phase_pairs_per_round"] = static_cast<double>(mapper.stats().phase_pairs) / state.iterations();
  state.counters["resamplings_per_round"] = static_cast<double>(mapper.stats().resamplings) / state.iterations();
}

// The whole round as BM_Round3D with observation rss+phase: the same 2 detections (RSS tables) and the miss,
// plus each read's phase pair (pairing in PhaseTrack, kappa, the wrapped von Mises over every particle), the
// effective sample size (an exp per particle) and, when it is below half, the regularised resampling.
void BM_PhaseRound3D(benchmark::State& state) { runRound(state, true, ObservationModel::kRssPhase); }

// One phase pair applied to N 3D particles (TagFilter::applyPhasePair: kappa, the 1024-bin table of the
// mixture, two distances, a floor and a table load per particle), nothing else.
void BM_PhasePair3D(benchmark::State& state) {
  TagFilterParams p;
  p.particles = static_cast<int>(state.range(0));
  TagFilter f(p, 1);
  f.initializeUniform(Eigen::Vector3d(0.0, 0.0, 0.9), 4.0);
  PhasePairInput pair;
  pair.wavenumber = 4.0 * M_PI * 866.9e6 / kSpeedOfLight;
  std::size_t k = 0;
  for (auto _ : state) {
    pair.antenna_new = Eigen::Vector3d(0.01 * (k % 100), 0.0, 0.9);
    pair.antenna_old = pair.antenna_new - Eigen::Vector3d(0.2, 0.0, 0.0);
    pair.dphi = 0.37 * k;
    benchmark::DoNotOptimize(f.applyPhasePair(pair, 2.0));
    ++k;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_Round3D(benchmark::State& state) { runRound(state, true); }
void BM_Round2D(benchmark::State& state) { runRound(state, false); }

void runPlainPass(benchmark::State& state, bool three_d) {
  TagFilterParams p;
  p.compact_enabled = false;  // particles throughout, as these benchmarks were measured
  p.dims = three_d ? FilterDims::k3D : FilterDims::k2D;
  p.particles = static_cast<int>(state.range(0));
  TagFilter f(p, 1);
  f.initializeUniform(Eigen::Vector3d(0.0, 0.0, 0.9), 4.0);
  for (auto _ : state) benchmark::DoNotOptimize(f.plainPass());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_PlainPass3D(benchmark::State& state) { runPlainPass(state, true); }
void BM_PlainPass2D(benchmark::State& state) { runPlainPass(state, false); }

}  // namespace

BENCHMARK(BM_Round3D)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhaseRound3D)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhasePair3D)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Round2D)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlainPass3D)->Arg(13000)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlainPass2D)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Update3D)->Arg(13000)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Update2D)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kld3D)->Arg(13000)->Arg(48000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Memory2D)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
