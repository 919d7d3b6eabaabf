// One edge-particle evaluation (eqs. 1-7 with validation), general and regular form, in ns.
#include <benchmark/benchmark.h>

#include "analytic/edge_particle.hpp"

static void BM_GeneralEdgeParticle(benchmark::State& state) {
  vac::EdgeParticleGeometry g{50, 45, 55, 95, 105, 170, 50, 60};
  for (auto _ : state) {
    benchmark::DoNotOptimize(g);
    benchmark::DoNotOptimize(vac::evaluate_edge_particle(g, 0.1));
  }
}
BENCHMARK(BM_GeneralEdgeParticle);

static void BM_RegularEdgeParticle(benchmark::State& state) {
  double rs = 50;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rs);
    benchmark::DoNotOptimize(vac::evaluate_regular_edge_particle(50, 1.0471975511965976, rs, 0.1));
  }
}
BENCHMARK(BM_RegularEdgeParticle);
