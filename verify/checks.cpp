#include "verify/checks.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "analytic/edge_particle.hpp"
#include "core/input_error.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"
#include "verify/printed_table.hpp"
#include "verify/table_quantities.hpp"

namespace vac::verify {
namespace {

// Cells printed as a symbol are exact; 1e-12 is far above the closed form's own error (< 1e-15).
constexpr double symbolic_tolerance = 1e-12;

double regular_quantity(const RegularEdgeForces& r, const std::string& quantity, const Scenario& s, int line) {
  if (!is_table_quantity(quantity))
    throw InputError(s.file.string() + ": table line " + std::to_string(line) + ": unknown quantity '" + quantity +
                     "' (known: " + table_quantity_names + ")");
  return table_quantity(r, quantity);
}

}  // namespace

// Table cells of a regular edge particle, one column per skin radius, against the closed forms.
std::vector<CheckResult> printed_cells_match_closed_form(const CheckContext& ctx) {
  const Scenario& s = ctx.scenario;
  const io::TomlTable c = s.case_table();
  const double R_p = c.positive("R_p_mm");
  const double P_v = c.positive("P_v_MPa");
  const double gamma = c.positive("gamma_deg") * std::numbers::pi / 180.0;
  const PrintedTable table = read_printed_table(s.relative(s.root.required_table("table").string("file")));
  const std::string reason = ctx.spec.string("tolerance", "");
  ReportExtras& extras = ctx.extras;

  const std::vector<KnownDiscrepancy> known = known_discrepancies(s);

  // The force plot: the closed forms over R_s, with the printed cells on top.
  {
    io::PlotFigure f{s.name + "_forces",
                     s.name + ": prestress forces against the skin radius (closed form; dots: as printed)",
                     "R_s (mm)",
                     "force (N/mm)",
                     true,
                     false,
                     {}};
    for (const char* q : {"F_v;dir", "F_v;indir", "F_n"}) {
      io::PlotSeries line{std::string(q) + " closed form", {}, {}, true, false, q};
      for (double rs = 1; rs <= 1000 * (1 + 1e-9); rs *= std::pow(10.0, 0.05)) {
        line.x.push_back(rs);
        line.y.push_back(regular_quantity(evaluate_regular_edge_particle(R_p, gamma, rs, P_v), q, s, 0));
      }
      io::PlotSeries dots{std::string(q) + " printed", {}, {}, false, true, q};
      for (const auto& row : table.rows)
        if (row.quantity == q)
          for (std::size_t col = 0; col < table.column_labels.size(); ++col) {
            dots.x.push_back(parse_printed_value(table.column_labels[col]).value);
            dots.y.push_back(row.cells[col].value);
          }
      f.series.push_back(line);
      if (!dots.x.empty()) f.series.push_back(dots);
    }
    extras.figures.push_back(f);
  }
  std::vector<CheckResult> results;
  for (std::size_t col = 0; col < table.column_labels.size(); ++col) {
    double R_s = 0;
    try {
      R_s = parse_printed_value(table.column_labels[col]).value;
    } catch (const std::invalid_argument& e) {
      throw InputError(s.file.string() + ": table column '" + table.column_labels[col] + "' is not a skin radius");
    }
    const auto start = std::chrono::steady_clock::now();
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, gamma, R_s, P_v);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& row : table.rows) {
      const PrintedValue& cell = row.cells[col];
      CheckResult res = ctx.result(row.quantity + " @ R_s = " + table.column_labels[col] + " mm", cell.value,
                                   regular_quantity(r, row.quantity, s, row.line),
                                   cell.symbolic ? symbolic_tolerance : cell.half_unit, row.unit, reason);
      res.expected_text = cell.text;
      res.seconds = seconds;
      if (const KnownDiscrepancy* k = find_declared(known, row.quantity, R_s)) res.declared_cause = k->cause;
      results.push_back(res);
    }
  }
  return results;
}

const std::map<std::string, CheckType>& check_registry() {
  // Each check with the keys it reads: of its own [[checks]] entry, and of [case], [table], [settings].
  static const std::vector<std::string_view> dem_case = {"scenes"};
  static const std::map<std::string, CheckType> registry = {
      {"printed_cells_match_closed_form",
       {printed_cells_match_closed_form, {"tolerance"}, {"R_p_mm", "P_v_MPa", "gamma_deg"}, {"file"}, {}}},
      {"table_row_fits", {table_row_fits, {}, {"R_p_mm", "P_v_MPa", "gamma_deg"}, {"file"}, {}}},
      {"membrane_fit_uniform",
       {membrane_fit_uniform, {"tolerance_relative", "reason"}, {"packing", "skin_radius_mm"}, {}, {}}},
      {"dem_matches_newton_solve", {dem_matches_newton_solve, {"tolerance_relative", "reason"}, dem_case, {}, {}}},
      {"dem_matches_closed_form", {dem_matches_closed_form, {"tolerance_relative", "reason"}, dem_case, {}, {}}},
      {"dem_fit_skin_radius", {dem_fit_skin_radius, {"tolerance_relative", "reason"}, dem_case, {}, {}}},
      {"dem_matches_printed_cells", {dem_matches_printed_cells, {}, dem_case, {"file", "scenes"}, {}}},
      {"dem_speed_accuracy_trade",
       {dem_speed_accuracy_trade,
        {"requested_accuracy"},
        {"generator", "R_p_mm", "P_v_MPa", "R_s_mm"},
        {},
        {"young_modulus_MPa", "time_step_safety", "tolerance", "update_interval"}}},
      {"dem_free_cluster_balances", {dem_free_cluster_balances, {"tolerance_relative", "reason"}, dem_case, {}, {}}},
      {"engines_agree", {engines_agree, {"tolerance_relative", "reason"}, dem_case, {}, {}}},
      {"beam_linear_small_loads", {beam_linear_small_loads, {"scene", "tolerance_relative"}, {}, {}, {}}},
      {"beam_opening_tensile_midspan", {beam_opening_tensile_midspan, {"scene"}, {}, {}, {}}},
      {"beam_skin_modes", {beam_skin_modes, {"inextensible_scene", "elastic_scene", "tolerance_relative"}, {}, {}, {}}},
      {"beam_sweep",
       {beam_sweep,
        {"scene", "pressure_MPa", "radius_mm", "axial_stiffness_N_per_mm", "rest_length_fraction", "friction"},
        {},
        {},
        {}}},
      {"bead_chain_young_laplace", {bead_chain_young_laplace, {"tolerance_relative", "reason"}, {"scenes"}, {}, {}}},
      {"bead_chain_wrapped_disk",
       {bead_chain_wrapped_disk, {"scene", "tolerance_relative", "net_force_tolerance", "reason"}, {}, {}, {}}},
      {"bead_chain_converges_to_apm",
       {bead_chain_converges_to_apm,
        {"tolerance_relative", "order_min", "reason"},
        {"scenes", "bead_fractions"},
        {},
        {}}},
      {"bead_chain_beam_bending",
       {bead_chain_beam_bending,
        {},
        {"bead_chain_scene", "apm_scenes", "skin_friction", "axial_stiffness_N_per_mm"},
        {},
        {}}},
      {"hertz_sphere_pair", {hertz_sphere_pair, {"tolerance_relative", "reason"}, {}, {}, {}}},
      {"statics_closed_form",
       {statics_closed_form, {"scene", "closed_form", "tolerance_relative", "reason"}, {}, {}, {}}},
      {"momentum_conserved", {momentum_conserved, {"scene", "tolerance_relative", "reason"}, {}, {}, {}}},
      {"stays_in_plane", {stays_in_plane, {"scene", "tolerance_relative", "reason"}, {}, {}, {}}},
      {"lammps_script_agrees", {lammps_script_agrees, {"script", "scene", "tolerance_relative", "reason"}, {}, {}, {}}},
  };
  return registry;
}

}  // namespace vac::verify
