// The bead chain's cost: ns per bead-step of the chain Model alone (springs, pressure, bending, the
// leakage check), and the wall time and steps to relax the free 4 x 20 beam in a bead chain against the
// APM's elastic skin (data/scenes/bead_chain/apm_beam_4x20.toml and its chain counterparts of
// data/bead_chain_apm.toml). The EI each skin gives is in `make verify`'s report (bead_chain_bending).
#include <benchmark/benchmark.h>

#include "dem/models/bead_chain_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"
#include "dem/scene_spec.hpp"

namespace {

void BM_BeadChainForces(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const bool bending = state.range(1) != 0;
  // n touching beads of r_b = 1 mm on a circle around one disk.
  const double a = static_cast<double>(n) / 3.14159265358979323846;
  vac::dem::SceneSpec scene;
  scene.particles = {{{0, 0}, a - 1}};
  vac::dem::BeadChainSpec spec;
  spec.bead_radius_mm = 1;
  spec.axial_stiffness_N_per_mm = 500;
  spec.bending_stiffness_N_mm2_per_mm = bending ? 10.0 : 0.0;
  for (std::size_t k = 0; k < n; ++k)
    spec.explicit_beads.push_back(
        a * vac::unit_at_angle(2 * 3.14159265358979323846 * static_cast<double>(k) / static_cast<double>(n)));
  auto chain = spec.create(scene);
  vac::dem::World w;
  w.particles.add({0, 0}, a - 1, 1e-9);
  chain->add_bodies(w);
  const vac::dem::RunControls controls;
  for (auto _ : state) {
    chain->add_forces(w);
    chain->check_health(w, controls);
  }
  state.counters["ns_per_bead_step"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BeadChainForces)->ArgsProduct({{1000, 10000, 100000}, {0, 1}})->UseRealTime();

// Relax the free beam under vacuum (FIRE to 1e-9): range(0) = 0 the APM's elastic skin, else a bead
// chain of r_b = R_p / range(0).
void BM_BeamRelax(benchmark::State& state) {
  vac::dem::SceneSpec scene = vac::dem::read_scene(VACUUMATICS_DATA_DIR "/scenes/bead_chain/apm_beam_4x20.toml");
  if (state.range(0) > 0) {
    auto apm = std::dynamic_pointer_cast<const vac::dem::PressureModelSpec>(scene.models[1]);
    auto chain = std::make_shared<vac::dem::BeadChainSpec>();
    chain->bead_radius_mm = 50.0 / static_cast<double>(state.range(0));
    chain->axial_stiffness_N_per_mm = apm->skin.axial_stiffness_N_per_mm;
    chain->rest_length_fraction = *apm->skin.rest_length_fraction;
    chain->skin_radius_mm = apm->skin.skin_radius_mm;
    chain->mass = vac::dem::BeadMass::quasi_static;
    scene.models[1] = chain;
  }
  scene.run.threads = 1;
  double steps = 0, bodies = 0;
  for (auto _ : state) {
    auto engine = vac::dem::make_engine(scene);
    const vac::dem::RunReport r = engine->run();
    steps = static_cast<double>(r.steps);
    bodies = static_cast<double>(engine->snapshot().size());
  }
  state.counters["steps"] = steps;
  state.counters["bodies"] = bodies;
  state.counters["ns_per_body_step"] = benchmark::Counter(
      steps * bodies * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BeamRelax)->Arg(0)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
