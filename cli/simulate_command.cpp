// `vacuumatics simulate SCENE.toml [--out DIR] [--restart FILE] [--threads N] [--max-steps N]`: one DEM
// run, or a bending test for a scene with a [bending] table.
// Exit 0 when the run relaxed (or ran its steps, with relaxation = "none"), 1 when it did not reach
// its tolerance, 2 on a bad scene or a run that blew up (NaN, runaway overlap, time step too large).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "output/output_directory.hpp"
#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/scene_reader.hpp"
#include "dem/simulation_error.hpp"
#include "output/run_output.hpp"
#include "protocols/bending_scene.hpp"

namespace vac::cli {
namespace {

struct SimulateOptions {
  std::string scene, out, restart, engine;
  int threads = -1;
  long long max_steps = -1;
};

int run_bending(const SimulateOptions& o) {
  protocols::BendingScene scene = protocols::read_bending_scene(o.scene);
  if (o.threads >= 0) scene.spec.relax.threads = o.threads;
  if (!o.engine.empty()) scene.spec.engine = o.engine;
  const std::string out_dir = o.out.empty() ? output::file_name_of(scene.name) + "-out" : o.out;
  output::OutputDirectory directory(out_dir);
  const bool terminal = ::isatty(STDERR_FILENO);
  const InterruptGuard interrupt;
  const protocols::BeamBendingResult result = protocols::run_beam_bending(
      scene.spec,
      [&](std::size_t level, const dem::RunProgress& p) {
        if (terminal && p.step % 200 == 0)
          std::fprintf(stderr, "\rlevel %zu/%zu  step %llu  residual %.3g   ", level, scene.spec.levels.size(),
                       static_cast<unsigned long long>(p.step), p.residual.max_relative);
      },
      [&] { return interrupt.requested(); });
  if (terminal) std::fprintf(stderr, "\r%70s\r", "");
  protocols::write_bending_outputs(directory, scene, result);
  if (result.interrupted) {
    std::fprintf(stderr, "vacuumatics: interrupted by %s after %zu of %zu levels; the levels done are in %s\n", interrupt.name(),
                 result.load.empty() ? 0 : result.load.size() - 1, scene.spec.levels.size(), out_dir.c_str());
    return interrupt.exit_code();
  }
  if (!std::isfinite(result.flexural_rigidity))
    throw InputError("bending.levels: no level's load reached what the relaxation resolves (" +
                     format_number(result.resolved_load) + " N/mm = 100 x run.tolerance x the mean contact force under "
                     "vacuum), so EI is not determined; raise the levels or lower run.tolerance (outputs are in " + out_dir + ")");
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
  if (protocols::is_bending_scene(o.scene)) return run_bending(o);
  dem::SceneSpec scene = dem::read_scene(o.scene);
  if (o.threads >= 0) scene.run.threads = o.threads;
  if (o.max_steps > 0) scene.run.max_steps = static_cast<std::uint64_t>(o.max_steps);
  const std::string out_dir = o.out.empty() ? output::file_name_of(scene.name) + "-out" : o.out;
  const std::unique_ptr<dem::Engine> engine = dem::make_engine(scene, o.engine);
  if (!o.restart.empty()) engine->read_restart(o.restart);
  output::OutputDirectory directory(out_dir);
  output::RunOutput output(directory, scene.output);
  const InterruptGuard interrupt;
  const bool terminal = ::isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  dem::RunObserver observer;
  observer.frame_interval = scene.output.frame_interval;
  observer.on_frame = [&](const dem::Snapshot& s) { output.write_frame(s); };
  observer.stop_requested = [&] { return interrupt.requested(); };
  if (terminal)
    observer.on_progress = [&](const dem::RunProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_print < std::chrono::milliseconds(200)) return;
      last_print = now;
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double done = static_cast<double>(p.step - p.first_step);
      const double rate = done / elapsed;
      const double eta = (static_cast<double>(p.max_steps) - done) / rate;
      std::fprintf(stderr, "\rstep %llu  residual max %.3g mean %.3g  %.0f steps/s  ETA <= %.0f s   ",
                   static_cast<unsigned long long>(p.step), p.residual.max_relative, p.residual.mean_relative, rate, eta);
    };
  dem::RunReport report;
  try {
    report = engine->run(observer);
  } catch (const dem::SimulationError& e) {
    if (terminal) std::fprintf(stderr, "\n");
    throw dem::SimulationError(std::string(e.what()) + " (files written before it are kept in " + out_dir + ")");
  }
  if (terminal) std::fprintf(stderr, "\r%80s\r", "");
  const dem::Snapshot final_state = engine->snapshot();
  output.finish(final_state, report, scene.name);
  engine->write_restart(directory.file("state.restart"));
  if (report.interrupted) {
    std::fprintf(stderr, "vacuumatics: interrupted by %s at step %llu; summary.json and state.restart are in %s: continue with "
                 "--restart %s\n", interrupt.name(), static_cast<unsigned long long>(final_state.step), out_dir.c_str(),
                 directory.file("state.restart").c_str());
    return interrupt.exit_code();
  }
  const auto skin_radius = final_state.scalar("atmospheric_pressure", "skin_radius_mm");
  const auto skin_length = final_state.scalar("atmospheric_pressure", "skin_length_mm");
  std::printf("%s: %llu steps (%s), residual max %.3g mean %.3g of the mean contact force %.6g N/mm, %.3f s wall, %zu "
              "particles, %zu contacts, skin R_s = %.6g mm, L = %.6g mm; outputs in %s\n",
              scene.name.c_str(), static_cast<unsigned long long>(final_state.step),
              report.converged ? "relaxed" : (scene.run.relaxation == dem::Relaxation::none ? "ran" : "NOT relaxed"),
              report.residual.max_relative, report.residual.mean_relative, report.residual.mean_contact_force,
              report.wall_seconds, final_state.size(), final_state.contacts.size(), skin_radius.value_or(0),
              skin_length.value_or(0), out_dir.c_str());
  if (!report.converged && scene.run.relaxation != dem::Relaxation::none) {
    std::fprintf(stderr, "vacuumatics: the run did not reach run.tolerance = %g in %llu steps\n", scene.run.tolerance,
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
  cmd->add_option("--threads", o->threads, "threads (0: automatic, one per 2000 particles up to the cores; overrides run.threads)")
      ->check(CLI::Range(0, static_cast<int>(dem::max_threads)));
  cmd->add_option("--max-steps", o->max_steps, "steps at most (overrides run.max_steps)")->check(CLI::Range(1LL, dem::max_run_steps));
  cmd->add_option("--engine", o->engine, "the engine: native (overrides run.engine)");
  cmd->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace vac::cli
