// `vacuumatics simulate SCENE.toml [--out DIR] [--restart FILE] [--threads N]`: one DEM run.
// Exit 0 when the run relaxed (or ran its steps, with relaxation = "none"), 1 when it did not reach
// its tolerance, 2 on a bad scene or a run that blew up (NaN, runaway overlap, time step too large).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "analytic/input_error.hpp"
#include "cli/commands.hpp"
#include "dem/beam_scene.hpp"
#include "dem/restart.hpp"
#include "dem/run_output.hpp"
#include "dem/scene.hpp"
#include "io/toml_reader.hpp"

namespace vac::cli {
namespace {

struct SimulateOptions {
  std::string scene, out, restart;
  int threads = -1;
  long long max_steps = -1;
};

int run_bending(const SimulateOptions& o) {
  dem::BeamScene scene;
  try {
    scene = dem::load_beam_scene(o.scene);
  } catch (const io::TomlError& e) {
    throw InputError(e.what());
  }
  if (o.threads >= 0) scene.spec.relax.threads = o.threads;
  const std::string out_dir = o.out.empty() ? scene.name + "-out" : o.out;
  const bool terminal = ::isatty(STDERR_FILENO);
  dem::BeamBendingResult result;
  try {
    result = dem::run_beam_bending(scene.spec, [&](std::size_t level, const dem::Simulation& sim) {
      if (terminal)
        std::fprintf(stderr, "\rlevel %zu/%zu  step %llu  residual %.3g   ", level, scene.spec.levels.size(),
                     static_cast<unsigned long long>(sim.world().step), sim.residual().max_relative);
    });
  } catch (const dem::SimulationError& e) {
    throw InputError(e.what());
  }
  if (terminal) std::fprintf(stderr, "\r%70s\r", "");
  dem::write_bending_outputs(out_dir, scene, result);
  std::printf("%s: %zu levels in %.3f s; span %.6g mm; EI = %.6g N mm^2/mm (Euler-Bernoulli, from the initial slope); "
              "linearity %.3g; first tensile-side opening %s; outputs in %s\n",
              scene.name.c_str(), result.load.size() - 1, result.seconds, result.span_mm, result.flexural_rigidity,
              result.linearity,
              result.first_opening_load ? ("at F = " + std::to_string(*result.first_opening_load) + " N/mm").c_str()
                                        : "not reached",
              out_dir.c_str());
  if (result.unstable_level)
    std::printf("%s: load level %zu found no equilibrium: the peak load lies below %.6g N/mm (use control = \"displacement\" "
                "to follow the curve past it)\n",
                scene.name.c_str(), result.unstable_level, scene.spec.levels[result.unstable_level - 1]);
  return 0;
}

int run_simulate(const SimulateOptions& o) {
  if (dem::is_bending_scene(o.scene)) return run_bending(o);
  dem::Scene scene;
  try {
    scene = dem::load_scene(o.scene);
  } catch (const io::TomlError& e) {
    throw InputError(e.what());
  }
  if (o.threads >= 0) scene.controls.threads = o.threads;
  if (o.max_steps > 0) scene.controls.max_steps = static_cast<std::uint64_t>(o.max_steps);
  const std::string out_dir = o.out.empty() ? scene.name + "-out" : o.out;
  dem::Simulation sim(std::move(scene.world), std::move(scene.models), scene.controls,
                      scene.has_contact_model ? &scene.contact_law : nullptr);
  if (!o.restart.empty()) dem::read_restart(o.restart, sim);
  dem::RunOutput output(out_dir, scene.output);
  const bool terminal = ::isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  const std::uint64_t first_step = sim.world().step;
  dem::RunReport report;
  try {
    report = sim.run([&](const dem::Simulation& s) {
      output.on_step(s);
      if (!terminal) return;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_print < std::chrono::milliseconds(200)) return;
      last_print = now;
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double done = static_cast<double>(s.world().step - first_step);
      const double rate = done / elapsed;
      const double eta = (static_cast<double>(s.controls().max_steps) - done) / rate;
      std::fprintf(stderr, "\rstep %llu  residual max %.3g mean %.3g  %.0f steps/s  ETA <= %.0f s   ",
                   static_cast<unsigned long long>(s.world().step), s.residual().max_relative, s.residual().mean_relative,
                   rate, eta);
    });
  } catch (const dem::SimulationError& e) {
    if (terminal) std::fprintf(stderr, "\n");
    throw InputError(std::string(e.what()) + " (files written before it are kept in " + out_dir + ")");
  }
  if (terminal) std::fprintf(stderr, "\r%80s\r", "");
  output.finish(sim, report, scene.name);
  const dem::World& w = sim.world();
  std::printf("%s: %llu steps (%s), residual max %.3g mean %.3g of the mean contact force %.6g N/mm, %.3f s wall, %zu "
              "particles, %zu contacts, skin R_s = %.6g mm, L = %.6g mm; outputs in %s\n",
              scene.name.c_str(), static_cast<unsigned long long>(w.step),
              report.converged ? "relaxed" : (scene.controls.relaxation == dem::Relaxation::none ? "ran" : "NOT relaxed"),
              report.residual.max_relative, report.residual.mean_relative, report.residual.mean_contact_force,
              report.wall_seconds, w.particles.size(), w.contacts.pairs().size(), w.skin_radius, w.skin_length,
              out_dir.c_str());
  if (!report.converged && scene.controls.relaxation != dem::Relaxation::none) {
    std::fprintf(stderr, "vacuumatics: the run did not reach run.tolerance = %g in %llu steps\n", scene.controls.tolerance,
                 static_cast<unsigned long long>(report.steps));
    return 1;
  }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a DEM scene (TOML, see docs/scenes.md)");
  cmd->add_option("scene", o->scene, "scene file")->required();
  cmd->add_option("--out", o->out, "output directory (default: <scene name>-out)");
  cmd->add_option("--restart", o->restart, "continue from a state.restart written by an earlier run of this scene");
  cmd->add_option("--threads", o->threads, "threads (0: all cores; overrides run.threads)");
  cmd->add_option("--max-steps", o->max_steps, "steps at most (overrides run.max_steps)");
  cmd->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace vac::cli
