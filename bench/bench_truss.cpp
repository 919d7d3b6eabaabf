// Contact forces of hex-packed beams: the whole pipeline (skin prestress, contact network, sparse
// LDL^T) for the rigid network, and the Hertz static state by Newton's method.
#include <benchmark/benchmark.h>

#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"

static void BM_RigidBeam(benchmark::State& state) {
  const vac::Packing p =
      vac::beam_packing(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)), 50);
  for (auto _ : state) {
    const auto contacts = vac::find_contacts(p);
    const auto s = vac::solve_linear_network(p, contacts, vac::skin_prestress_loads(p, 50, 0.1));
    benchmark::DoNotOptimize(s.max_residual);
  }
  state.counters["particles"] = static_cast<double>(p.size());
}
BENCHMARK(BM_RigidBeam)->Args({4, 20})->Args({20, 200})->Args({100, 1000})->Unit(benchmark::kMillisecond);

static void BM_HertzBeam(benchmark::State& state) {
  const vac::Packing p =
      vac::beam_packing(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)), 50);
  int iterations = 0;
  for (auto _ : state) {
    const auto h = vac::solve_hertz_network(p, vac::find_contacts(p), 50, 0.1, vac::HertzContactLaw{});
    iterations = h.iterations;
    benchmark::DoNotOptimize(h.network.max_residual);
  }
  state.counters["newton_steps"] = iterations;
}
BENCHMARK(BM_HertzBeam)->Args({4, 20})->Args({20, 200})->Unit(benchmark::kMillisecond);
