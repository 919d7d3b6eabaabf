// vacuumatics.simulate: one DEM scene (a file or a dict of the same keys) on an engine, or a bending
// scene's whole protocol; the final Snapshot (or the bending result) as NumPy arrays. The GIL is released
// while the engine runs; Ctrl-C stops the run at the end of a step and raises KeyboardInterrupt.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/scene_reader.hpp"
#include "io/toml_reader.hpp"
#include "output/output_directory.hpp"
#include "output/run_output.hpp"
#include "protocols/bending_scene.hpp"
#include "python/bindings.hpp"
#include "python/scene_dict.hpp"

namespace vac::python {
namespace {

// Asked after every step with the GIL released: every 0.1 s it takes the GIL and lets Python handle
// its signals. A pending KeyboardInterrupt stops the run and is raised once the engine has returned.
class SignalWatch {
public:
  bool operator()() {
    if (++calls_ % 256 != 0) return interrupted_;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return interrupted_;
    last_ = now;
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) interrupted_ = true;
    return interrupted_;
  }
  // With the GIL held: raises the pending exception of an interrupted run.
  void raise_if_interrupted() const {
    if (interrupted_) throw py::error_already_set();
  }

private:
  std::uint64_t calls_ = 0;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool interrupted_ = false;
};

py::dict contacts_dict(const dem::Snapshot& s) {
  const std::size_t n = s.contacts.size();
  std::vector<std::uint32_t> i(n), j(n);
  std::vector<double> F_n(n), overlap(n);
  std::vector<Vec2> force(n);
  std::vector<Vec3> force_3d(n);
  for (std::size_t c = 0; c < n; ++c) {
    i[c] = s.contacts[c].i;
    j[c] = s.contacts[c].j;
    F_n[c] = s.contacts[c].normal_force;
    overlap[c] = s.contacts[c].overlap;
    force[c] = s.contacts[c].force_on_j;
    force_3d[c] = s.contacts[c].force_on_j_3d;
  }
  py::dict d;
  d["i"] = to_array(i);
  d["j"] = to_array(j);
  d["F_n"] = to_array(F_n);
  d["force_on_j"] = s.dimension == 3 ? to_array(force_3d) : to_array(force);
  d["overlap"] = to_array(overlap);
  return d;
}

// `force_key`: the mean contact force's name with its unit (N/mm in 2D, N in 3D).
py::dict residual_dict(const dem::Residual& r, const char* force_key = "mean_contact_force_N_per_mm") {
  py::dict d;
  d["max_relative"] = r.max_relative;
  d["mean_relative"] = r.mean_relative;
  d["max_torque_relative"] = r.max_torque_relative;
  d["mean_torque_relative"] = r.mean_torque_relative;
  d[force_key] = r.mean_contact_force;
  return d;
}

py::list models_list(const dem::Snapshot& s) {
  py::list models;
  for (const dem::ModelFigures& m : s.models) {
    py::dict d;
    d["type"] = m.model;
    for (const auto& [name, v] : m.scalars) d[name.c_str()] = v;
    for (const auto& [name, v] : m.particle_vectors) d[name.c_str()] = to_array(v);
    for (const auto& [name, v] : m.particle_vectors_3d) d[name.c_str()] = to_array(v);
    for (const auto& [name, v] : m.particle_scalars) d[name.c_str()] = to_array(v);
    for (const auto& [name, v] : m.series) d[name.c_str()] = to_array(v);
    models.append(d);
  }
  return models;
}

// A 3D scene's: (n, 3) arrays with z, spins as vectors, forces in N.
py::dict snapshot_dict_3d(const dem::Snapshot& s) {
  py::dict d;
  d["engine"] = s.engine;
  d["dimension"] = 3;
  d["steps"] = s.step;
  d["time_s"] = s.time_s;
  d["time_step_s"] = s.time_step_s;
  d["position"] = to_array(s.spatial.position);
  d["velocity"] = to_array(s.spatial.velocity);
  d["radius"] = to_array(s.radius);
  d["angular_velocity"] = to_array(s.spatial.angular_velocity);
  d["force"] = to_array(s.spatial.force);
  d["torque"] = to_array(s.spatial.torque);
  d["held"] = to_array(s.held);
  d["reactions"] = to_array(s.particle_vector_sum_3d(dem::figure::reaction_N));
  d["contacts"] = contacts_dict(s);
  d["residual"] = residual_dict(s.residual, "mean_contact_force_N");
  for (const dem::ModelFigures& m : s.models)
    for (const auto& [name, v] : m.scalars)
      if (!d.contains(name.c_str())) d[name.c_str()] = v;
  d["models"] = models_list(s);
  return d;
}

py::dict snapshot_dict(const dem::Snapshot& s) {
  if (s.dimension == 3) return snapshot_dict_3d(s);
  py::dict d;
  d["engine"] = s.engine;
  d["dimension"] = 2;
  d["steps"] = s.step;
  d["time_s"] = s.time_s;
  d["time_step_s"] = s.time_step_s;
  d["position"] = to_array(s.position);
  d["velocity"] = to_array(s.velocity);
  d["radius"] = to_array(s.radius);
  d["angle"] = to_array(s.angle);
  d["angular_velocity"] = to_array(s.angular_velocity);
  d["force"] = to_array(s.force);
  d["torque"] = to_array(s.torque);
  d["held"] = to_array(s.held);
  d["prestress"] = to_array(s.prestress());
  d["reactions"] = to_array(s.reactions());
  d["contacts"] = contacts_dict(s);
  d["residual"] = residual_dict(s.residual);
  // Every Model's scalars at the top level too (the first Model to report each), as in summary.json.
  for (const dem::ModelFigures& m : s.models)
    for (const auto& [name, v] : m.scalars)
      if (!d.contains(name.c_str())) d[name.c_str()] = v;
  d["models"] = models_list(s);
  return d;
}

py::dict bending_dict(const protocols::BendingScene& scene, const protocols::BeamBendingResult& r) {
  py::dict d;
  d["scene"] = scene.name;
  d["span_mm"] = r.span_mm;
  d["height_mm"] = r.height_mm;
  d["load_N_per_mm"] = to_array(r.load);
  d["deflection_mm"] = to_array(r.deflection);
  d["steps"] = to_array(r.steps);
  d["flexural_rigidity_N_mm2_per_mm"] = r.flexural_rigidity;
  d["linearity"] = r.linearity;
  d["resolved_load_N_per_mm"] = r.resolved_load;
  d["first_opening_load_N_per_mm"] = r.first_opening_load ? py::cast(*r.first_opening_load) : py::none();
  d["first_opening_lower_N_per_mm"] = r.first_opening_load ? py::cast(r.opening_lower) : py::none();
  d["opening_tolerance"] = scene.spec.opening_tolerance;
  py::list openings;
  for (const protocols::ContactOpening& o : r.first_openings) {
    py::dict od;
    od["i"] = o.i;
    od["j"] = o.j;
    od["x_mm"] = o.midpoint.x;
    od["y_mm"] = o.midpoint.y;
    od["tensile_side"] = o.tensile_side;
    openings.append(od);
  }
  d["first_openings"] = openings;
  d["skin_radius_mm"] = scene.spec.skin_radius_mm();
  d["unstable_level"] = r.unstable_level;
  d["peak_load_lower_N_per_mm"] = r.peak_lower;
  d["peak_load_upper_N_per_mm"] = r.peak_upper;
  d["skin_lengths_mm"] = to_array(r.skin_lengths);
  d["skin_radii_mm"] = to_array(r.skin_radii);
  d["vacuum_state"] = snapshot_dict(r.vacuum_state);
  py::list snapshots;
  for (const protocols::BeamSnapshot& s : r.snapshots) {
    py::dict one = snapshot_dict(s.state);
    one["level"] = s.level;
    snapshots.append(one);
  }
  d["snapshots"] = snapshots;
  d["wall_seconds"] = r.seconds;
  return d;
}

// The scene as TOML text and the name it is read under: a file as it is, a dict written out (its
// relative paths then count from the working directory).
struct SceneSource {
  std::filesystem::path name;
  std::optional<std::string> text;
  bool bending = false;
};

SceneSource scene_source(const py::object& scene) {
  SceneSource s;
  if (py::isinstance<py::dict>(scene)) {
    const py::dict d = scene.cast<py::dict>();
    s.text = scene_dict_to_toml(d);
    s.name = std::filesystem::current_path() / io::dict_source_name;  // relative paths in it from here
    s.bending = d.contains("bending");
    return s;
  }
  const py::object fspath = py::module_::import("os").attr("fspath");
  try {
    s.name = fspath(scene).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError("scene: give the path of a scene file (docs/scenes.md) or a dict of its keys");
  }
  if (!std::filesystem::is_regular_file(s.name)) throw MissingFileError("scene " + s.name.string() + ": no such file");
  s.bending = protocols::is_bending_scene(s.name);
  return s;
}

py::dict simulate(const py::object& scene, const std::string& engine, std::optional<int> threads,
                  std::optional<long long> max_steps, std::optional<std::filesystem::path> out) {
  const SceneSource source = scene_source(scene);
  SignalWatch watch;
  if (source.bending) {
    protocols::BendingScene b = source.text ? protocols::read_bending_scene_text(*source.text, source.name)
                                            : protocols::read_bending_scene(source.name);
    if (threads) b.spec.relax.threads = *threads;
    if (!engine.empty()) b.spec.engine = engine;
    if (max_steps) throw InputError("max_steps: a bending scene takes its budget per level (run.max_steps_per_level)");
    protocols::BeamBendingResult result;
    {
      py::gil_scoped_release release;
      std::unique_ptr<output::OutputDirectory> directory;
      if (out) directory = std::make_unique<output::OutputDirectory>(*out, "out");
      result = protocols::run_beam_bending(b.spec, {}, [&] { return watch(); });
      if (directory) protocols::write_bending_outputs(*directory, b, result);
    }
    watch.raise_if_interrupted();
    return bending_dict(b, result);
  }
  dem::SceneSpec spec = source.text ? dem::read_scene_text(*source.text, source.name) : dem::read_scene(source.name);
  if (threads) {
    if (*threads < 0 || *threads > static_cast<int>(dem::max_threads))
      throw InputError("threads = " + std::to_string(*threads) + ": use 0 (automatic) to " +
                       std::to_string(dem::max_threads));
    spec.run.threads = *threads;
  }
  if (max_steps) {
    if (*max_steps < 1 || *max_steps > dem::max_run_steps)
      throw InputError("max_steps = " + std::to_string(*max_steps) + ": use 1 to " +
                       std::to_string(dem::max_run_steps));
    spec.run.max_steps = static_cast<std::uint64_t>(*max_steps);
  }
  dem::RunReport report;
  dem::Snapshot final_state;
  {
    py::gil_scoped_release release;
    const std::unique_ptr<dem::Engine> e = dem::make_engine(spec, engine);
    std::unique_ptr<output::OutputDirectory> directory;
    std::unique_ptr<output::RunOutput> output;
    dem::RunObserver observer;
    observer.stop_requested = [&] { return watch(); };
    if (out) {
      directory = std::make_unique<output::OutputDirectory>(*out, "out");
      if (const char* log = e->log_file_name()) e->set_log_file(directory->file(log));
      output = std::make_unique<output::RunOutput>(*directory, spec.output);
      observer.frame_interval = spec.output.frame_interval;
      observer.on_frame = [&](const dem::Snapshot& s) { output->write_frame(s); };
    }
    report = e->run(observer);
    final_state = e->snapshot();
    if (output) {
      output->finish(final_state, report, spec.name);
      if (e->restartable()) e->write_restart(directory->file("state.restart"));
    }
  }
  watch.raise_if_interrupted();
  py::dict d = snapshot_dict(final_state);
  d["scene"] = spec.name;
  d["run_steps"] = report.steps;
  d["wall_seconds"] = report.wall_seconds;
  d["converged"] = report.converged;
  d["residual"] =
      residual_dict(report.residual, spec.dimension == 3 ? "mean_contact_force_N" : "mean_contact_force_N_per_mm");
  return d;
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def("engines", &dem::engine_names,
        "The engines this build can run: \"native\", and \"lammps\" when built with LAMMPS.");
  m.def("simulate", &simulate, py::arg("scene"), py::kw_only(), py::arg("engine") = "", py::arg("threads") = py::none(),
        py::arg("max_steps") = py::none(), py::arg("out") = py::none(),
        R"(Runs a DEM scene, as `vacuumatics simulate` does, and returns its final state.

scene: the path of a scene file (docs/scenes.md) or a dict of the same keys (relative paths in it
count from the working directory). engine: "native" or "lammps" (a build with LAMMPS; docs/lammps.md)
(default: the scene's run.engine); threads: 0 for
automatic (overrides run.threads); max_steps (overrides run.max_steps); out: a directory to write
summary.json, the frames, network.svg and state.restart into, as the command line does.

Returns a dict: scene, engine, steps (the step count), run_steps (of this run), converged, wall_seconds,
time_s, time_step_s [s]; position, velocity ((n, 2) [mm], [mm/s]), radius [mm], angle [rad],
angular_velocity [rad/s], force ((n, 2) [N/mm]), torque [N mm/mm], held (support flags); prestress,
reactions ((n, 2) [N/mm]); contacts: i, j, F_n [N/mm, compression positive], force_on_j ((m, 2)
[N/mm]), overlap [mm]; residual: max_relative, mean_relative, max_torque_relative,
mean_torque_relative, mean_contact_force_N_per_mm; every Model's scalars by name (skin_radius_mm, ...);
models: one dict per Model with its figures; dimension 2.

A 3D scene ([scene] dimension = 3) returns the same keys with dimension 3: position, velocity,
angular_velocity, force ((n, 3) [mm], [mm/s], [rad/s], [N]), torque ((n, 3) [N mm]), reactions
((n, 3) [N]), contacts' F_n [N] and force_on_j ((m, 3) [N]), mean_contact_force_N; no angle or prestress.

A bending scene (one with [bending]) runs its whole protocol and returns span_mm, load_N_per_mm,
deflection_mm, flexural_rigidity_N_mm2_per_mm, first_opening_load_N_per_mm, the peak bracket, the
skin history, vacuum_state and snapshots (each as above).

The GIL is released while the engine runs; Ctrl-C stops it at the end of a step and raises
KeyboardInterrupt. Bad scenes raise ValueError with the file, line and key.)");
}

}  // namespace vac::python
