#include "verify/checks.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "analytic/edge_particle.hpp"
#include "analytic/input_error.hpp"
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
    throw ScenarioError(s.file.string() + ": table line " + std::to_string(line) + ": unknown quantity '" + quantity +
                        "' (known: " + table_quantity_names + ")");
  return table_quantity(r, quantity);
}

// Table cells of a regular edge particle, one column per skin radius, against the closed forms.
std::vector<CheckResult> printed_cells_match_closed_form(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  const toml::table& c = s.table(s.document, "case", "case");
  const double R_p = s.number(c, "R_p_mm", "case.R_p_mm");
  const double P_v = s.number(c, "P_v_MPa", "case.P_v_MPa");
  const double gamma = s.number(c, "gamma_deg", "case.gamma_deg") * std::numbers::pi / 180.0;
  const toml::table& t = s.table(s.document, "table", "table");
  const PrintedTable table = read_printed_table(s.file.parent_path() / s.string(t, "file", "table.file"));
  const std::string reason = spec.get("tolerance") ? s.string(spec, "tolerance", "checks.tolerance") : "";

  const std::vector<KnownDiscrepancy> known = known_discrepancies(s);

  // The force plot: the closed forms over R_s, with the printed cells on top.
  {
    io::PlotFigure f{s.name + "_forces", s.name + ": prestress forces against the skin radius (closed form; dots: as printed)",
                     "R_s (mm)", "force (N/mm)", true, false, {}};
    for (const char* q : {"F_v;dir", "F_v;indir", "F_n"}) {
      io::PlotSeries line{std::string(q) + " closed form", {}, {}, true, false};
      for (double rs = 1; rs <= 1000 * (1 + 1e-9); rs *= std::pow(10.0, 0.05)) {
        line.x.push_back(rs);
        line.y.push_back(regular_quantity(evaluate_regular_edge_particle(R_p, gamma, rs, P_v), q, s, 0));
      }
      io::PlotSeries dots{std::string(q) + " printed", {}, {}, false, true};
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
      throw ScenarioError(s.file.string() + ": table column '" + table.column_labels[col] + "' is not a skin radius");
    }
    const auto start = std::chrono::steady_clock::now();
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, gamma, R_s, P_v);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& row : table.rows) {
      const PrintedValue& cell = row.cells[col];
      CheckResult res;
      res.scenario = s.name;
      res.check = "printed_cells_match_closed_form";
      res.item = row.quantity + " @ R_s = " + table.column_labels[col] + " mm";
      res.expected = cell.value;
      res.expected_text = cell.text;
      res.got = regular_quantity(r, row.quantity, s, row.line);
      res.tolerance = cell.symbolic ? symbolic_tolerance : cell.half_unit;
      res.unit = row.unit;
      res.seconds = seconds;
      res.note = reason;
      const KnownDiscrepancy* declared = nullptr;
      for (const auto& k : known)
        if (k.quantity == row.quantity && k.skin_radius_mm == R_s) declared = &k;
      judge(res, declared);
      results.push_back(res);
    }
  }
  return results;
}

}  // namespace

const std::map<std::string, CheckFunction>& check_registry() {
  static const std::map<std::string, CheckFunction> registry = {
      {"printed_cells_match_closed_form", printed_cells_match_closed_form},
      {"table_row_fits", table_row_fits},
      {"membrane_fit_uniform", membrane_fit_uniform},
      {"dem_matches_closed_form", dem_matches_closed_form},
      {"dem_speed_accuracy_trade", dem_speed_accuracy_trade},
      {"beam_linear_small_loads", beam_linear_small_loads},
      {"beam_opening_tensile_midspan", beam_opening_tensile_midspan},
      {"beam_skin_modes", beam_skin_modes},
      {"beam_sweep", beam_sweep},
  };
  return registry;
}

}  // namespace vac::verify
