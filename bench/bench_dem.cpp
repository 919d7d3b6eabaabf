// DEM cost: ns per particle-step for dense packings (Hertz with friction, i.e. tangential history),
// on one and two threads; and the steps and wall time to relax the triangle and a beam to a residual
// of 1e-6 with damped dynamics and with FIRE.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <chrono>
#include <cmath>
#include <random>

#include "analytic/packing_generators.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/contact_model_3d.hpp"
#include "dem/models/damping_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/simulation.hpp"
#include "tests/support/random_packing.hpp"

namespace {

vac::dem::World dense_world(std::size_t n) {
  // A jittered lattice pressed together: spacing 2 r (1 - 0.5 %), so every disk has ~6 contacts.
  vac::dem::World w;
  for (const vac::Disk& d : vac::test::jittered_lattice(n, 1.0, -0.005, 0.001, 7))
    w.particles.add(d.centre, d.radius, 1e-9);
  return w;
}

void BM_ContactStep(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  vac::dem::ContactLawParameters law;
  law.friction = 0.5;
  law.damping_ratio = vac::dem::damping_ratio_from_restitution(0.5);
  std::vector<std::unique_ptr<vac::dem::Model>> models;
  models.push_back(std::make_unique<vac::dem::ContactModel>(law));
  vac::dem::RunControls rc;
  rc.relaxation = vac::dem::Relaxation::none;
  rc.threads = static_cast<int>(state.range(1));
  rc.time_step_s = 1e-7;
  vac::dem::Simulation sim(dense_world(n), std::move(models), rc);
  for (auto _ : state) sim.step();
  state.counters["contacts"] = static_cast<double>(sim.world().contact_pairs().size());
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactStep)->ArgsProduct({{300, 1000, 3000, 10000, 100000}, {1, 2}})->UseRealTime();

// One search of the Verlet list (dem/contact_list.hpp) and its merge with the candidates before it, on
// the dense lattice shifted by 0.75 of the skin each time (so every search is due and every pair
// persists, as in most rebuilds of a packing that moves): ns per particle a rebuild.
void BM_ContactListRebuild(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  vac::dem::World w = dense_world(n);
  w.contacts.update(w.particles, threads);
  double r_min = INFINITY;
  for (double r : w.particles.radius) r_min = std::min(r_min, r);
  double shift = 0.75 * 0.2 * r_min;  // mm, 0.75 of the skin (dem/contact_list.hpp: skin = 0.2 r_min)
  for (auto _ : state) {
    for (vac::Vec2& x : w.particles.position) x.x += shift;
    shift = -shift;
    w.contacts.update(w.particles, threads);
  }
  state.counters["candidates_per_disk"] = static_cast<double>(w.contacts.candidate_count()) / static_cast<double>(n);
  state.counters["ns_per_particle_rebuild"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactListRebuild)->ArgsProduct({{10000, 100000}, {1, 2}})->UseRealTime();

// Heap bytes in use (glibc's mallinfo2: small blocks plus mmapped ones). Unlike the resident size,
// it does not count memory a previous benchmark freed and the allocator kept.
double heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

// Issue 16's workload, the one bench/dem_vs_lammps.py runs on both engines: a hexagonal lattice of
// spacing 1.99 mm, diameters uniform in [1.95, 2.05] mm (about 4.2 contacts a disk), Hertz with
// tangential history (E 3000 MPa, nu 0.35, depth 2 mm), friction 0.5, no dashpot, dt 1e-7 s. The
// memory per particle (the heap in use beside what it was before the world was built: the particles,
// the contact list and the Models' buffers) is reported beside the time. The third argument: 0 steps
// through Simulation::step() (every step whole), S > 0 through run() of S steps an iteration, as
// `vacuumatics simulate` does (its second half kicks ride in the next step's first pass).
void BM_SideBySideWorkload(benchmark::State& state) {
  const long run_steps = state.range(2);
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double before = heap_bytes();
  vac::dem::World w;
  {
    const std::size_t columns =
        static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n) * 2 / std::sqrt(3.0))));
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> diameter(1.95, 2.05);
    for (std::size_t k = 0; k < n; ++k) {
      const double row = static_cast<double>(k / columns), col = static_cast<double>(k % columns);
      const double x = 1.99 * (col + 0.5 * static_cast<double>((k / columns) % 2)), y = 1.99 * std::sqrt(3.0) / 2 * row;
      w.particles.add({x, y}, diameter(rng) / 2, 1000e-12);
    }
  }
  vac::dem::ContactLawParameters law;
  law.hertz.young_modulus_MPa = 3000;
  law.hertz.poisson_ratio = 0.35;
  law.hertz.depth_mm = 2;
  law.friction = 0.5;
  std::vector<std::unique_ptr<vac::dem::Model>> models;
  models.push_back(std::make_unique<vac::dem::ContactModel>(law));
  vac::dem::RunControls rc;
  rc.relaxation = vac::dem::Relaxation::none;
  rc.threads = static_cast<int>(state.range(1));
  rc.time_step_s = 1e-7;
  rc.max_steps = run_steps > 0 ? static_cast<std::uint64_t>(run_steps) : 1;
  vac::dem::Simulation sim(std::move(w), std::move(models), rc);
  for (int k = 0; k < 3; ++k) sim.step();
  const auto stats_before = sim.world().contacts.rebuild_stats();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (run_steps > 0)
      sim.run();
    else
      sim.step();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& stats = sim.world().contacts.rebuild_stats();
  state.counters["rebuilds"] = static_cast<double>(stats.rebuilds - stats_before.rebuilds);
  state.counters["rebuild_share"] = (stats.seconds - stats_before.seconds) / wall;
  state.counters["bytes_per_particle"] = (heap_bytes() - before) / static_cast<double>(n);
  const auto& list = sim.world().contacts;
  state.counters["candidates_per_disk"] = static_cast<double>(list.candidate_count()) / static_cast<double>(n);
  state.counters["cross_share"] =
      static_cast<double>(list.cross().size()) / static_cast<double>(list.candidate_count());
  state.counters["contacts_per_disk"] =
      2.0 * static_cast<double>(sim.world().contact_pairs().size()) / static_cast<double>(n);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(std::max(run_steps, 1L)) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SideBySideWorkload)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}, {0, 20}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The 3D counterpart (issue 33), the workload bench/dem_vs_lammps.py --dimension 3 runs on both engines:
// spheres on an FCC lattice of nearest-neighbour distance 1.99 mm, diameters uniform in [1.95, 2.05] mm
// (jammed, about 7.3 contacts a sphere), Hertz with Mindlin history (E 3000 MPa, nu 0.35), friction
// 0.5, no dashpot, dt 1e-7 s, through run() of 20 steps an iteration. Arguments: spheres, threads, and
// 1 for the pair loop's two-lane path (0: the scalar one, the same bits).
void BM_SideBySideWorkload3D(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double before = heap_bytes();
  vac::dem::World3D w;
  {
    const double a = 1.99 * std::sqrt(2.0);
    const auto cells = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n) / 4)));
    const double base[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> diameter(1.95, 2.05);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t cell = k / 4, site = k % 4;
      const double i = static_cast<double>(cell / (cells * cells)), j = static_cast<double>((cell / cells) % cells),
                   l = static_cast<double>(cell % cells);
      w.particles.add({a * (i + base[site][0]), a * (j + base[site][1]), a * (l + base[site][2])}, diameter(rng) / 2,
                      1000e-12);
    }
  }
  vac::dem::ContactLawParameters law;
  law.hertz.young_modulus_MPa = 3000;
  law.hertz.poisson_ratio = 0.35;
  law.friction = 0.5;
  std::vector<std::unique_ptr<vac::dem::Model3D>> models;
  auto contact = std::make_unique<vac::dem::ContactModel3D>(law, 0.0);
  contact->use_lanes(state.range(2) != 0);
  models.push_back(std::move(contact));
  vac::dem::RunControls rc;
  rc.relaxation = vac::dem::Relaxation::none;
  rc.threads = static_cast<int>(state.range(1));
  rc.time_step_s = 1e-7;
  rc.max_steps = 20;
  vac::dem::Simulation3D sim(std::move(w), std::move(models), rc);
  for (int k = 0; k < 3; ++k) sim.step();
  for (auto _ : state) sim.run();
  state.counters["bytes_per_particle"] = (heap_bytes() - before) / static_cast<double>(n);
  state.counters["cross_share"] = static_cast<double>(sim.world().contacts.cross().size()) /
                                  static_cast<double>(sim.world().contacts.candidate_count());
  state.counters["candidates_per_sphere"] =
      static_cast<double>(sim.world().contacts.candidate_count()) / static_cast<double>(n);
  state.counters["contacts_per_sphere"] =
      2.0 * static_cast<double>(sim.world().contact_pairs().size()) / static_cast<double>(n);
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(n) * 20 * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SideBySideWorkload3D)
    ->ArgsProduct({{100000, 1000000}, {1, 2}, {1, 0}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// A packing that moves: the dense lattice, pressed 0.5 % together, springs apart for 4000 steps at a
// time step of 1e-6 s (its free edges expand at the packing's sound speed), so the Verlet list is
// searched again many times. Reports the rebuilds and their share of the wall time (the goal: <= 15 %).
void BM_MovingPackingRebuilds(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  double share = 0, rebuilds = 0, ns = 0;
  for (auto _ : state) {
    vac::dem::ContactLawParameters law;
    law.friction = 0.5;
    std::vector<std::unique_ptr<vac::dem::Model>> models;
    models.push_back(std::make_unique<vac::dem::ContactModel>(law));
    vac::dem::RunControls rc;
    rc.relaxation = vac::dem::Relaxation::none;
    rc.threads = 1;
    rc.time_step_s = 1e-6;
    rc.max_steps = 4000;
    vac::dem::Simulation sim(dense_world(n), std::move(models), rc);
    const auto report = sim.run();
    const auto& stats = sim.world().contacts.rebuild_stats();
    share = stats.seconds / report.wall_seconds;
    rebuilds = static_cast<double>(stats.rebuilds);
    ns = report.wall_seconds / static_cast<double>(report.steps) / static_cast<double>(n) * 1e9;
  }
  state.counters["rebuilds"] = rebuilds;
  state.counters["rebuild_share"] = share;
  state.counters["ns_per_particle_step"] = ns;
}
BENCHMARK(BM_MovingPackingRebuilds)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

// The skin update inside the DEM: a 1e4-disk beam (20 x 500, R_p = 50 mm) under the APM (R_s 40 mm,
// fixed radius) recomputed every k steps (range(0)) for range(1) steps, Hertz with friction, Cundall damping. The share of
// the step the skin takes (the goal: <= 20 % at k = 1), two ways: the pressure Model's own update time
// over the run's wall time (one run, so the machine's drift cannot enter: `skin_share`), and the
// difference against the same run with the skin computed once (k = 1e9), over the step with it
// (`skin_share_by_difference`, which counts the prestress added every step too).
struct BeamRun {
  double step_seconds = 0, update_seconds = 0, fresh_update_seconds = 0;
  std::size_t fresh_walks = 0, carried_walks = 0;
};
BeamRun beam_run(int interval, int steps) {
  vac::dem::ContactLawParameters law;
  law.friction = 0.5;
  std::vector<std::unique_ptr<vac::dem::Model>> models;
  models.push_back(std::make_unique<vac::dem::ContactModel>(law));
  vac::dem::SkinSpec skin;
  skin.skin_radius_mm = 40;
  skin.update_interval = interval;
  auto pressure = std::make_unique<vac::dem::PressureModel>(skin, std::vector<std::size_t>{}, 0.0);
  const vac::dem::PressureModel& apm = *pressure;  // owned by the simulation below
  models.push_back(std::move(pressure));
  models.push_back(std::make_unique<vac::dem::DampingModel>(vac::dem::DampingKind::cundall, 0.7));
  vac::dem::RunControls rc;
  rc.relaxation = vac::dem::Relaxation::none;
  rc.threads = 1;
  rc.max_steps = static_cast<std::uint64_t>(steps);
  vac::dem::World w;
  for (const vac::Disk& d : vac::beam_packing(20, 500, 50)) w.particles.add(d.centre, d.radius, 1e-9);
  vac::dem::Simulation sim(std::move(w), std::move(models), rc);
  const double wall = sim.run().wall_seconds;
  const auto& stats = apm.update_stats();
  return {wall / steps, stats.seconds / steps, stats.fresh_seconds / steps, stats.fresh_walks, stats.carried_walks};
}

void BM_BeamSkinShare(benchmark::State& state) {
  const int interval = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  BeamRun with, without;
  for (auto _ : state) {
    with = beam_run(interval, steps);
    without = beam_run(1000000000, steps);
  }
  state.counters["step_ms"] = with.step_seconds * 1e3;
  state.counters["skin_ms_per_step"] = with.update_seconds * 1e3;
  state.counters["skin_share"] = with.update_seconds / with.step_seconds;
  state.counters["step_ms_skin_once"] = without.step_seconds * 1e3;
  state.counters["fresh_walks"] = static_cast<double>(with.fresh_walks);
  state.counters["carried_walks"] = static_cast<double>(with.carried_walks);
  state.counters["skin_share_by_difference"] = (with.step_seconds - without.step_seconds) / with.step_seconds;
  // The updates that walked afresh (the first, with its component search, among them), per step of the run.
  state.counters["fresh_walks_ms_per_step"] = with.fresh_update_seconds * 1e3;
}
// range(1): the steps of the run. 200 as before; 2000 for the update at k = 1 in a run of a relaxation's
// length, where the first update's fresh walk (its component search) is spread over more steps.
BENCHMARK(BM_BeamSkinShare)
    ->Args({1, 200})
    ->Args({1, 2000})
    ->Args({10, 200})
    ->Args({100, 200})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_Relax(benchmark::State& state) {
  const bool beam = state.range(0) == 1;
  const bool fire = state.range(1) == 1;
  const vac::Packing p = beam ? vac::beam_packing(4, 20, 50) : vac::triangle_packing(50);
  std::uint64_t steps = 0;
  for (auto _ : state) {
    vac::dem::ContactLawParameters law;
    std::vector<std::unique_ptr<vac::dem::Model>> models;
    models.push_back(std::make_unique<vac::dem::ContactModel>(law));
    vac::dem::SkinSpec skin;
    skin.skin_radius_mm = 40;
    models.push_back(std::make_unique<vac::dem::PressureModel>(skin, std::vector<std::size_t>{}, 0.0));
    if (!fire) models.push_back(std::make_unique<vac::dem::DampingModel>(vac::dem::DampingKind::cundall, 0.7));
    vac::dem::RunControls rc;
    rc.relaxation = fire ? vac::dem::Relaxation::fire : vac::dem::Relaxation::damped;
    rc.tolerance = 1e-6;
    rc.threads = 1;
    vac::dem::World w;
    for (const vac::Disk& d : p) w.particles.add(d.centre, d.radius, 1e-9);
    vac::dem::Simulation sim(std::move(w), std::move(models), rc);
    const auto report = sim.run();
    steps = report.steps;
    if (!report.converged) state.SkipWithError("did not relax");
  }
  state.counters["steps"] = static_cast<double>(steps);
}
// range(0): 0 triangle, 1 beam 4 x 20; range(1): 0 damped (Cundall 0.7), 1 FIRE.
BENCHMARK(BM_Relax)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
