// The skin of random dense packings: N = 1e3 .. 1e6 disks at R_s / R_p = 0.1, 1, 10, 1000.
// Reports ns per particle (the whole compute_skin: validation, connectivity, walk, forces).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "analytic/skin.hpp"
#include "tests/support/random_packing.hpp"

static const vac::Packing& packing(std::size_t n) {
  static std::map<std::size_t, vac::Packing> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, vac::test::jittered_lattice(n, 1.0, 0.02, 0.02, 42)).first;
  return it->second;
}

static void BM_Skin(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double ratio = static_cast<double>(state.range(1)) / 10.0;
  const vac::Packing& disks = packing(n);
  std::size_t edges = 0;
  for (auto _ : state) {
    const vac::Skin skin = vac::compute_skin(disks, ratio, 0.1);
    edges = skin.edge_particles.size();
    benchmark::DoNotOptimize(skin.perimeter);
  }
  state.counters["edge_particles"] = static_cast<double>(edges);
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// range(1) is 10 R_s / R_p.
BENCHMARK(BM_Skin)->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 10, 100, 10000}})->Unit(benchmark::kMillisecond);

// The connectivity corner: a sparse square lattice (spacing 5 r: disconnected at an inflation of r_max,
// where the cheap check looks first) at R_s = 1e3 r_max, where the pair search over cells of side
// 2 (r_max + R_s) held every disk in one cell, O(N^2); and where the walk's candidate filter, run at
// r_max, kept every disk. Now cells of side R_s / sqrt 2, and the filter at the closing inflation.
static void BM_SkinSparseAtALargeRadius(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  vac::Packing disks;
  for (std::size_t k = 0; k < n; ++k)
    disks.push_back({{5.0 * static_cast<double>(k % side), 5.0 * static_cast<double>(k / side)}, 1.0});
  for (auto _ : state) benchmark::DoNotOptimize(vac::trace_skin(disks, 1000.0).particle.size());
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SkinSparseAtALargeRadius)->Arg(10000)->Arg(30000)->Arg(100000)->Unit(benchmark::kMillisecond);
