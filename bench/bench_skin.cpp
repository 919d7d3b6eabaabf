// The skin of random dense packings: N = 1e3 .. 1e6 disks at R_s / R_p = 0.1, 1, 10, 1000.
// Reports ns per particle (the whole compute_skin: validation, connectivity, walk, forces).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <vector>

#include "analytic/packing_generators.hpp"
#include "skin/compute.hpp"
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

// A DEM's carried update alone, without the DEM between updates (so the particles stay in the cache,
// unlike bench_dem's BeamSkinShare): the 1e4-disk beam (20 x 500, R_p = 50 mm, R_s = 40 mm, 0.1 MPa) read
// in place, every disk moved by +-1e-6 mm in turn, so every update carries the walk over. range(0): 1 the
// length as well (SkinLength::with_prestress), 0 the prestress alone (on_demand, as the DEM asks).
static void BM_CarriedSkinUpdate(benchmark::State& state) {
  const bool with_length = state.range(0) == 1;
  std::vector<vac::Vec2> centre;
  std::vector<double> radius;
  for (const vac::Disk& d : vac::beam_packing(20, 500, 50)) centre.push_back(d.centre), radius.push_back(d.radius);
  const vac::DiskView view{centre.data(), radius.data(), 0.0, nullptr, centre.size()};
  vac::CarriedSkin carried;
  const vac::SkinLength length = with_length ? vac::SkinLength::with_prestress : vac::SkinLength::on_demand;
  vac::compute_skin_prestress(view, 40, 0.1, carried, length);  // the fresh walk
  double step = 1e-6;
  for (auto _ : state) {
    for (vac::Vec2& c : centre) c.x += step;
    step = -step;
    benchmark::DoNotOptimize(vac::compute_skin_prestress(view, 40, 0.1, carried, length).edge_particles.data());
  }
  state.counters["fresh_walks"] = static_cast<double>(carried.fresh_walks());
}
BENCHMARK(BM_CarriedSkinUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
