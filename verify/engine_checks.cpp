// The two engines on the same scenes: our native DEM and LAMMPS (the contacts and the integration in
// LAMMPS, our Models in its callback). Where both model the same physics the relaxed states must agree
// to what the relaxation resolves: the contact forces, pair by pair, the prestress and the skin.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/engine.hpp"
#include "dem/figure_keys.hpp"
#include "dem/scene_reader.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"

namespace vac::verify {
namespace {

bool lammps_built() {
  const std::vector<std::string> names = dem::engine_names();
  return std::find(names.begin(), names.end(), "lammps") != names.end();
}

// The largest |a - b| over the contacts, of the largest |F_n| of a; NaN when the contact sets differ.
double worst_contact_deviation(const dem::Snapshot& a, const dem::Snapshot& b, std::string& mismatch) {
  if (a.contacts.size() != b.contacts.size()) {
    mismatch = std::to_string(a.contacts.size()) + " contacts against " + std::to_string(b.contacts.size());
    return NAN;
  }
  double largest = 0, worst = 0;
  for (const dem::SnapshotContact& c : a.contacts) largest = std::max(largest, std::fabs(c.normal_force));
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    const dem::SnapshotContact &p = a.contacts[k], &q = b.contacts[k];
    if (p.i != q.i || p.j != q.j) {
      mismatch = "contact " + std::to_string(k) + " is (" + std::to_string(p.i) + ", " + std::to_string(p.j) +
                 ") against (" + std::to_string(q.i) + ", " + std::to_string(q.j) + ")";
      return NAN;
    }
    worst = std::max({worst, std::fabs(p.normal_force - q.normal_force), norm(p.force_on_j - q.force_on_j)});
  }
  return largest > 0 ? worst / largest : worst;
}

double worst_vector_deviation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double largest = 0, worst = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    largest = std::max(largest, norm(a[i])), worst = std::max(worst, norm(a[i] - b[i]));
  return largest > 0 ? worst / largest : worst;
}

}  // namespace

std::vector<CheckResult> engines_agree(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  const io::TomlTable c = ctx.scenario.case_table();
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### The native engine against LAMMPS: " << ctx.scenario.name
     << "\n\n| scene | particles | contacts | friction | steps (native, LAMMPS) | wall s (native, LAMMPS) | contact "
        "forces | "
        "prestress | skin radius |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : c.strings("scenes")) {
    dem::SceneSpec native = dem::read_scene(ctx.scenario.relative(name));
    if (ctx.fast && native.particles.size() > 20) continue;  // --fast: the triangles and the hexagon
    if (!lammps_built()) {
      CheckResult r = ctx.result("contact forces, LAMMPS against native, " + name, 0, NAN, tol,
                                 "of the largest contact force", reason);
      r.failed_precondition =
          "this build has no LAMMPS engine (Debian's liblammps-dev was not found when it was configured)";
      results.push_back(r);
      continue;
    }
    dem::SceneSpec lammps = native;
    native.engine = "native";
    lammps.engine = "lammps";
    const SceneRun& a = ctx.cache.scene(native);
    const SceneRun& b = ctx.cache.scene(lammps);
    std::string mismatch;
    const double contacts = worst_contact_deviation(a.final, b.final, mismatch);
    const double prestress = worst_vector_deviation(a.final.prestress(), b.final.prestress());
    const double rs_a = a.final.scalar("atmospheric_pressure", dem::figure::skin_radius_mm).value_or(NAN);
    const double rs_b = b.final.scalar("atmospheric_pressure", dem::figure::skin_radius_mm).value_or(NAN);
    const double skin = std::fabs(rs_a - rs_b) / std::fabs(rs_a);
    std::string not_relaxed;
    if (!a.report.converged)
      not_relaxed = "the native run did not relax in " + std::to_string(a.report.steps) + " steps";
    if (!b.report.converged)
      not_relaxed = "the LAMMPS run did not relax in " + std::to_string(b.report.steps) + " steps";
    auto add = [&](const std::string& what, double got, const std::string& unit) {
      CheckResult r = ctx.result(what + ", LAMMPS against native, " + name, 0, got, tol, unit, reason);
      r.seconds = a.report.wall_seconds + b.report.wall_seconds;
      if (!not_relaxed.empty()) r.failed_precondition = not_relaxed;
      if (!mismatch.empty()) r.failed_precondition = "the contact networks differ: " + mismatch;
      results.push_back(r);
    };
    add("contact forces (normal and tangential, pair by pair)", contacts, "of the largest contact force");
    add("prestress forces", prestress, "of the largest prestress force");
    add("skin radius", skin, "relative");
    md << "| " << name << " | " << a.final.size() << " | " << a.final.contacts.size() << " | "
       << significant(native.material.friction) << " | " << a.report.steps << ", " << b.report.steps << " | "
       << significant(a.report.wall_seconds, 3) << ", " << significant(b.report.wall_seconds, 3) << " | "
       << significant(contacts, 3) << " | " << significant(prestress, 3) << " | " << significant(skin, 3) << " |\n";
  }
  ctx.extras.markdown.push_back(md.str());
  return results;
}

}  // namespace vac::verify
