// Checks that run the DEM: against the Newton solve of the same deformed packing, against the rigid
// truss solve (the closed form where the packing is determinate), against printed cells, fit (b), and
// the trade of speed for accuracy. Contacts are matched by their (i, j), never by position in a list.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "dem/figure_keys.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"
#include "verify/fits.hpp"
#include "verify/printed_table.hpp"

namespace vac::verify {
namespace {

// One scene of a DEM scenario, with what every DEM check reads of it.
struct DemCase {
  std::string name;  // as the scenario lists it
  const SceneRun* run = nullptr;
  Packing initial, final;
  std::vector<ContactForce> contacts;  // the DEM's, in (i, j) order
  double skin_radius = 0, pressure = 0;
};

std::vector<std::string> scene_names(const CheckContext& ctx) {
  const io::TomlTable c = ctx.scenario.case_table();
  const std::vector<std::string> names = c.strings("scenes");
  if (names.empty()) c.fail("scenes", "missing: a list of scene files");
  return names;
}

Packing packing_of(const dem::Snapshot& s) {
  Packing p;
  for (std::size_t i = 0; i < s.size(); ++i) p.push_back({s.position[i], s.radius[i]});
  return p;
}

DemCase dem_case(const CheckContext& ctx, const std::string& name) {
  DemCase d;
  d.name = name;
  d.run = &ctx.cache.scene(ctx.scenario.relative(name));
  d.initial = packing_of(d.run->initial);
  d.final = packing_of(d.run->final);
  for (const dem::SnapshotContact& c : d.run->final.contacts) d.contacts.push_back({c.i, c.j, c.normal_force, false});
  const auto radius = d.run->final.scalar("atmospheric_pressure", dem::figure::skin_radius_mm);
  const auto pressure = d.run->final.scalar("atmospheric_pressure", dem::figure::pressure_MPa);
  if (!radius || !pressure)
    throw InputError(ctx.scenario.relative(name).string() + ": the scene has no atmospheric_pressure Model");
  d.skin_radius = *radius;
  d.pressure = *pressure;
  return d;
}

const NetworkSolution& rigid_truss(const CheckContext& ctx, const DemCase& d) {
  return ctx.cache.memo<NetworkSolution>("rigid truss " + d.run->spec.describe(), [&] {
    return solve_linear_network(d.initial, find_contacts(d.initial),
                                skin_prestress_loads(d.initial, d.skin_radius, d.pressure));
  });
}

// The same physics solved statically: Hertz contacts on the deformed packing, by Newton.
const HertzSolution& newton_solve(const CheckContext& ctx, const DemCase& d) {
  return ctx.cache.memo<HertzSolution>("newton " + d.run->spec.describe(), [&] {
    return solve_hertz_network(d.initial, find_contacts(d.initial), d.skin_radius, d.pressure,
                               d.run->spec.material.hertz_law());
  });
}

// The largest |F_n(DEM) - F_n(reference)| over the contacts, relative to the largest reference force.
// Both must hold the same contacts.
double worst_deviation(const DemCase& d, const NetworkSolution& reference, const char* what) {
  std::map<std::pair<std::size_t, std::size_t>, double> dem;
  for (const ContactForce& c : d.contacts) dem[{c.i, c.j}] = c.normal_force;
  if (dem.size() != reference.contacts.size())
    throw InputError(d.name + ": the DEM has " + std::to_string(dem.size()) + " contacts, the " + what + " " +
                     std::to_string(reference.contacts.size()));
  double worst = 0;
  for (const ContactForce& c : reference.contacts) {
    const auto it = dem.find({c.i, c.j});
    if (it == dem.end())
      throw InputError(d.name + ": the " + std::string(what) + " has contact " + std::to_string(c.i) + "-" +
                       std::to_string(c.j) + ", the DEM has not");
    worst = std::max(worst, std::fabs(it->second - c.normal_force) / reference.max_contact_force);
  }
  return worst;
}

double tolerance_of(const CheckContext& ctx) { return ctx.spec.positive("tolerance_relative"); }

std::optional<std::string> not_relaxed(const DemCase& d) {
  if (d.run->report.converged) return std::nullopt;
  return "the DEM did not relax in its step budget";
}

}  // namespace

std::vector<CheckResult> dem_matches_newton_solve(const CheckContext& ctx) {
  const double tol = tolerance_of(ctx);
  const std::string reason = ctx.spec.string("reason");
  std::vector<CheckResult> results;
  for (const std::string& name : scene_names(ctx)) {
    const DemCase d = dem_case(ctx, name);
    const double worst = worst_deviation(d, newton_solve(ctx, d).network, "Newton solve");
    CheckResult r = ctx.result("DEM F_n against the Newton solve of the deformed packing, " + name, 0, worst, tol,
                               "of the largest force", reason);
    r.seconds = d.run->report.wall_seconds;
    r.failed_precondition = not_relaxed(d);
    results.push_back(r);
  }
  return results;
}

std::vector<CheckResult> dem_matches_closed_form(const CheckContext& ctx) {
  const double tol = tolerance_of(ctx);
  const std::string reason = ctx.spec.string("reason");
  std::vector<CheckResult> results;
  io::PlotFigure convergence{ctx.scenario.name + "_dem_convergence",
                             "DEM relaxation: largest unbalanced force / mean contact force",
                             "step",
                             "largest unbalanced force / mean contact force",
                             false,
                             true,
                             {}};
  std::ostringstream md;
  md << "### DEM against the truss solve: " << ctx.scenario.name
     << "\n\n| scene | R_s (mm) | steps | wall (s) | DEM F_n (N/mm) | "
        "rigid truss F_n (N/mm) | max rel. deviation from rigid | max rel. deviation from Newton "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : scene_names(ctx)) {
    const DemCase d = dem_case(ctx, name);
    const NetworkSolution& truss = rigid_truss(ctx, d);
    const double worst_rigid = worst_deviation(d, truss, "packing");
    const double worst_newton = worst_deviation(d, newton_solve(ctx, d).network, "Newton solve");
    // Against the rigid closed form the DEM differs by its compliance: shown with its size, never hidden.
    CheckResult rigid = ctx.result("DEM F_n against the rigid truss solve, " + name, 0, worst_rigid, tol,
                                   "of the largest force", reason);
    if (worst_newton <= tol && d.run->report.converged)
      rigid.explanation =
          "compliance: the Hertz overlaps (E = " + significant(d.run->spec.material.young_modulus_MPa) +
          " MPa) change the covered angles; the Newton solve of the deformed packing explains all of it (" +
          significant(worst_newton, 3) + "), and the deviation falls as E grows (tests/dem)";
    rigid.seconds = d.run->report.wall_seconds;
    results.push_back(rigid);
    double dem_mean = 0, truss_mean = 0;
    for (std::size_t k = 0; k < truss.contacts.size(); ++k) {
      dem_mean += d.contacts[k].normal_force / static_cast<double>(truss.contacts.size());
      truss_mean += truss.contacts[k].normal_force / static_cast<double>(truss.contacts.size());
    }
    convergence.series.push_back({name, d.run->history_step, d.run->history_residual, true, false});
    md << "| " << name << " | " << significant(d.skin_radius) << " | " << d.run->report.steps << " | "
       << significant(d.run->report.wall_seconds, 3) << " | " << significant(dem_mean, 9) << " | "
       << significant(truss_mean, 9) << " | " << significant(worst_rigid, 3) << " | " << significant(worst_newton, 3)
       << " |\n";
  }
  ctx.extras.figures.push_back(convergence);
  ctx.extras.markdown.push_back(md.str());
  return results;
}

// Fit (b): the uniform R_s that explains the DEM's forces on its own final geometry.
std::vector<CheckResult> dem_fit_skin_radius(const CheckContext& ctx) {
  const double tol = tolerance_of(ctx);
  std::vector<CheckResult> results;
  for (const std::string& name : scene_names(ctx)) {
    const DemCase d = dem_case(ctx, name);
    const SkinRadiusFit fit = fit_skin_radius_to_contact_forces(d.final, d.contacts, d.pressure, d.initial[0].radius);
    results.push_back(ctx.result("R_s fitted to the DEM forces, " + name, d.skin_radius, fit.skin_radius,
                                 tol * d.skin_radius, "mm",
                                 "fit (b), " + fit.report.algorithm + ", " + fit.report.stopping_rule +
                                     "; rms residual " + significant(fit.rms_residual, 3) + " N/mm"));
  }
  return results;
}

// The printed F_n of the same R_s, for the scenes that are the printed table's case.
std::vector<CheckResult> dem_matches_printed_cells(const CheckContext& ctx) {
  const io::TomlTable t = ctx.scenario.root.required_table("table");
  const PrintedTable table = read_printed_table(ctx.scenario.relative(t.string("file")));
  const std::vector<std::string> table_scenes = t.strings("scenes");
  if (table_scenes.empty()) t.fail("scenes", "missing: the scenes that are the printed table's case");
  const auto known = known_discrepancies(ctx.scenario);
  std::vector<CheckResult> results;
  for (const std::string& name : table_scenes) {
    const DemCase d = dem_case(ctx, name);
    double dem_mean = 0;
    for (const ContactForce& c : d.contacts) dem_mean += c.normal_force / static_cast<double>(d.contacts.size());
    for (std::size_t col = 0; col < table.column_labels.size(); ++col) {
      if (parse_printed_value(table.column_labels[col]).value != d.skin_radius) continue;
      for (const auto& row : table.rows) {
        if (row.quantity != "F_n") continue;
        CheckResult p = ctx.result("DEM F_n @ R_s = " + table.column_labels[col] + " mm", row.cells[col].value,
                                   dem_mean, row.cells[col].half_unit, "N/mm", "half a unit of the last printed digit");
        p.expected_text = row.cells[col].text;
        if (const KnownDiscrepancy* k = find_declared(known, "F_n", d.skin_radius)) p.declared_cause = k->cause;
        results.push_back(p);
      }
    }
  }
  return results;
}

std::vector<CheckResult> dem_speed_accuracy_trade(const CheckContext& ctx) {
  const io::TomlTable c = ctx.scenario.case_table();
  const std::string generator = c.choice("generator", {"triangle", "hexagon"});
  const double R_p = c.positive("R_p_mm"), P_v = c.positive("P_v_MPa"), R_s = c.positive("R_s_mm");
  const Packing packing = generator == "triangle" ? triangle_packing(R_p) : hexagon_packing(1, R_p);
  const NetworkSolution reference =
      solve_linear_network(packing, find_contacts(packing), skin_prestress_loads(packing, R_s, P_v));
  const io::TomlTable settings = ctx.scenario.root.required_table("settings");
  auto list = [&](const char* key, bool all_even_when_fast = false) {
    std::vector<double> v = settings.numbers(key).value_or(std::vector<double>{});
    if (v.empty()) settings.fail(key, "must be a non-empty array of numbers");
    if (ctx.fast && !all_even_when_fast) v.erase(v.begin() + 1, v.end());  // --fast: the first value of each setting
    return v;
  };
  // The stiffness is the model's accuracy against the rigid closed form, so --fast keeps all of it.
  const std::vector<double> stiffness = list("young_modulus_MPa", true), safety = list("time_step_safety"),
                            tolerance = list("tolerance"), interval = list("update_interval");
  const double requested = ctx.spec.positive("requested_accuracy");
  struct Row {
    double E, safety, tol, interval, error, seconds;
    std::uint64_t steps;
    bool converged;
  };
  std::vector<Row> rows;
  for (double E : stiffness)
    for (double sf : safety)
      for (double tl : tolerance)
        for (double k : interval) {
          dem::SceneSpec scene;
          scene.name = ctx.scenario.name;
          scene.particles = packing;
          scene.material.young_modulus_MPa = E;
          scene.material.restitution = 1;  // no contact dashpot, as the trade has always been measured
          scene.models.push_back(std::make_shared<dem::ContactModelSpec>());
          auto skin = std::make_shared<dem::PressureModelSpec>();
          skin->skin.pressure_MPa = P_v;
          skin->skin.skin_radius_mm = R_s;
          skin->skin.update_interval = static_cast<int>(k);
          scene.models.push_back(skin);
          scene.run.time_step_safety = sf;
          scene.run.tolerance = tl;
          scene.run.threads = 1;
          const SceneRun& run = ctx.cache.scene(scene);
          double err = 0;
          std::map<std::pair<std::size_t, std::size_t>, double> dem;
          for (const dem::SnapshotContact& q : run.final.contacts) dem[{q.i, q.j}] = q.normal_force;
          for (const ContactForce& q : reference.contacts) {
            const auto it = dem.find({q.i, q.j});
            err = it == dem.end() ? INFINITY
                                  : std::max(err, std::fabs(it->second - q.normal_force) / reference.max_contact_force);
          }
          if (dem.size() != reference.contacts.size()) err = INFINITY;
          rows.push_back({E, sf, tl, k, err, run.report.wall_seconds, run.report.steps, run.report.converged});
        }
  const Row* best = nullptr;
  for (const Row& r : rows)
    if (r.converged && r.error <= requested && (!best || r.seconds < best->seconds)) best = &r;
  std::ostringstream md;
  md << "### Speed against accuracy: " << ctx.scenario.name
     << "\n\nError: the largest |F_n(DEM) - F_n(truss)| over the contacts, "
        "relative to the largest truss force. Requested accuracy "
     << significant(requested)
     << ".\n\n| E (MPa) | dt safety | tolerance | "
        "prestress every k steps | steps | wall (s) | error |\n|---|---|---|---|---|---|---|\n";
  std::map<double, io::PlotSeries> by_E;
  for (const Row& r : rows) {
    md << "| " << significant(r.E) << " | " << significant(r.safety) << " | " << significant(r.tol) << " | "
       << significant(r.interval) << " | " << r.steps << " | " << significant(r.seconds, 3) << " | "
       << significant(r.error, 3) << (r.converged ? "" : " (not relaxed)") << " |\n";
    auto& ser = by_E[r.E];
    ser.label = "E = " + significant(r.E) + " MPa";
    ser.lines = false;
    ser.x.push_back(std::max(r.seconds, 1e-6));
    ser.y.push_back(std::max(r.error, 1e-16));
  }
  if (best)
    md << "\nCheapest setting that meets " << significant(requested) << ": E = " << significant(best->E)
       << " MPa, dt safety " << significant(best->safety) << ", tolerance " << significant(best->tol)
       << ", prestress every " << significant(best->interval) << " steps: error " << significant(best->error, 3)
       << " in " << significant(best->seconds, 3) << " s.\n";
  io::PlotFigure fig{ctx.scenario.name + "_trade_off",
                     "DEM error against wall time (" + ctx.scenario.name + ")",
                     "wall time (s)",
                     "error / largest truss force",
                     true,
                     true,
                     {}};
  fig.timing = true;
  for (auto& [E, ser] : by_E) fig.series.push_back(ser);
  ctx.extras.figures.push_back(fig);
  ctx.extras.markdown.push_back(md.str());
  CheckResult cheapest =
      ctx.result("cheapest setting meeting the requested accuracy", 0, best ? best->error : INFINITY, requested,
                 "of the largest force",
                 best ? "E = " + significant(best->E) + " MPa, dt safety " + significant(best->safety) +
                            ", tolerance " + significant(best->tol) + ", prestress every " +
                            significant(best->interval) + " steps, " + significant(best->seconds, 3) + " s"
                      : "no setting reached the requested accuracy");
  cheapest.timing = true;
  return {cheapest};
}

}  // namespace vac::verify
