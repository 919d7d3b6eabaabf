#include "dem/lammps/lammps_engine.hpp"

#define LAMMPS_LIB_MPI
#include <lammps/library.h>
#include <mpi.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "dem/figure_keys.hpp"
#include "dem/lammps/mpi_context.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/support_model.hpp"
#include "dem/native_engine.hpp"
#include "dem/snapshot_builder.hpp"

namespace vac::dem {
namespace {

// Per particle in the callback's gather: id, x, y, vx, vy, omega_z, fx, fy, tau_z (the pair's); in 3D
// id, x, v, omega, f and tau as 3-vectors.
template <class S>
constexpr int gathered_values = S::dimension == 2 ? 9 : 16;

template <class S>
BasicWorld<S> lammps_world_of(const SceneSpec& spec) {
  check_lammps_can_run(spec);
  return build_world_of<S>(spec);
}

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::vector<double> gather_per_atom(void* lmp, const char* name, int count, std::size_t n) {
  std::vector<double> data(n * static_cast<std::size_t>(count));
  lammps_gather_atoms(lmp, const_cast<char*>(name), 1, count, data.data());
  return data;
}

// This LAMMPS (Debian's) is built without C++ exceptions: an error of its own prints to its log and
// ends the process with exit(1). The log of the engine alive is known here, so that the exit still
// says why, as one line on stderr, with exit code 2 like every other input error.
// A plain array: it must outlive every static destructor, since exit() runs them before or after this
// handler depending on the order of registration.
char live_log_path[4096];

void set_live_log(const std::string& path) {
  const std::size_t n = std::min(path.size(), sizeof live_log_path - 1);
  path.copy(live_log_path, n);
  live_log_path[n] = '\0';
}

void explain_lammps_exit() {
  if (live_log_path[0] == '\0') return;
  std::ifstream log(live_log_path);
  std::string line, error;
  while (std::getline(log, line))
    if (line.rfind("ERROR", 0) == 0) error = line;
  std::fprintf(stderr, "vacuumatics: error: engine \"lammps\": LAMMPS stopped the run: %s (its log: %s)\n",
               error.empty() ? "no ERROR line in its log" : error.c_str(), live_log_path);
  std::fflush(stderr);
  std::_Exit(2);
}

std::filesystem::path private_log() {
  static int count = 0;
  return std::filesystem::temp_directory_path() /
         ("vacuumatics-lammps-" + std::to_string(::getpid()) + "-" + std::to_string(count++) + ".log");
}

}  // namespace

template <class S>
BasicLammpsEngine<S>::BasicLammpsEngine(const SceneSpec& spec)
    : spec_(spec),
      shadow_(lammps_world_of<S>(spec), create_models<S>(spec), spec.run),
      setup_(lammps_setup(spec, shadow_.world().time_step)) {
  start_mpi();
  static const bool explained = std::atexit(explain_lammps_exit) == 0;
  (void)explained;
  // Until a run names its output directory (set_log_file), LAMMPS logs to a private file that goes
  // with the engine; it is there so that an error of LAMMPS' own can be explained.
  log_ = private_log();
  private_log_ = log_;
  const std::string log = log_.string();
  const char* args[] = {"vacuumatics", "-screen", "none", "-log", log.c_str(), "-nocite"};
  set_live_log(log);
  lammps_ = lammps_open(6, const_cast<char**>(args), MPI_COMM_WORLD, nullptr);
  if (!lammps_) throw InputError("engine \"lammps\": LAMMPS could not be started");
  for (const std::string& c : setup_.before_atoms) command(c);
  const auto& p = shadow_.world().particles;
  const int n = static_cast<int>(p.size());
  for (double r : p.radius) min_radius_ = std::min(min_radius_, r);
  std::vector<int> ids(p.size()), types(p.size(), 1);
  std::vector<double> x(3 * p.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    ids[static_cast<std::size_t>(i)] = i + 1;  // LAMMPS' atom id is our index + 1
    x[3 * static_cast<std::size_t>(i)] = p.position[static_cast<std::size_t>(i)].x;
    x[3 * static_cast<std::size_t>(i) + 1] = p.position[static_cast<std::size_t>(i)].y;
    if constexpr (S::dimension == 3) x[3 * static_cast<std::size_t>(i) + 2] = p.position[static_cast<std::size_t>(i)].z;
  }
  if (lammps_create_atoms(lammps_, n, ids.data(), types.data(), x.data(), nullptr, nullptr, 1) != n)
    throw InputError("engine \"lammps\": LAMMPS did not create all " + std::to_string(n) + " particles");
  std::vector<double> radius = p.radius;
  lammps_scatter_atoms(lammps_, const_cast<char*>("radius"), 1, 1, radius.data());
  if constexpr (S::dimension == 3) {
    // A 3D scene's initial motion (the World has it from the scene).
    std::vector<double> v(3 * p.size()), omega(3 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      v[3 * i] = p.velocity[i].x, v[3 * i + 1] = p.velocity[i].y, v[3 * i + 2] = p.velocity[i].z;
      omega[3 * i] = p.angular_velocity[i].x, omega[3 * i + 1] = p.angular_velocity[i].y,
                omega[3 * i + 2] = p.angular_velocity[i].z;
    }
    lammps_scatter_atoms(lammps_, const_cast<char*>("v"), 1, 3, v.data());
    lammps_scatter_atoms(lammps_, const_cast<char*>("omega"), 1, 3, omega.data());
  }
  for (const std::string& c : setup_.after_atoms) command(c);
  lammps_set_fix_external_callback(lammps_, "vacuumatics_models", &BasicLammpsEngine::forces_callback, this);
}

template <class S>
BasicLammpsEngine<S>::~BasicLammpsEngine() {
  if (lammps_) lammps_close(lammps_);
  live_log_path[0] = '\0';
  std::error_code ignored;
  if (mpi_rank() == 0) std::filesystem::remove(private_log_, ignored);
}

template <class S>
void BasicLammpsEngine<S>::command(const std::string& line) const {
  lammps_command(lammps_, line.c_str());
}

template <class S>
void BasicLammpsEngine<S>::set_log_file(const std::filesystem::path& file) {
  // The setup so far (the processor grid, the commands) is in the private log: LAMMPS closes that, rank
  // 0 copies it to the run's log, and LAMMPS appends to the copy from here on (it logs on rank 0 only).
  command("log none");
  if (mpi_rank() == 0) {
    std::error_code ignored;
    std::filesystem::copy_file(private_log_, file, std::filesystem::copy_options::overwrite_existing, ignored);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  command("log " + file.string() + " append");
  log_ = file;
  set_live_log(file.string());
}

template <class S>
void BasicLammpsEngine<S>::forces_callback(void* self, std::int64_t step, int nlocal, int* ids, double**,
                                           double** f_external) {
  auto* engine = static_cast<BasicLammpsEngine*>(self);
  const auto start = std::chrono::steady_clock::now();
  engine->on_forces(step, nlocal, ids, f_external);
  engine->callback_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <class S>
void BasicLammpsEngine<S>::on_forces(std::int64_t step, int nlocal, const int* ids, double** f_external) {
  double** x = static_cast<double**>(lammps_extract_atom(lammps_, "x"));
  double** v = static_cast<double**>(lammps_extract_atom(lammps_, "v"));
  double** omega = static_cast<double**>(lammps_extract_atom(lammps_, "omega"));
  double** f = static_cast<double**>(lammps_extract_atom(lammps_, "f"));
  double** torque = static_cast<double**>(lammps_extract_atom(lammps_, "torque"));
  const auto local = static_cast<std::size_t>(nlocal);
  constexpr int values = gathered_values<S>;
  send_.resize(local * values);
  for (std::size_t k = 0; k < local; ++k) {
    double* s = &send_[k * values];
    if constexpr (S::dimension == 2) {
      s[0] = ids[k], s[1] = x[k][0], s[2] = x[k][1], s[3] = v[k][0], s[4] = v[k][1], s[5] = omega[k][2];
      s[6] = f[k][0], s[7] = f[k][1], s[8] = torque[k][2];
    } else {
      s[0] = ids[k];
      for (int a = 0; a < 3; ++a)
        s[1 + a] = x[k][a], s[4 + a] = v[k][a], s[7 + a] = omega[k][a], s[10 + a] = f[k][a], s[13 + a] = torque[k][a];
    }
  }
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  counts_.resize(static_cast<std::size_t>(size));
  offsets_.resize(static_cast<std::size_t>(size));
  const int mine = nlocal * values;
  MPI_Allgather(&mine, 1, MPI_INT, counts_.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < counts_.size(); ++r) offsets_[r] = total, total += counts_[r];
  gathered_.resize(static_cast<std::size_t>(total));
  MPI_Allgatherv(send_.data(), mine, MPI_DOUBLE, gathered_.data(), counts_.data(), offsets_.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);

  auto& w = shadow_.world();
  auto& s = w.particles;
  const double dt = w.time_step;
  // A setup (the first run, or after particles were placed) calls back again at the same step: the
  // angle drifts once per step.
  const bool new_step = static_cast<std::uint64_t>(step) > w.step;
  for (std::size_t k = 0; k < gathered_.size(); k += values) {
    const double* g = &gathered_[k];
    const auto i = static_cast<std::size_t>(g[0]) - 1;
    if constexpr (S::dimension == 2) {
      s.position[i] = {g[1], g[2]};
      s.velocity[i] = {g[3], g[4]};
      s.angular_velocity[i] = g[5];
      if (new_step)
        s.angle[i] += dt * g[5];  // LAMMPS keeps no 2D angle; the drift is ours, with the same half-step spin
      s.force[i] = {g[6], g[7]};
      s.torque[i] = g[8];
    } else {
      s.position[i] = {g[1], g[2], g[3]};
      s.velocity[i] = {g[4], g[5], g[6]};
      s.angular_velocity[i] = {g[7], g[8], g[9]};
      s.force[i] = {g[10], g[11], g[12]};
      s.torque[i] = {g[13], g[14], g[15]};
    }
  }
  w.step = static_cast<std::uint64_t>(step);
  w.time = static_cast<double>(step) * dt;

  // A Model's failure cannot unwind through LAMMPS: it is kept and raised once the run returns. Every
  // rank computes the same, so every rank fails alike.
  if (failure_.empty()) {
    try {
      for (std::size_t i = 0; i < s.size(); ++i)
        if (!finite(s.position[i]) || !finite(s.force[i]))
          throw SimulationError("step " + std::to_string(step) + ": particle " + std::to_string(i) +
                                " has a non-finite position or force (NaN): the run blew up");
      auto run_stage = [&](ModelStage stage) {
        for (auto& m : shadow_.models()) {
          if (m->stage() != stage || m->computes_contacts()) continue;  // LAMMPS has the contacts
          try {
            m->add_forces(w);
          } catch (const InputError& e) {
            // As the native engine says it: a Model that fails because the particles flew apart.
            const bool forced = spec_.run.force_time_step && spec_.run.time_step_s > 0;
            throw SimulationError("step " + std::to_string(step) + ": " +
                                  (forced
                                       ? "the run blew up (the scene forces run.time_step_s = " +
                                             format_number(spec_.run.time_step_s) + " s past its stability check), and "
                                       : std::string()) +
                                  "the " + m->name() + " Model failed: " + e.what());
          }
        }
      };
      run_stage(ModelStage::force);
      run_stage(ModelStage::support);
      if (w.step % spec_.run.residual_interval == 0) unbalanced_ = unbalanced_sums<S>(s);
      run_stage(ModelStage::damping);
      // A disk that moves more than half the smallest radius in one step has left every contact law's
      // range: the run blew up. Said here, every step, before LAMMPS meets the disk far away (its bins
      // overflow and it ends the process). The native engine's runaway-overlap check catches it there.
      const double limit = 0.5 * min_radius_;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (!(norm(s.velocity[i]) * dt <= limit))
          throw SimulationError("step " + std::to_string(step) + ": the run blew up: particle " + std::to_string(i) +
                                " moves " + format_number(norm(s.velocity[i]) * dt) +
                                " mm in one step, more than half the smallest radius (" + format_number(limit) +
                                " mm); the time step is too large for the contacts, or the loads too high");
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
  }
  if (!failure_.empty()) {
    // Hold every particle still until the run command returns and the failure is raised.
    for (std::size_t k = 0; k < local; ++k) {
      v[k][0] = v[k][1] = v[k][2] = 0;
      omega[k][0] = omega[k][1] = omega[k][2] = 0;
      f_external[k][0] = -f[k][0], f_external[k][1] = -f[k][1], f_external[k][2] = 0;
      if constexpr (S::dimension == 3) f_external[k][2] = -f[k][2], torque[k][0] = torque[k][1] = 0;
      torque[k][2] = 0;
    }
    return;
  }
  for (std::size_t k = 0; k < local; ++k) {
    const auto i = static_cast<std::size_t>(ids[k]) - 1;
    f_external[k][0] = s.force[i].x - f[k][0];
    f_external[k][1] = s.force[i].y - f[k][1];
    if constexpr (S::dimension == 2) {
      f_external[k][2] = 0;
      torque[k][2] = s.torque[i];
    } else {
      f_external[k][2] = s.force[i].z - f[k][2];
      torque[k][0] = s.torque[i].x, torque[k][1] = s.torque[i].y, torque[k][2] = s.torque[i].z;
    }
  }
}

template <class S>
void BasicLammpsEngine<S>::throw_if_failed() const {
  if (!failure_.empty()) throw SimulationError(failure_);
}

template <class S>
std::vector<SnapshotContact> BasicLammpsEngine<S>::contacts() const {
  // pair/local: dist, normal force (compression positive), the tangential force on i (x, y); and
  // property/local: the two atom ids of the same rows (both walk the same neighbour pairs).
  // The arrays first: extracting them invokes the computes at this step, and only then are the row counts current.
  double** pairs =
      static_cast<double**>(lammps_extract_compute(lammps_, "vacuumatics_pairs", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  double** ids =
      static_cast<double**>(lammps_extract_compute(lammps_, "vacuumatics_pair_ids", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
  const int rows =
      *static_cast<int*>(lammps_extract_compute(lammps_, "vacuumatics_pairs", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
  const int id_rows =
      *static_cast<int*>(lammps_extract_compute(lammps_, "vacuumatics_pair_ids", LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
  if (rows != id_rows)
    throw SimulationError("engine \"lammps\": compute pair/local and property/local disagree on the pairs");
  // 3D: the tangential force on i has three components (p1 p2 p3).
  constexpr int per_row = S::dimension == 2 ? 6 : 7;
  std::vector<double> mine;
  mine.reserve(static_cast<std::size_t>(rows) * per_row);
  for (int r = 0; r < rows; ++r) {
    mine.insert(mine.end(), {ids[r][0], ids[r][1], pairs[r][0], pairs[r][1], pairs[r][2], pairs[r][3]});
    if constexpr (S::dimension == 3) mine.push_back(pairs[r][4]);
  }
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  const int count = static_cast<int>(mine.size());
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) offsets[r] = total, total += counts[r];
  std::vector<double> all(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);

  const auto& s = shadow_.world().particles;
  std::vector<SnapshotContact> out;
  for (std::size_t k = 0; k < all.size(); k += per_row) {
    auto a = static_cast<std::uint32_t>(all[k]) - 1, b = static_cast<std::uint32_t>(all[k + 1]) - 1;
    const double distance = all[k + 2], normal_force = all[k + 3];
    typename S::Vector tangential_on_a;
    if constexpr (S::dimension == 2)
      tangential_on_a = {all[k + 4], all[k + 5]};
    else
      tangential_on_a = {all[k + 4], all[k + 5], all[k + 6]};
    const double overlap = s.radius[a] + s.radius[b] - distance;
    if (!(overlap > 0)) continue;  // a neighbour, not a contact
    if (a > b) std::swap(a, b), tangential_on_a = -1.0 * tangential_on_a;
    // The normal from i to j, from the positions of the last callback (those of this step).
    const auto d = s.position[b] - s.position[a];
    const auto n = (1.0 / norm(d)) * d;
    if constexpr (S::dimension == 2)
      out.push_back({a, b, normal_force, normal_force * n - tangential_on_a, overlap, {}});
    else
      out.push_back({a, b, normal_force, {}, overlap, normal_force * n - tangential_on_a});
  }
  std::sort(out.begin(), out.end(),
            [](const SnapshotContact& p, const SnapshotContact& q) { return p.i != q.i ? p.i < q.i : p.j < q.j; });
  return out;
}

template <class S>
void BasicLammpsEngine<S>::measure_residual() {
  const std::vector<SnapshotContact> c = contacts();
  double sum = 0, deepest = 0;
  std::size_t count = 0;
  const auto& s = shadow_.world().particles;
  for (const SnapshotContact& p : c) {
    if (p.normal_force > 0) sum += p.normal_force, ++count;
    deepest = std::max(deepest, p.overlap / std::min(s.radius[p.i], s.radius[p.j]));
  }
  check_runaway_overlap(deepest, shadow_.world().step, spec_.run.runaway_overlap_fraction);
  shadow_.restore_clock(shadow_.fire(), shadow_.initial_time_step(),
                        residual_of(unbalanced_, count ? sum / static_cast<double>(count) : 0.0));
}

template <class S>
RunReport BasicLammpsEngine<S>::run(const RunObserver& o) {
  const auto start = std::chrono::steady_clock::now();
  const RunControls& c = spec_.run;
  RunReport report;
  const std::uint64_t first = shadow_.world().step;
  while (shadow_.world().step - first < c.max_steps) {
    const std::uint64_t step = shadow_.world().step;
    // Each run command ends at the next residual check or frame, whichever comes first.
    std::uint64_t chunk = c.residual_interval - step % c.residual_interval;
    if (o.frame_interval > 0) chunk = std::min(chunk, o.frame_interval - step % o.frame_interval);
    chunk = std::min(chunk, c.max_steps - (step - first));
    command("run " + std::to_string(chunk) + (needs_setup_ ? " post no" : " pre no post no"));
    needs_setup_ = false;
    shadow_.world().step = step + chunk;  // the callback has set it already; without atoms it may not run
    throw_if_failed();
    const std::uint64_t now = shadow_.world().step;
    if (now % c.residual_interval == 0) measure_residual();
    if (o.frame_interval > 0 && now % o.frame_interval == 0) {
      const Snapshot frame = snapshot();  // collective: every rank takes part
      if (o.on_frame) o.on_frame(frame);
    }
    if (o.on_progress) o.on_progress({now, first, c.max_steps, shadow_.residual()});
    // A signal reaches every rank from mpirun, but not always at the same step: stop when any rank has it.
    int stop = (o.stop_requested && o.stop_requested()) ? 1 : 0, any = 0;
    MPI_Allreduce(&stop, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (any) {
      report.interrupted = true;
      break;
    }
    if (c.relaxation != Relaxation::none && now % c.residual_interval == 0 && shadow_.residual().within(c.tolerance)) {
      report.converged = true;
      break;
    }
  }
  report.steps = shadow_.world().step - first;
  report.residual = shadow_.residual();
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

template <class S>
Snapshot BasicLammpsEngine<S>::snapshot() const {
  // Before the first run LAMMPS has no neighbour lists (nor forces): `run 0` sets them up, at step 0.
  if (needs_setup_) {
    command("run 0 post no");
    needs_setup_ = false;
    throw_if_failed();
  }
  const auto& w = shadow_.world();
  const std::size_t n = w.particles.size();
  const std::vector<double> x = gather_per_atom(lammps_, "x", 3, n), v = gather_per_atom(lammps_, "v", 3, n),
                            omega = gather_per_atom(lammps_, "omega", 3, n), f = gather_per_atom(lammps_, "f", 3, n),
                            torque = gather_per_atom(lammps_, "torque", 3, n);
  SnapshotMotion motion;
  const auto three = [](const std::vector<double>& a, std::size_t i) {
    return Vec3{a[3 * i], a[3 * i + 1], a[3 * i + 2]};
  };
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (S::dimension == 2) {
      motion.position.push_back({x[3 * i], x[3 * i + 1]});
      motion.velocity.push_back({v[3 * i], v[3 * i + 1]});
      motion.angular_velocity.push_back(omega[3 * i + 2]);
      motion.force.push_back({f[3 * i], f[3 * i + 1]});
      motion.torque.push_back(torque[3 * i + 2]);
    } else {
      motion.spatial.position.push_back(three(x, i));
      motion.spatial.velocity.push_back(three(v, i));
      motion.spatial.angular_velocity.push_back(three(omega, i));
      motion.spatial.force.push_back(three(f, i));
      motion.spatial.torque.push_back(three(torque, i));
    }
  }
  motion.angle = w.particles.angle;
  motion.contacts = contacts();
  // The contact Model's figures from LAMMPS' contacts (the World's contact list is not LAMMPS'): the
  // stiffest tangent stiffness and the deepest overlap.
  const std::vector<SnapshotContact>& pairs = motion.contacts;
  const ContactLawParameters& p = setup_.contact.law;
  auto contact_figures = [&](const BasicModel<S>& m, ModelFigures& figures) {
    if (!m.computes_contacts()) return false;
    double stiffest = 0, deepest = 0;
    for (const SnapshotContact& c : pairs) {
      const double ri = w.particles.radius[c.i], rj = w.particles.radius[c.j];
      const double K = S::dimension == 2 ? hertz_coefficient(p.hertz, ri, rj) : hertz_coefficient_3d(p.hertz, ri, rj);
      const ElasticResponse e = p.law == NormalLaw::linear ? linear_response(p.linear_stiffness_MPa, c.overlap)
                                                           : hertz_response(K, c.overlap);
      stiffest = std::max(stiffest, e.stiffness);
      deepest = std::max(deepest, c.overlap / std::min(ri, rj));
    }
    figures.scalars.push_back(
        {S::dimension == 2 ? figure::stiffest_contact_N_per_mm_per_mm : figure::stiffest_contact_N_per_mm, stiffest});
    figures.scalars.push_back({figure::largest_overlap_fraction, deepest});
    return true;
  };
  return build_snapshot(name(), std::move(motion), w, shadow_.models(), shadow_.residual(),
                        BasicFigureOverride<S>(contact_figures));
}

template <class S>
bool BasicLammpsEngine<S>::set_control(std::string_view name, double value) {
  bool taken = false;
  for (auto& m : shadow_.models()) taken = m->set_control(name, value) || taken;
  return taken;
}

template <class S>
void BasicLammpsEngine<S>::add_supports(const std::vector<std::size_t>& particles, std::uint8_t hold) {
  for (std::size_t i : particles)
    if (i >= shadow_.world().particles.size())
      throw InputError("add_supports: particle " + std::to_string(i) + " does not exist");
  shadow_.add_model(std::make_unique<BasicSupportModel<S>>(particles, hold));
  // A held component must also stand still: LAMMPS integrates it from the velocity it has.
  std::vector<double> v = gather_per_atom(lammps_, "v", 3, shadow_.world().particles.size());
  for (std::size_t i : particles) {
    if (hold & hold_x) v[3 * i] = 0;
    if (hold & hold_y) v[3 * i + 1] = 0;
    if (S::dimension == 3 && (hold & hold_z)) v[3 * i + 2] = 0;
  }
  lammps_scatter_atoms(lammps_, const_cast<char*>("v"), 1, 3, v.data());
}

template <class S>
void BasicLammpsEngine<S>::place(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) {
  if constexpr (S::dimension == 3) {
    throw InputError("place: a 3D scene's particles are not placed by 2D positions");
  } else {
    place_planar(particles, positions);
  }
}

template <class S>
void BasicLammpsEngine<S>::place_planar(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) {
  if (particles.size() != positions.size()) throw InputError("place: one position per particle");
  const std::size_t n = shadow_.world().particles.size();
  std::vector<double> x = gather_per_atom(lammps_, "x", 3, n);
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (particles[k] >= n) throw InputError("place: particle " + std::to_string(particles[k]) + " does not exist");
    x[3 * particles[k]] = positions[k].x, x[3 * particles[k] + 1] = positions[k].y;
    if constexpr (S::dimension == 2) shadow_.world().particles.position[particles[k]] = positions[k];
  }
  lammps_scatter_atoms(lammps_, const_cast<char*>("x"), 1, 3, x.data());
  needs_setup_ = true;  // moved atoms need new neighbour lists and forces before the next step
}

namespace {
[[noreturn]] void refuse_restart(const std::string& what) {
  throw InputError("engine \"lammps\": " + what +
                   " is not supported: LAMMPS' restart keeps its tangential history but not "
                   "our Models' state (the skin, the supports' reactions), and a restart that drops state silently is "
                   "worse than none; run the scene to its end, or use the native engine to continue runs");
}
}  // namespace

template <class S>
void BasicLammpsEngine<S>::write_restart(const std::filesystem::path&) const {
  refuse_restart("writing a restart file");
}
template <class S>
void BasicLammpsEngine<S>::read_restart(const std::filesystem::path&) {
  refuse_restart("--restart");
}
template <class S>
std::string BasicLammpsEngine<S>::checkpoint() const {
  refuse_restart("a checkpoint (a bending test's bisection)");
}
template <class S>
void BasicLammpsEngine<S>::restore(const std::string&) {
  refuse_restart("restoring a checkpoint");
}

template class BasicLammpsEngine<Planar>;
template class BasicLammpsEngine<Spatial>;

}  // namespace vac::dem
