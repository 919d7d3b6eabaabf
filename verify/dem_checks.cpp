// Checks that run the DEM: against the truss solve (the closed form where the packing is determinate),
// against printed cells, fit (b), and the trade of speed for accuracy.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "analytic/edge_particle.hpp"
#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "dem/contact_model.hpp"
#include "dem/pressure_model.hpp"
#include "dem/scene.hpp"
#include "io/toml_reader.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"
#include "verify/fits.hpp"
#include "verify/printed_table.hpp"

namespace vac::verify {
namespace {

struct DemRun {
  Packing initial, final;
  std::vector<ContactForce> contacts;  // the DEM's, in (i, j) order
  double skin_radius = 0, pressure = 0, seconds = 0;
  std::uint64_t steps = 0;
  bool converged = false;
  std::vector<double> history_step, history_residual;
};

DemRun run_scene(const std::filesystem::path& file) {
  dem::Scene scene;
  try {
    scene = dem::load_scene(file);
  } catch (const io::TomlError& e) {
    throw ScenarioError(e.what());
  }
  DemRun out;
  for (std::size_t i = 0; i < scene.world.particles.size(); ++i)
    out.initial.push_back({scene.world.particles.position[i], scene.world.particles.radius[i]});
  for (const auto& m : scene.models)
    if (const auto* p = dynamic_cast<const dem::PressureModel*>(m.get()))
      out.skin_radius = p->parameters().skin_radius_mm, out.pressure = p->parameters().pressure_MPa;
  if (out.skin_radius == 0) throw ScenarioError(file.string() + ": the scene has no atmospheric_pressure Model");
  dem::Simulation sim(std::move(scene.world), std::move(scene.models), scene.controls,
                      scene.has_contact_model ? &scene.contact_law : nullptr);
  const dem::RunReport report = sim.run([&](const dem::Simulation& s) {
    if (s.world().step % s.controls().residual_interval == 0) {
      out.history_step.push_back(static_cast<double>(s.world().step));
      out.history_residual.push_back(s.residual().max_relative);
    }
  });
  out.seconds = report.wall_seconds;
  out.steps = report.steps;
  out.converged = report.converged;
  const auto& p = sim.world().particles;
  for (std::size_t i = 0; i < p.size(); ++i) out.final.push_back({p.position[i], p.radius[i]});
  for (const auto& c : sim.world().contacts.pairs()) out.contacts.push_back({c.i, c.j, c.normal_force, false});
  return out;
}

double tolerance_of(const Scenario& s, const toml::table& spec) { return s.number(spec, "tolerance_relative", "checks.tolerance_relative"); }

}  // namespace

std::vector<CheckResult> dem_matches_closed_form(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  const toml::table& c = s.table(s.document, "case", "case");
  const toml::array* scenes = c["scenes"].as_array();
  if (!scenes) s.fail(c, "case.scenes", "missing: a list of scene files");
  const double tol = tolerance_of(s, spec), fit_tol = s.number(spec, "fit_tolerance_relative", "checks.fit_tolerance_relative");
  const std::string reason = s.string(spec, "reason", "checks.reason");
  std::optional<PrintedTable> table;
  std::vector<std::string> table_scenes;  // the scenes that are the printed table's case
  if (s.document.get("table")) {
    const toml::table& t = s.table(s.document, "table", "table");
    table = read_printed_table(s.file.parent_path() / s.string(t, "file", "table.file"));
    if (const toml::array* a = t["scenes"].as_array())
      for (const toml::node& n : *a)
        if (auto v = n.value<std::string>()) table_scenes.push_back(*v);
  }
  const auto known = known_discrepancies(s);
  std::vector<CheckResult> results;
  io::PlotFigure convergence{s.name + "_dem_convergence", "DEM relaxation: largest unbalanced force / mean contact force",
                             "step", "residual", false, true, {}};
  std::ostringstream md;
  md << "### DEM against the truss solve: " << s.name << "\n\n| scene | R_s (mm) | steps | wall (s) | DEM F_n (N/mm) | rigid truss F_n "
        "(N/mm) | max rel. deviation from rigid | fitted R_s (mm) |\n|---|---|---|---|---|---|---|---|\n";
  for (const toml::node& n : *scenes) {
    const auto name = n.value<std::string>();
    if (!name) s.fail(n, "case.scenes", "each scene is a file name");
    const DemRun run = run_scene(s.file.parent_path() / *name);
    const NetworkSolution truss =
        solve_linear_network(run.initial, find_contacts(run.initial), skin_prestress_loads(run.initial, run.skin_radius, run.pressure));
    if (run.contacts.size() != truss.contacts.size())
      throw ScenarioError(*name + ": the DEM has " + std::to_string(run.contacts.size()) + " contacts, the packing " +
                          std::to_string(truss.contacts.size()));
    // The same physics solved statically: Hertz contacts on the deformed packing, by Newton.
    dem::Scene again = dem::load_scene(s.file.parent_path() / *name);
    const HertzSolution newton = solve_hertz_network(run.initial, find_contacts(run.initial), run.skin_radius, run.pressure,
                                                     again.contact_law.hertz);
    double worst_rigid = 0, worst_newton = 0, dem_mean = 0, truss_mean = 0;
    for (std::size_t k = 0; k < truss.contacts.size(); ++k) {
      worst_rigid = std::max(worst_rigid, std::fabs(run.contacts[k].normal_force - truss.contacts[k].normal_force) / truss.max_contact_force);
      worst_newton = std::max(worst_newton, std::fabs(run.contacts[k].normal_force - newton.network.contacts[k].normal_force) /
                                                newton.network.max_contact_force);
      dem_mean += run.contacts[k].normal_force / static_cast<double>(truss.contacts.size());
      truss_mean += truss.contacts[k].normal_force / static_cast<double>(truss.contacts.size());
    }
    const double worst = worst_rigid;
    CheckResult r = make_result(s.name, "dem_matches_newton_solve", "DEM F_n against the Newton solve of the deformed packing, " + *name,
                                0, worst_newton, tol, "of the largest force", reason);
    r.seconds = run.seconds;
    if (!run.converged) r.outcome = Outcome::fail, r.note = "the DEM did not relax in its step budget";
    results.push_back(r);
    // Against the rigid closed form the DEM differs by its compliance: shown with its size, never hidden.
    CheckResult rigid = make_result(s.name, "dem_matches_closed_form", "DEM F_n against the rigid truss solve, " + *name, 0,
                                    worst_rigid, tol, "of the largest force", reason);
    if (rigid.outcome == Outcome::fail && r.outcome == Outcome::pass) {
      rigid.outcome = Outcome::known_discrepancy;
      rigid.note = "compliance: the Hertz overlaps (E = " + fmt(again.contact_law.hertz.young_modulus_MPa) +
                   " MPa) change the covered angles; the Newton solve of the deformed packing explains all of it (" +
                   fmt(worst_newton, 3) + "), and the deviation falls as E grows (tests/dem)";
    }
    results.push_back(rigid);
    // Fit (b): the uniform R_s that explains the DEM's forces on its own final geometry.
    const SkinRadiusFit fit = fit_skin_radius_to_contact_forces(run.final, run.contacts, run.pressure, run.initial[0].radius);
    CheckResult f = make_result(s.name, "dem_fit_skin_radius", "R_s fitted to the DEM forces, " + *name, run.skin_radius,
                                fit.skin_radius, fit_tol * run.skin_radius, "mm",
                                "fit (b), " + fit.report.algorithm + ", " + fit.report.stopping_rule + "; rms residual " +
                                    fmt(fit.rms_residual, 3) + " N/mm");
    results.push_back(f);
    // The printed F_n of the same R_s, when the scenario names a table.
    if (table && std::find(table_scenes.begin(), table_scenes.end(), *name) != table_scenes.end()) {
      for (std::size_t col = 0; col < table->column_labels.size(); ++col) {
        if (parse_printed_value(table->column_labels[col]).value != run.skin_radius) continue;
        for (const auto& row : table->rows) {
          if (row.quantity != "F_n") continue;
          CheckResult p = make_result(s.name, "dem_matches_printed_cells", "DEM F_n @ R_s = " + table->column_labels[col] + " mm",
                                      row.cells[col].value, dem_mean, row.cells[col].half_unit, "N/mm",
                                      "half a unit of the last printed digit");
          p.expected_text = row.cells[col].text;
          const KnownDiscrepancy* declared = nullptr;
          for (const auto& k : known)
            if (k.quantity == "F_n" && k.skin_radius_mm == run.skin_radius) declared = &k;
          judge(p, declared);
          results.push_back(p);
        }
      }
    }
    convergence.series.push_back({*name, run.history_step, run.history_residual, true, false});
    md << "| " << *name << " | " << fmt(run.skin_radius) << " | " << run.steps << " | " << fmt(run.seconds, 3) << " | "
       << fmt(dem_mean, 9) << " | " << fmt(truss_mean, 9) << " | " << fmt(worst, 3) << " | " << fmt(fit.skin_radius, 10) << " |\n";
  }
  extras.figures.push_back(convergence);
  extras.markdown.push_back(md.str());
  return results;
}

std::vector<CheckResult> dem_speed_accuracy_trade(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  const toml::table& c = s.table(s.document, "case", "case");
  const std::string generator = s.string(c, "generator", "case.generator");
  const double R_p = s.number(c, "R_p_mm", "case.R_p_mm"), P_v = s.number(c, "P_v_MPa", "case.P_v_MPa");
  const double R_s = s.number(c, "R_s_mm", "case.R_s_mm");
  const Packing packing = generator == "triangle" ? triangle_packing(R_p) : generator == "hexagon" ? hexagon_packing(1, R_p)
                          : (s.fail(*c.get("generator"), "case.generator", "must be triangle or hexagon"), Packing{});
  const NetworkSolution reference = solve_linear_network(packing, find_contacts(packing), skin_prestress_loads(packing, R_s, P_v));
  const toml::table& settings = s.table(s.document, "settings", "settings");
  auto list = [&](const char* key, bool all_even_when_fast = false) {
    std::vector<double> v;
    const toml::array* a = settings[key].as_array();
    if (!a || a->empty()) s.fail(settings, std::string("settings.") + key, "must be a non-empty array of numbers");
    for (const toml::node& n : *a) {
      const auto x = n.value<double>();
      if (!x) s.fail(n, std::string("settings.") + key, "must hold numbers");
      v.push_back(*x);
    }
    if (extras.fast && !all_even_when_fast) v.resize(1);  // --fast: the first value of each numerical setting
    return v;
  };
  // The stiffness is the model's accuracy against the rigid closed form, so --fast keeps all of it.
  std::vector<double> stiffness = list("young_modulus_MPa", true), safety = list("time_step_safety"),
                      tolerance = list("tolerance"), interval = list("update_interval");
  const double requested = s.number(spec, "requested_accuracy", "checks.requested_accuracy");
  struct Row { double E, safety, tol, interval, error, seconds; std::uint64_t steps; bool converged; };
  std::vector<Row> rows;
  for (double E : stiffness)
    for (double sf : safety)
      for (double tl : tolerance)
        for (double k : interval) {
          dem::World w;
          for (const Disk& d : packing) w.particles.add(d.centre, d.radius, 1000e-12);
          dem::ContactLawParameters law;
          law.hertz.young_modulus_MPa = E;
          std::vector<std::unique_ptr<dem::Model>> models;
          models.push_back(std::make_unique<dem::ContactModel>(law));
          dem::PressureModelParameters pp;
          pp.pressure_MPa = P_v;
          pp.skin_radius_mm = R_s;
          pp.update_interval = static_cast<int>(k);
          models.push_back(std::make_unique<dem::PressureModel>(pp));
          dem::RunControls rc;
          rc.time_step_safety = sf;
          rc.tolerance = tl;
          rc.threads = 1;
          dem::Simulation sim(std::move(w), std::move(models), rc, &law);
          const dem::RunReport rep = sim.run();
          double err = 0;
          const auto& pairs = sim.world().contacts.pairs();
          for (std::size_t q = 0; q < reference.contacts.size() && q < pairs.size(); ++q)
            err = std::max(err, std::fabs(pairs[q].normal_force - reference.contacts[q].normal_force) / reference.max_contact_force);
          if (pairs.size() != reference.contacts.size()) err = INFINITY;
          rows.push_back({E, sf, tl, k, err, rep.wall_seconds, rep.steps, rep.converged});
        }
  const Row* best = nullptr;
  for (const Row& r : rows)
    if (r.converged && r.error <= requested && (!best || r.seconds < best->seconds)) best = &r;
  std::ostringstream md;
  md << "### Speed against accuracy: " << s.name << "\n\nError: the largest |F_n(DEM) - F_n(truss)| over the contacts, "
        "relative to the largest truss force. Requested accuracy " << fmt(requested) << ".\n\n| E (MPa) | dt safety | tolerance | "
        "prestress every k steps | steps | wall (s) | error |\n|---|---|---|---|---|---|---|\n";
  std::map<double, io::PlotSeries> by_E;
  for (const Row& r : rows) {
    md << "| " << fmt(r.E) << " | " << fmt(r.safety) << " | " << fmt(r.tol) << " | " << fmt(r.interval) << " | " << r.steps
       << " | " << fmt(r.seconds, 3) << " | " << fmt(r.error, 3) << (r.converged ? "" : " (not relaxed)") << " |\n";
    auto& ser = by_E[r.E];
    ser.label = "E = " + fmt(r.E) + " MPa";
    ser.lines = false;
    ser.x.push_back(std::max(r.seconds, 1e-6));
    ser.y.push_back(std::max(r.error, 1e-16));
  }
  if (best)
    md << "\nCheapest setting that meets " << fmt(requested) << ": E = " << fmt(best->E) << " MPa, dt safety " << fmt(best->safety)
       << ", tolerance " << fmt(best->tol) << ", prestress every " << fmt(best->interval) << " steps: error " << fmt(best->error, 3)
       << " in " << fmt(best->seconds, 3) << " s.\n";
  io::PlotFigure fig{s.name + "_trade_off", "DEM error against wall time (" + s.name + ")", "wall time (s)",
                     "error / largest truss force", true, true, {}};
  for (auto& [E, ser] : by_E) fig.series.push_back(ser);
  extras.figures.push_back(fig);
  extras.markdown.push_back(md.str());
  CheckResult r = make_result(s.name, "dem_speed_accuracy_trade", "cheapest setting meeting the requested accuracy", requested,
                              best ? best->error : INFINITY, requested, "of the largest force",
                              best ? "E = " + fmt(best->E) + " MPa, dt safety " + fmt(best->safety) + ", tolerance " +
                                         fmt(best->tol) + ", prestress every " + fmt(best->interval) + " steps, " +
                                         fmt(best->seconds, 3) + " s"
                                   : "no setting reached the requested accuracy");
  r.outcome = best ? Outcome::pass : Outcome::fail;
  r.expected = 0;
  return {r};
}

}  // namespace vac::verify
