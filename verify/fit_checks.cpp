// Checks built on the NLopt fits (a) and (c).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "io/disk_csv.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"
#include "verify/fits.hpp"
#include "verify/printed_table.hpp"

namespace vac::verify {

// Fit (a): every column of the printed table, R_s and gamma recovered from its row of cells.
std::vector<CheckResult> table_row_fits(const CheckContext& ctx) {
  const Scenario& s = ctx.scenario;
  ReportExtras& extras = ctx.extras;
  const io::TomlTable c = s.case_table();
  const double R_p = c.positive("R_p_mm"), P_v = c.positive("P_v_MPa");
  const double gamma_deg = c.positive("gamma_deg");
  const PrintedTable table = read_printed_table(s.relative(s.root.required_table("table").string("file")));
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### Fit (a): R_s and γ from each printed column of " << s.name << "\n\n";
  io::PlotFigure residuals{s.name + "_fit_residuals",
                           "Fit (a): residuals of each printed cell, in half units of its last digit",
                           "column (R_s as printed, mm)",
                           "(model - printed) / half unit",
                           false,
                           false,
                           {}};
  std::map<std::string, io::PlotSeries> series;
  for (std::size_t col = 0; col < table.column_labels.size(); ++col) {
    std::map<std::string, PrintedValue> row;
    for (const auto& r : table.rows) row[r.quantity] = r.cells[col];
    const auto start = std::chrono::steady_clock::now();
    const TableRowFit fit = fit_table_row(R_p, P_v, row);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rs_true = parse_printed_value(table.column_labels[col]).value;
    const std::string why =
        "within the rounding bound: the linearised fit's worst case over every printed cell moving "
        "anywhere in its half-unit band (1 sigma = ";
    CheckResult a = ctx.result("R_s fitted to column " + table.column_labels[col], rs_true, fit.skin_radius,
                               fit.bound_skin_radius, "mm", why + significant(fit.sigma_skin_radius, 3) + " mm)");
    CheckResult b = ctx.result("gamma fitted to column " + table.column_labels[col], gamma_deg,
                               fit.gamma * 180 / std::numbers::pi, fit.bound_gamma * 180 / std::numbers::pi, "deg",
                               why + significant(fit.sigma_gamma * 180 / std::numbers::pi, 3) + " deg)");
    a.seconds = b.seconds = seconds;
    results.push_back(a);
    results.push_back(b);
    md << "- column R_s = " << table.column_labels[col] << " mm: R_s = " << significant(fit.skin_radius, 8) << " ± "
       << significant(fit.sigma_skin_radius, 3) << " mm (rounding bound " << significant(fit.bound_skin_radius, 3)
       << "), γ = " << significant(fit.gamma * 180 / std::numbers::pi, 8) << " ± "
       << significant(fit.sigma_gamma * 180 / std::numbers::pi, 3) << "° (bound "
       << significant(fit.bound_gamma * 180 / std::numbers::pi, 3) << "°); " << fit.report.evaluations
       << " evaluations; residuals:";
    for (const auto& [q, r] : fit.residual) {
      md << ' ' << q << ' ' << significant(r, 3);
      const double half = row.at(q).symbolic ? 0 : row.at(q).half_unit;
      if (half > 0) {
        series[q].label = q;
        series[q].x.push_back(rs_true);
        series[q].y.push_back(r / half);
        series[q].lines = false;
      }
    }
    md << "\n";
    if (col == 0)
      md << "  Algorithm: " << fit.report.algorithm << "; stopping rule: " << fit.report.stopping_rule << ".\n";
  }
  for (auto& [q, ser] : series) residuals.series.push_back(ser);
  residuals.log_x = true;
  extras.figures.push_back(residuals);
  extras.markdown.push_back(md.str());
  return results;
}

// Fit (c): per-gap radii of least enclosed area at a fixed skin length must come out uniform and equal
// to the constant-length root find.
std::vector<CheckResult> membrane_fit_uniform(const CheckContext& ctx) {
  const Scenario& s = ctx.scenario;
  const io::TomlTable c = s.case_table();
  const Packing disks = read_disks_csv(s.relative(c.string("packing")));
  const double base = c.positive("skin_radius_mm");
  const double tolerance = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  const double L = skin_length(disks, base);
  const SkinTopology topology = trace_skin(disks, base);
  std::vector<double> start(topology.gap_count());
  for (std::size_t k = 0; k < start.size(); ++k) start[k] = base * (1 + 0.1 * std::sin(static_cast<double>(k) + 1.0));
  const auto t0 = std::chrono::steady_clock::now();
  const MembraneFit fit = fit_membrane_radii(disks, base, L, start);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto [lo, hi] = std::minmax_element(fit.radii.begin(), fit.radii.end());
  double mean = 0;
  for (double r : fit.radii) mean += r / static_cast<double>(fit.radii.size());
  const double root = skin_radius_for_length(disks, L).skin_radius;
  CheckResult spread =
      ctx.result("spread of the " + std::to_string(fit.radii.size()) + " fitted gap radii, (max - min) / mean", 0,
                 (*hi - *lo) / mean, tolerance, "", reason);
  CheckResult agree = ctx.result("mean fitted radius against the constant-length root find", root, mean,
                                 tolerance * root, "mm", reason);
  spread.seconds = agree.seconds = seconds;
  std::ostringstream md;
  md << "### Fit (c): membrane radii of " << s.name << "\n\nStart: radii " << base
     << " mm × (1 + 0.1 sin(k + 1)); target L = " << significant(L, 12) << " mm. Result: radii in ["
     << significant(*lo, 12) << ", " << significant(*hi, 12) << "] mm, L = " << significant(fit.length, 12)
     << " mm, area " << significant(fit.area, 10) << " mm²; root find R_s(L) = " << significant(root, 12) << " mm. "
     << fit.report.evaluations << " evaluations. Algorithm: " << fit.report.algorithm
     << "; stopping rule: " << fit.report.stopping_rule << ".\n";
  ctx.extras.markdown.push_back(md.str());
  return {spread, agree};
}

}  // namespace vac::verify
