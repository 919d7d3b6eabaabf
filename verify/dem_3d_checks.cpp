// Checks of the 3D DEM (data/dem_3d.toml, data/dem_3d_lammps.toml): Hertz between two spheres against a
// long double evaluation; the statics of two symmetric packings against their closed forms; momentum
// and angular momentum through a frictional impact; a scene in a plane that stays in it; and problems
// stated in LAMMPS' own input language, run by Debian's lmp, against our engines on the same problem.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dem/engine.hpp"
#include "dem/figure_keys.hpp"
#include "dem/scene_reader.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"

namespace vac::verify {
namespace {

double norm3(Vec3 v) { return norm(v); }

bool lammps_engine_built() {
  const auto names = dem::engine_names();
  return std::find(names.begin(), names.end(), "lammps") != names.end();
}

}  // namespace

std::vector<CheckResult> hertz_sphere_pair(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  std::vector<CheckResult> results;
  const double E = 3000, nu = 0.35, r_i = 5;
  for (double ratio : {1e-3, 0.1, 1.0, 10.0, 1e3}) {
    double worst = 0, seconds = 0;
    for (double relative_overlap : {1e-9, 1e-6, 1e-3, 0.1}) {
      const double r_j = r_i * ratio, overlap = relative_overlap * std::min(r_i, r_j);
      char text[1000];
      std::snprintf(text, sizeof text,
                    "[scene]\ndimension = 3\n[particles]\nsource = \"inline\"\nspheres = [[0.0, 0.0, 0.0, %.17g], "
                    "[%.17g, 0.0, 0.0, %.17g]]\nmax_initial_overlap = 0.2\n[material]\nyoung_modulus_MPa = %.17g\n"
                    "poisson_ratio = %.17g\n[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"supports\"\n"
                    "particles = [0, 1]\n[run]\nrelaxation = \"none\"\nmax_steps = 1\n",
                    r_i, r_i + r_j - overlap, r_j, E, nu);
      const auto start = std::chrono::steady_clock::now();
      const auto engine = dem::make_engine(dem::read_scene_text(text, "sphere_pair.toml"), "native");
      const dem::Snapshot s = engine->snapshot();
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (s.contacts.size() != 1) throw InputError("hertz_sphere_pair: the two spheres do not touch");
      // At the engine's own overlap (r_i + r_j - |x_j - x_i| in doubles: at 1e-9 of a 5e-3 mm radius its
      // rounding is 2e-4 of it, the geometry's conditioning, not the law's).
      const long double d = s.contacts[0].overlap;
      const long double e_star = E / (2.0L * (1.0L - static_cast<long double>(nu) * nu));
      const long double r_star = static_cast<long double>(r_i) * r_j / (static_cast<long double>(r_i) + r_j);
      const long double expected = 4.0L / 3.0L * e_star * std::sqrt(r_star) * d * std::sqrt(d);
      worst = std::max(worst, std::fabs(static_cast<double>((s.contacts[0].normal_force - expected) / expected)));
    }
    CheckResult r = ctx.result(
        "F = 4/3 E* sqrt(R*) delta^1.5 over overlaps 1e-9 to 0.1 of r_min, r_j / r_i = " + significant(ratio), 0, worst,
        tol, "relative, worst of four overlaps", reason);
    r.seconds = seconds;
    results.push_back(r);
  }
  return results;
}

std::vector<CheckResult> statics_closed_form(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason"), name = ctx.spec.string("scene");
  const std::string form = ctx.spec.choice("closed_form", {"regular_tetrahedron", "fcc_first_shell"});
  const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
  const dem::Snapshot& s = run.final;
  // The load P: every loaded sphere's, which the symmetry needs equal.
  const std::vector<Vec3> loads = s.particle_vector_sum_3d(dem::figure::point_load_N);
  double P = 0, spread = 0;
  for (const Vec3& l : loads)
    if (norm3(l) > 0) {
      if (P == 0) P = norm3(l);
      spread = std::max(spread, std::fabs(norm3(l) - P) / P);
    }
  if (!(P > 0) || spread > 1e-15)
    throw InputError(name + ": " + form + " needs one load magnitude on every loaded sphere");
  // regular_tetrahedron: three contacts at cos = 2/sqrt 6 to the load, P = 3 F 2/sqrt 6.
  // fcc_first_shell: F_c = F_o and P = F_c + 4 F_o cos 60 (data/scenes/3d/fcc_shell.toml derives it).
  const double F = form == "regular_tetrahedron" ? P / std::sqrt(6.0) : P / 3.0;
  const std::size_t expected_contacts = form == "regular_tetrahedron" ? 6 : 36;
  double worst = 0;
  for (const dem::SnapshotContact& c : s.contacts) worst = std::max(worst, std::fabs(c.normal_force - F) / F);
  CheckResult r =
      ctx.result("every contact force against " + std::string(form == "regular_tetrahedron" ? "P / sqrt 6" : "P / 3") +
                     " = " + significant(F, 12) + " N, " + name,
                 0, worst, tol, "relative, the worst of " + std::to_string(s.contacts.size()), reason);
  r.seconds = run.report.wall_seconds;
  if (!run.report.converged) r.failed_precondition = "not relaxed in " + std::to_string(run.report.steps) + " steps";
  if (s.contacts.size() != expected_contacts)
    r.failed_precondition =
        std::to_string(s.contacts.size()) + " contacts, not the packing's " + std::to_string(expected_contacts);
  return {r};
}

namespace {

struct Momenta {
  Vec3 linear, angular;  // t mm/s, t mm^2/s
};
Momenta momenta_of(const dem::Snapshot& s, const std::vector<double>& mass, const std::vector<double>& inertia) {
  Momenta m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m.linear += mass[i] * s.spatial.velocity[i];
    m.angular +=
        mass[i] * cross(s.spatial.position[i], s.spatial.velocity[i]) + inertia[i] * s.spatial.angular_velocity[i];
  }
  return m;
}

}  // namespace

std::vector<CheckResult> momentum_conserved(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason"), name = ctx.spec.string("scene");
  const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
  const dem::SceneSpec& spec = run.spec;
  if (spec.dimension != 3) throw InputError(name + ": momentum_conserved takes a 3D scene");
  std::vector<double> mass, inertia;
  double p_scale = 0, size = 0;
  for (const Sphere& b : spec.spheres) {
    mass.push_back(dem::Spatial::mass_of(spec.material.density_t_per_mm3(), b.radius));
    inertia.push_back(dem::Spatial::inertia_of(mass.back(), b.radius));
    size += b.radius;
  }
  const Momenta before = momenta_of(run.initial, mass, inertia), after = momenta_of(run.final, mass, inertia);
  for (std::size_t i = 0; i < mass.size(); ++i)
    p_scale = std::max(p_scale, mass[i] * norm3(run.initial.spatial.velocity[i]));
  std::vector<CheckResult> results;
  CheckResult p = ctx.result("linear momentum through the impact, " + name, 0,
                             norm3(after.linear - before.linear) / p_scale, tol, "of m v", reason);
  CheckResult l =
      ctx.result("angular momentum through the impact (about the origin), " + name, 0,
                 norm3(after.angular - before.angular) / (p_scale * size), tol, "of m v (r_i + r_j)", reason);
  // The impact must have happened and ended, and friction must have turned the spheres.
  std::string precondition;
  if (!run.final.contacts.empty()) precondition = "the spheres are still in contact at the end";
  if (norm3(run.final.spatial.angular_velocity[0] - run.initial.spatial.angular_velocity[0]) < 1.0)
    precondition = "friction did not turn sphere 0: no frictional impact";
  for (CheckResult* r : {&p, &l}) {
    r->seconds = run.report.wall_seconds;
    if (!precondition.empty()) r->failed_precondition = precondition;
    results.push_back(*r);
  }
  return results;
}

std::vector<CheckResult> stays_in_plane(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason"), name = ctx.spec.string("scene");
  const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
  const dem::Snapshot& s = run.final;
  double z = 0, vz = 0, spin = 0, size = 0, speed = 0, turn = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    z = std::max(z, std::fabs(s.spatial.position[i].z));
    vz = std::max(vz, std::fabs(s.spatial.velocity[i].z));
    spin = std::max({spin, std::fabs(s.spatial.angular_velocity[i].x), std::fabs(s.spatial.angular_velocity[i].y)});
    size = std::max(size, norm3(s.spatial.position[i]) + s.radius[i]);
    speed = std::max(speed, norm3(s.spatial.velocity[i]));
    turn = std::max(turn, std::fabs(s.spatial.angular_velocity[i].z));
  }
  std::vector<CheckResult> results;
  auto add = [&](const std::string& what, double got, double scale, const std::string& unit) {
    CheckResult r = ctx.result(what + ", " + name, 0, scale > 0 ? got / scale : got, tol, unit, reason);
    r.seconds = run.report.wall_seconds;
    if (s.contacts.empty() || !(turn > 0)) r.failed_precondition = "no contacts, or nothing turned: a trivial plane";
    results.push_back(r);
  };
  add("largest |z| after the run", z, size, "of the scene's size");
  add("largest |v_z|", vz, speed, "of the largest speed");
  add("largest in-plane spin |w_x|, |w_y|", spin, turn, "of the largest spin about z");
  return results;
}

namespace {

// A LAMMPS text dump (write_dump custom): its rows by atom id, the columns named in its ITEM: ATOMS line.
std::map<long, std::map<std::string, double>> read_lammps_dump(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": LAMMPS wrote no such dump");
  std::string line;
  std::vector<std::string> columns;
  std::map<long, std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream names(line.substr(11));
      for (std::string c; names >> c;) columns.push_back(c);
      continue;
    }
    if (columns.empty()) continue;
    std::istringstream values(line);
    std::map<std::string, double> row;
    for (const std::string& c : columns) values >> row[c];
    if (values) rows[static_cast<long>(row["id"])] = row;
  }
  if (rows.empty()) throw InputError(file.string() + ": no atoms in the LAMMPS dump");
  return rows;
}

struct Deviation {
  double position = 0, velocity = 0, spin = 0;  // relative to the scales below
};
Deviation deviation(const dem::Snapshot& s, const std::map<long, std::map<std::string, double>>& dump) {
  double size = 0, speed = 0, rim = 0;
  for (const auto& [id, r] : dump) {
    size = std::max({size, std::fabs(r.at("x")), std::fabs(r.at("y")), std::fabs(r.at("z"))});
    speed = std::max(speed, std::hypot(r.at("vx"), r.at("vy"), r.at("vz")));
  }
  Deviation d;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& r = dump.at(static_cast<long>(i) + 1);
    const Vec3 x{r.at("x"), r.at("y"), r.at("z")}, v{r.at("vx"), r.at("vy"), r.at("vz")},
        w{r.at("omegax"), r.at("omegay"), r.at("omegaz")};
    d.position = std::max(d.position, norm3(s.spatial.position[i] - x));
    d.velocity = std::max(d.velocity, norm3(s.spatial.velocity[i] - v));
    d.spin = std::max(d.spin, s.radius[i] * norm3(s.spatial.angular_velocity[i] - w));  // as a rim speed
    rim = std::max(rim, s.radius[i] * norm3(w));
  }
  d.position /= size;
  d.velocity /= speed;
  d.spin /= std::max(speed, rim);
  return d;
}

}  // namespace

std::vector<CheckResult> lammps_script_agrees(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason"), name = ctx.spec.string("scene");
  const std::filesystem::path script = std::filesystem::absolute(ctx.scenario.relative(ctx.spec.string("script")));
  const dem::SceneSpec scene = dem::read_scene(ctx.scenario.relative(name));
  std::vector<CheckResult> results;
  // lmp in a directory of its own (it writes its dumps where it runs), removed after.
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / ("vacuumatics-lmp-" + std::to_string(::getpid()) + "-" + scene.name);
  std::filesystem::create_directories(work);
  const auto start = std::chrono::steady_clock::now();
  const std::string command =
      "cd '" + work.string() + "' && lmp -in '" + script.string() + "' -log none -screen none > lmp.out 2>&1";
  const int status = std::system(command.c_str());
  const double lmp_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string precondition;
  std::map<long, std::map<std::string, double>> final_state, initial_state;
  if (status != 0) {
    std::ifstream out(work / "lmp.out");
    std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    precondition =
        "lmp failed (exit " + std::to_string(status) + "; Debian's lammps package provides it): " + text.substr(0, 300);
  } else {
    final_state = read_lammps_dump(work / "final.txt");
    if (std::filesystem::exists(work / "initial.txt")) initial_state = read_lammps_dump(work / "initial.txt");
  }
  std::error_code ignored;
  std::filesystem::remove_all(work, ignored);
  // The scene states the same problem: the script's initial spheres, where it writes them, are the scene's.
  double start_deviation = 0;
  for (std::size_t i = 0; i < scene.spheres.size() && !initial_state.empty(); ++i) {
    const auto& r = initial_state.at(static_cast<long>(i) + 1);
    const Sphere& b = scene.spheres[i];
    start_deviation = std::max({start_deviation, norm3(b.centre - Vec3{r.at("x"), r.at("y"), r.at("z")}),
                                std::fabs(b.radius - r.at("radius"))});
  }
  if (!initial_state.empty() && (initial_state.size() != scene.spheres.size() || start_deviation > 1e-12))
    precondition = "the scene's spheres are not the script's (" + std::to_string(initial_state.size()) +
                   " spheres in its initial.txt, the largest difference " + significant(start_deviation) + " mm)";
  std::vector<std::pair<std::string, dem::SceneSpec>> engines = {{"native", scene}};
  if (lammps_engine_built()) engines.push_back({"lammps", scene});
  for (auto& entry : engines) {
    // (a plain name, not a structured binding: clang 14 cannot capture one in the lambda below)
    const std::string engine = entry.first;
    dem::SceneSpec& spec = entry.second;
    spec.engine = engine;
    const SceneRun* run = precondition.empty() ? &ctx.cache.scene(spec) : nullptr;
    const Deviation d = run ? deviation(run->final, final_state) : Deviation{NAN, NAN, NAN};
    auto add = [&](const std::string& what, double got, const std::string& unit) {
      CheckResult r = ctx.result(what + ", our " + engine + " engine against lmp -in " + ctx.spec.string("script"), 0,
                                 got, tol, unit, reason);
      r.seconds = (run ? run->report.wall_seconds : 0) + lmp_seconds;
      if (!precondition.empty()) r.failed_precondition = precondition;
      results.push_back(r);
    };
    add("positions after the run", d.position, "of the largest coordinate");
    add("velocities", d.velocity, "of the largest speed");
    add("angular velocities, as rim speeds r w", d.spin, "of the largest speed");
  }
  return results;
}

}  // namespace vac::verify
