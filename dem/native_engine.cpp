#include "dem/native_engine.hpp"

#include <fstream>
#include <sstream>

#include "dem/lammps/lammps_mapping.hpp"
#include "dem/lammps/mpi_context.hpp"
#include "dem/models/support_model.hpp"
#ifdef VACUUMATICS_HAVE_LAMMPS
#include "dem/lammps/lammps_engine.hpp"
#endif
#include "dem/snapshot_builder.hpp"
#include "io/atomic_file.hpp"

namespace vac::dem {
namespace {

constexpr const char* restart_magic = "vacuumatics-restart";
// 3: a contact's spring is one length along its tangent (2: a vector, still read).
constexpr int restart_version = 3;

}  // namespace

World3D build_world_3d(const SceneSpec& spec) {
  if (spec.dimension != 3) throw InputError("build_world_3d: the scene is 2D");
  validate_particles(spec);
  World3D w;
  for (const Sphere& b : spec.spheres) w.particles.add(b.centre, b.radius, spec.material.density_t_per_mm3());
  if (!spec.initial_velocity_mm_s.empty()) w.particles.velocity = spec.initial_velocity_mm_s;
  if (!spec.initial_angular_velocity_rad_s.empty()) w.particles.angular_velocity = spec.initial_angular_velocity_rad_s;
  return w;
}

World build_world(const SceneSpec& spec) {
  if (spec.dimension != 2) throw InputError("build_world: the scene is 3D");
  validate_particles(spec);
  World w;
  for (const Disk& d : spec.particles) w.particles.add(d.centre, d.radius, spec.material.density_t_per_mm3());
  return w;
}

template <class S>
BasicNativeEngine<S>::BasicNativeEngine(const SceneSpec& spec)
    : fingerprint_(spec.fingerprint()), sim_(build_world_of<S>(spec), create_models<S>(spec), spec.run) {}

template <class S>
RunReport BasicNativeEngine<S>::run(const RunObserver& o) {
  const std::uint64_t first = sim_.world().step;
  const auto frame_after = [&](std::uint64_t step) {
    return o.on_frame && o.frame_interval > 0 && step % o.frame_interval == 0;
  };
  // Progress reads the step and the residual only, so only a frame needs the velocities in step.
  return sim_.run(
      [&](const Simulation& s) {
        if (o.on_progress) o.on_progress({s.world().step, first, s.controls().max_steps, s.residual()});
        if (frame_after(s.world().step)) o.on_frame(snapshot());
        return !(o.stop_requested && o.stop_requested());
      },
      frame_after);
}

template <class S>
Snapshot BasicNativeEngine<S>::snapshot() const {
  const auto& w = sim_.world();
  return build_snapshot(name(), motion_of(w), w, sim_.models(), sim_.residual());
}

template <class S>
bool BasicNativeEngine<S>::set_control(std::string_view name, double value) {
  bool taken = false;
  for (auto& m : sim_.models()) taken = m->set_control(name, value) || taken;
  return taken;
}

template <class S>
void BasicNativeEngine<S>::add_supports(const std::vector<std::size_t>& particles, std::uint8_t hold) {
  for (std::size_t i : particles)
    if (i >= sim_.world().particles.size())
      throw InputError("add_supports: particle " + std::to_string(i) + " does not exist");
  sim_.add_model(std::make_unique<BasicSupportModel<S>>(particles, hold));
}

template <class S>
void BasicNativeEngine<S>::place(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) {
  if constexpr (S::dimension == 3) {
    throw InputError("place: a 3D scene's particles are not placed by 2D positions");
  } else {
    if (particles.size() != positions.size()) throw InputError("place: one position per particle");
    for (std::size_t k = 0; k < particles.size(); ++k) sim_.world().particles.position.at(particles[k]) = positions[k];
  }
}

template <class S>
void BasicNativeEngine<S>::write_restart(const std::filesystem::path& file) const {
  const std::string text = checkpoint();
  io::write_file_atomically(file, [&](std::ostream& f) { f << text; });
}

template <class S>
std::string BasicNativeEngine<S>::checkpoint() const {
  const auto& w = sim_.world();
  const auto& s = w.particles;
  std::ostringstream text;
  {
    StateWriter out(text);
    out.record(restart_magic).count(restart_version);
    out.record("scene").word(fingerprint_).count(s.size());
    out.record("clock").count(w.step).real(w.time).real(w.time_step).real(sim_.initial_time_step());
    out.record("fire").real(sim_.fire().time_step).real(sim_.fire().alpha).count(sim_.fire().positive_steps);
    const Residual& res = sim_.residual();
    out.record("residual")
        .real(res.max_relative)
        .real(res.mean_relative)
        .real(res.max_torque_relative)
        .real(res.mean_torque_relative)
        .real(res.mean_contact_force);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if constexpr (S::dimension == 2)
        out.record("p")
            .vec(s.position[i])
            .vec(s.velocity[i])
            .real(s.angle[i])
            .real(s.angular_velocity[i])
            .vec(s.force[i])
            .real(s.torque[i]);
      else
        out.record("p")
            .vec(s.position[i])
            .vec(s.velocity[i])
            .vec(s.angular_velocity[i])
            .vec(s.force[i])
            .vec(s.torque[i]);
    }
    out.record("contacts").count(w.contact_pairs().size());
    for (const auto& c : w.contact_pairs()) {
      if constexpr (S::dimension == 2)
        out.record("c").count(c.i).count(c.j).real(c.tangential_spring).real(c.normal_force).real(c.tangential_force);
      else
        out.record("c").count(c.i).count(c.j).vec(c.tangential_spring).real(c.normal_force).vec(c.tangential_force);
    }
    std::size_t k = 0;
    for (const auto& m : sim_.models()) {
      out.record("model").count(k++).word(m->name());
      m->save(out);
    }
    out.record("end");
  }
  text << '\n';
  const std::string body = text.str();
  return body + "checksum " + fingerprint_of(body) + "\n";
}

template <class S>
void BasicNativeEngine<S>::read_restart(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the restart file");
  std::stringstream whole;
  whole << in.rdbuf();
  read_restart_content(whole.str(), file);
}

template <class S>
void BasicNativeEngine<S>::read_restart_content(const std::string& content, const std::filesystem::path& file) {
  // The checksum line ends the file; everything before it is what it sums.
  const std::size_t at = content.rfind("checksum ");
  if (at == std::string::npos || (at > 0 && content[at - 1] != '\n'))
    throw InputError(file.string() +
                     ": not a complete restart file (no checksum line: truncated, or not a restart file)");
  std::string stored = content.substr(at + 9);
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r')) stored.pop_back();
  const std::string body = content.substr(0, at);
  if (fingerprint_of(body) != stored)
    throw InputError(file.string() + ": the checksum does not match: the file is damaged");

  std::istringstream text(body);
  StateReader r(text, file.string());
  r.record(restart_magic);
  const std::uint64_t version = r.count();
  if (version != 2 && version != static_cast<std::uint64_t>(restart_version)) r.fail("unknown restart version");
  r.record("scene");
  const std::string fingerprint = r.word();
  const std::uint64_t n = r.count();
  // Work on a copy: nothing of the run changes unless the whole file reads.
  auto w = sim_.world();
  auto& s = w.particles;
  if (fingerprint != fingerprint_ || n != s.size())
    r.fail("it was written by another scene (fingerprint " + fingerprint + ", " + std::to_string(n) +
           " particles; this scene: " + fingerprint_ + ", " + std::to_string(s.size()) +
           "): a restart continues the scene that wrote it");
  r.record("clock");
  w.step = r.count();
  w.time = r.finite();
  w.time_step = r.finite();
  const double initial = r.finite();
  r.record("fire");
  FireState f;
  f.time_step = r.finite();
  f.alpha = r.finite();
  f.positive_steps = r.count();
  if (!(w.time_step > 0) || !(initial > 0) || !(f.time_step > 0) || !(f.alpha >= 0 && f.alpha <= 1))
    r.fail("the clock is not a run's: time steps must be positive and FIRE's alpha in [0, 1]");
  r.record("residual");
  Residual residual;
  residual.max_relative = r.real();  // infinite before the first check
  residual.mean_relative = r.real();
  residual.max_torque_relative = r.real();
  residual.mean_torque_relative = r.real();
  residual.mean_contact_force = r.finite();
  for (std::size_t i = 0; i < n; ++i) {
    r.record("p");
    if constexpr (S::dimension == 2) {
      s.position[i] = r.vec();
      s.velocity[i] = r.vec();
      s.angle[i] = r.finite();
      s.angular_velocity[i] = r.finite();
      s.force[i] = r.vec();
      s.torque[i] = r.finite();
    } else {
      s.position[i] = r.vec3();
      s.velocity[i] = r.vec3();
      s.angular_velocity[i] = r.vec3();
      s.force[i] = r.vec3();
      s.torque[i] = r.vec3();
    }
  }
  r.record("contacts");
  const std::uint64_t m = r.count();
  if (m > 64 * n + 64) r.fail(std::to_string(m) + " contacts for " + std::to_string(n) + " particles is not plausible");
  std::vector<BasicContactPair<S>> pairs(m);
  for (auto& c : pairs) {
    r.record("c");
    const std::uint64_t i = r.count(), j = r.count();
    if (i >= n || j >= n || i >= j) r.fail("a contact's particle indices are out of range or out of order");
    c.i = static_cast<std::uint32_t>(i);
    c.j = static_cast<std::uint32_t>(j);
    if constexpr (S::dimension == 3) {
      if (version != static_cast<std::uint64_t>(restart_version)) r.fail("a 3D restart is of version 3 or later");
      c.tangential_spring = r.vec3();
      c.normal_force = r.finite();
      c.tangential_force = r.vec3();
    } else if (version == 2) {
      // The spring and the force as vectors, with the pair's normal: their lengths along the tangent,
      // the spring's signed as the next evaluation of version 2 would have taken it.
      const Vec2 spring = r.vec(), normal = r.vec();
      r.finite();  // the overlap, derived from the positions now
      c.normal_force = r.finite();
      const Vec2 force_on_j = r.vec();
      r.finite();  // the torques, derived from the tangential force
      r.finite();
      const Vec2 t{-normal.y, normal.x};
      c.tangential_spring = dot(spring, t) >= 0 ? norm(spring) : -norm(spring);
      c.tangential_force = dot(force_on_j, t);
    } else {
      c.tangential_spring = r.finite();
      c.normal_force = r.finite();
      c.tangential_force = r.finite();
    }
  }
  for (std::size_t k = 1; k < pairs.size(); ++k)
    if (pairs[k].i < pairs[k - 1].i || (pairs[k].i == pairs[k - 1].i && pairs[k].j <= pairs[k - 1].j))
      r.fail("the contact pairs are not in (i, j) order");
  w.contacts.restore(pairs);
  std::size_t k = 0;
  for (const auto& model : sim_.models()) {
    r.record("model");
    const std::uint64_t index = r.count();
    const std::string name = r.word();
    if (index != k++ || name != model->name())
      r.fail("expected the records of Model " + std::to_string(k - 1) + " (" + model->name() + "), found " + name);
    model->restore(r, w);
  }
  r.record("end");
  sim_.world() = std::move(w);
  sim_.restore_clock(f, initial, residual);
}

template class BasicNativeEngine<Planar>;
template class BasicNativeEngine<Spatial>;

std::unique_ptr<Engine> make_engine(const SceneSpec& spec, std::string_view engine) {
  const std::string_view chosen = engine.empty() ? std::string_view(spec.engine) : engine;
  if (chosen == "native") {
    // Each rank of an mpirun would run the whole scene and write the same files.
    if (mpi_size() > 1)
      throw InputError("engine \"native\" runs on one process; under mpirun (" + std::to_string(mpi_size()) +
                       " ranks) use --engine lammps, or run without mpirun");
    if (spec.dimension == 3) return std::make_unique<NativeEngine3D>(spec);
    return std::make_unique<NativeEngine>(spec);
  }
  if (chosen == "lammps") {
#ifdef VACUUMATICS_HAVE_LAMMPS
    if (spec.dimension == 3) return std::make_unique<LammpsEngine3D>(spec);
    return std::make_unique<LammpsEngine>(spec);
#else
    check_lammps_can_run(spec);  // a scene LAMMPS could not run is told so, with or without LAMMPS
    throw InputError(
        "engine \"lammps\": this build of vacuumatics has no LAMMPS engine: Debian's liblammps-dev was not "
        "found when it was configured (install it, as scripts/install-deps.sh does, and rebuild)");
#endif
  }
  throw InputError("engine \"" + std::string(chosen) + "\" is not one of " +
                   (engine_names().size() > 1 ? "native, lammps" : "native (lammps: not built)"));
}

std::vector<std::string> engine_names() {
#ifdef VACUUMATICS_HAVE_LAMMPS
  return {"native", "lammps"};
#else
  return {"native"};
#endif
}

}  // namespace vac::dem
