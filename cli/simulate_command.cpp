// `vacuumatics simulate SCENE.toml [--out DIR] [--restart FILE] [--threads N] [--max-steps N]`: one DEM
// run, or a bending test for a scene with a [bending] table.
// Exit 0 when the run relaxed (or ran its steps, with relaxation = "none"), 1 when it did not reach
// its tolerance, 2 on a bad scene or a run that blew up (NaN, runaway overlap, time step too large).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "core/plausibility.hpp"
#include "dem/engine.hpp"
#include "dem/lammps/mpi_context.hpp"
#include "dem/scene_reader.hpp"
#include "dem/simulation_error.hpp"
#include "io/progress.hpp"
#include "io/text_wrap.hpp"
#include "output/diagnosis.hpp"
#include "output/output_directory.hpp"
#include "output/run_output.hpp"
#include "protocols/bending_scene.hpp"

namespace vac::cli {
namespace {

struct SimulateOptions {
  std::string scene, out, restart, engine;
  bool quiet = false;
  int threads = -1;
  long long max_steps = -1;
};

// The first opening as the summary states it: the bracket, the contact(s) and where.
std::string opening_text(const protocols::BeamBendingResult& r, const protocols::BeamBendingSpec& spec) {
  if (!r.first_opening_load) return "no contact opened";
  std::string pairs;
  for (const protocols::ContactOpening& o : r.first_openings)
    pairs += (pairs.empty() ? "" : ", ") + std::to_string(o.i) + "-" + std::to_string(o.j) + " at (" +
             significant(o.midpoint.x, 4) + ", " + significant(o.midpoint.y, 4) + ") mm" +
             (o.tensile_side ? " (tensile side)" : " (compressed side)");
  return "first opening between F = " + significant(r.opening_lower) + " and " + significant(*r.first_opening_load) +
         " N/mm (bisected to " + significant(100 * spec.opening_tolerance) + " %): " + pairs;
}

int run_bending(const SimulateOptions& o) {
  protocols::BendingScene scene = protocols::read_bending_scene(o.scene);
  warn(vacuum_pressure_warning(
      scene.spec.bead_chain ? scene.spec.bead_chain->pressure_MPa : scene.spec.skin.pressure_MPa,
      o.scene + ": skin pressure_MPa"));
  if (o.threads >= 0) scene.spec.relax.threads = o.threads;
  if (!o.engine.empty()) scene.spec.engine = o.engine;
  const std::string out_dir = o.out.empty() ? output::file_name_of(scene.name) + "-out" : o.out;
  output::OutputDirectory directory(out_dir);
  const InterruptGuard interrupt;
  protocols::BeamBendingResult result;
  {
    io::Progress progress("bending " + scene.name, o.quiet);
    const double levels = static_cast<double>(scene.spec.levels.size() + 1);
    result = protocols::run_beam_bending(
        scene.spec,
        [&](std::size_t level, const dem::RunProgress& p) {
          const double within = static_cast<double>(p.step - p.first_step) / static_cast<double>(p.max_steps);
          progress.update((static_cast<double>(level) + within) / levels,
                          "level " + std::to_string(level) + "/" + std::to_string(scene.spec.levels.size()) +
                              ", step " + std::to_string(p.step) + ", residual " +
                              significant(p.residual.max_relative, 3));
        },
        [&] { return interrupt.requested(); });
  }
  protocols::write_bending_outputs(directory, scene, result);
  const double skin_radius = scene.spec.skin_radius_mm();
  if (result.interrupted) {
    std::fprintf(stderr, "vacuumatics: interrupted by %s after %zu of %zu levels; the levels done are in %s\n",
                 interrupt.name(), result.load.empty() ? 0 : result.load.size() - 1, scene.spec.levels.size(),
                 out_dir.c_str());
    return interrupt.exit_code();
  }
  if (!std::isfinite(result.flexural_rigidity))
    throw InputError("bending.levels: no level's load reached what the relaxation resolves (" +
                     format_number(result.resolved_load) +
                     " N/mm = 100 x run.tolerance x the mean contact force under "
                     "vacuum), so EI is not determined; raise the levels or lower run.tolerance (outputs are in " +
                     out_dir + ")");
  std::fputs(io::wrapped(scene.name + ": " + count_of(result.load.size() - 1, "level", "levels") + " in " +
                         significant(result.seconds, 3) + " s; span " + significant(result.span_mm) +
                         " mm; EI = " + significant(result.flexural_rigidity) +
                         " N mm^2/mm (Euler-Bernoulli, from the initial slope); linearity " +
                         significant(result.linearity, 3) + "; skin radius R_s = " + significant(skin_radius) +
                         " mm (" + significant(skin_radius / scene.spec.radius_mm, 3) + " R_p); " +
                         opening_text(result, scene.spec) + "; outputs in " + out_dir)
                 .c_str(),
             stdout);
  if (result.unstable_level)
    std::fputs(io::wrapped(scene.name + ": load level " + std::to_string(result.unstable_level) + " (" +
                           significant(scene.spec.levels[result.unstable_level - 1]) +
                           " N/mm) found no equilibrium; the peak load lies between " + significant(result.peak_lower) +
                           " and " + significant(result.peak_upper) + " N/mm (bisected to " +
                           significant(100 * scene.spec.peak_tolerance) +
                           " %; control = \"displacement\" follows the curve past it)")
                   .c_str(),
               stdout);
  return 0;
}

// A rank other than 0 of an mpirun: it takes part in every collective step of the engine (the run, each
// frame's and the final snapshot) and writes nothing; rank 0 writes every output.
int run_simulate_worker(dem::SceneSpec scene, const SimulateOptions& o, const std::string& out_dir) {
  const std::unique_ptr<dem::Engine> engine = dem::make_engine(scene, o.engine);
  if (!o.restart.empty()) engine->read_restart(o.restart);
  if (const char* log = engine->log_file_name()) engine->set_log_file(std::filesystem::path(out_dir) / log);
  const InterruptGuard interrupt;
  dem::RunObserver observer;
  observer.frame_interval = scene.output.frame_interval;
  observer.stop_requested = [&] { return interrupt.requested(); };
  const dem::RunReport report = engine->run(observer);
  engine->snapshot();
  if (report.interrupted) return interrupt.exit_code();
  return report.converged || scene.run.relaxation == dem::Relaxation::none ? 0 : 1;
}

int run_simulate(const SimulateOptions& o) {
  if (protocols::is_bending_scene(o.scene)) {
    if (dem::mpi_size() > 1)
      throw InputError(o.scene +
                       ": a bending test runs on one process (its levels write as they go); run it without mpirun");
    return run_bending(o);
  }
  // Set-up (generating the particles, the neighbour lists, the first skin trace) reports its phase after
  // 2 s, and a signal during it says what it stopped (cli/interrupt.hpp).
  std::optional<io::PhaseProgress> setup;
  if (dem::mpi_rank() == 0) setup.emplace("simulate " + std::filesystem::path(o.scene).filename().string(), o.quiet);
  auto phase = [&](const char* what) {
    set_phase(what);
    if (setup && what) setup->phase(what);
  };
  phase("reading the scene and generating its particles");
  dem::SceneSpec scene = dem::read_scene(o.scene);
  for (const auto& m : scene.models)
    if (const auto p = m->vacuum_pressure_MPa())
      warn(vacuum_pressure_warning(*p, o.scene + ": " + m->type() + " pressure_MPa"));
  if (o.threads >= 0) scene.run.threads = o.threads;
  if (o.max_steps > 0) scene.run.max_steps = static_cast<std::uint64_t>(o.max_steps);
  const std::string out_dir = o.out.empty() ? output::file_name_of(scene.name) + "-out" : o.out;
  if (dem::mpi_rank() != 0) {
    phase(nullptr);
    return run_simulate_worker(scene, o, out_dir);
  }
  phase("building the engine: the neighbour lists, the Models, the first skin trace");
  const std::unique_ptr<dem::Engine> engine = dem::make_engine(scene, o.engine);
  if (!o.restart.empty()) {
    phase("reading the restart state");
    engine->read_restart(o.restart);
  }
  setup.reset();
  phase(nullptr);
  output::OutputDirectory directory(out_dir);
  if (const char* log = engine->log_file_name()) engine->set_log_file(directory.file(log));
  output::RunOutput output(directory, scene.output);
  const InterruptGuard interrupt;
  io::Progress progress("simulate " + scene.name, o.quiet);
  dem::RunObserver observer;
  observer.frame_interval = scene.output.frame_interval;
  observer.on_frame = [&](const dem::Snapshot& s) { output.write_frame(s); };
  observer.stop_requested = [&] { return interrupt.requested(); };
  for (const std::string& w : output::scene_warnings(scene))
    std::fputs(io::wrapped("vacuumatics: warning: " + w).c_str(), stderr);
  std::vector<double> residuals;  // at every check, for the diagnosis of a run that does not relax
  observer.on_progress = [&](const dem::RunProgress& p) {
    if (p.step % scene.run.residual_interval == 0) residuals.push_back(p.residual.max_relative);
    // The step budget bounds the work: the estimate is an upper bound for a run that relaxes early.
    progress.update(static_cast<double>(p.step - p.first_step) / static_cast<double>(p.max_steps),
                    "step " + std::to_string(p.step) + ", residual " + significant(p.residual.max_relative, 3));
  };
  dem::RunReport report;
  try {
    report = engine->run(observer);
  } catch (const dem::SimulationError& e) {
    throw dem::SimulationError(std::string(e.what()) + " (files written before it are kept in " + out_dir + ")");
  }
  const dem::Snapshot final_state = engine->snapshot();
  output.finish(final_state, report, scene.name);
  if (engine->restartable()) engine->write_restart(directory.file("state.restart"));
  if (report.interrupted) {
    if (engine->restartable())
      std::fprintf(
          stderr,
          "vacuumatics: interrupted by %s at step %llu; summary.json and state.restart are in %s: continue with "
          "--restart %s\n",
          interrupt.name(), static_cast<unsigned long long>(final_state.step), out_dir.c_str(),
          directory.file("state.restart").c_str());
    else
      std::fprintf(
          stderr,
          "vacuumatics: interrupted by %s at step %llu; summary.json is in %s (the %s engine writes no restart)\n",
          interrupt.name(), static_cast<unsigned long long>(final_state.step), out_dir.c_str(), engine->name());
    return interrupt.exit_code();
  }
  std::fputs(output::run_summary(scene.name, scene, final_state, report, out_dir).c_str(), stdout);
  if (!report.converged && scene.run.relaxation != dem::Relaxation::none) {
    std::fputs(
        ("vacuumatics: the run did not reach run.tolerance = " + significant(scene.run.tolerance) + " in " +
         count_of(report.steps, "step", "steps") + "\n" + output::diagnose_unrelaxed(scene, final_state, residuals))
            .c_str(),
        stderr);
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
  cmd->add_option("--threads", o->threads,
                  "threads (0: automatic, one per 2000 particles up to the cores; overrides run.threads)")
      ->check(CLI::Range(0, static_cast<int>(dem::max_threads)));
  cmd->add_option("--max-steps", o->max_steps, "steps at most (overrides run.max_steps)")
      ->check(CLI::Range(1LL, dem::max_run_steps));
  cmd->add_option(
      "--engine", o->engine,
      "the engine: native, or lammps when built with it (overrides run.engine; under mpirun -np N: lammps)");
  cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  cmd->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace vac::cli
