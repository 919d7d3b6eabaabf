// `vacuumatics calc`: the closed forms of one edge particle (eqs. 1-7), regular or general.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "analytic/edge_particle.hpp"
#include "cli/commands.hpp"
#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "core/plausibility.hpp"
#include "io/json_writer.hpp"
#include "io/text_table.hpp"

namespace vac::cli {
using io::TextTable;
using vac::significant;
namespace {

struct CalcOptions {
  // Regular form.
  double rp = NAN, pv = NAN, gamma_deg = 60.0;
  std::vector<double> rs;
  // General form.
  double ri = NAN, rj = NAN, rk = NAN, dij = NAN, dik = NAN, djk = NAN, rs_ij = NAN, rs_ik = NAN;
  bool json = false;
};

// The JSON keys are the table's column and row labels: what a user reads on the terminal is what a
// script reads from --json. Angles in rad, and gamma in degrees too, as --gamma takes it.
void write_json_row(io::JsonWriter& w, const EdgeParticleForces& f, double Rs_ij, double Rs_ik, const double* F_n) {
  w.begin_object()
      .field("R_s_ij", Rs_ij)
      .field("R_s_ik", Rs_ik)
      .field("gamma", f.angles.gamma)
      .field("gamma_deg", f.angles.gamma * 180 / std::numbers::pi)
      .field("beta_ij", f.angles.beta_ij)
      .field("beta_ik", f.angles.beta_ik)
      .field("alpha", f.angles.alpha)
      .field("F_dir", f.F_dir)
      .field("F_s_ij", f.F_s_ij)
      .field("F_s_ik", f.F_s_ik)
      .field("F_indir", f.F_indir)
      .field("F_v", f.F_v)
      .field("F_bisector", f.F_bisector)
      .field("F_across", f.F_across)
      .field("M", f.M);
  if (F_n) w.field("F_n", *F_n);
  w.end_object();
}

void run_regular(const CalcOptions& o) {
  if (!std::isfinite(o.gamma_deg) || !(o.gamma_deg > 0.0) || !(o.gamma_deg < 180.0)) {
    throw InputError("--gamma = " + format_number(o.gamma_deg) +
                     " deg: must lie strictly between 0 and 180 (F_n = F_v / (2 cos(gamma/2)) needs gamma < 180)");
  }
  if (o.rs.empty()) throw InputError("--rs: give at least one skin radius in mm, e.g. --rs 5,50,250");
  warn(degrees_look_like_radians_warning(o.gamma_deg, "--gamma"));
  warn(vacuum_pressure_warning(o.pv, "--pv"));
  const double gamma = o.gamma_deg * std::numbers::pi / 180.0;
  std::vector<RegularEdgeForces> rows;
  for (double rs : o.rs) {
    require_positive_finite("--rs", rs, "mm");
    rows.push_back(evaluate_regular_edge_particle(o.rp, gamma, rs, o.pv));
  }
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_array();
    for (std::size_t r = 0; r < rows.size(); ++r) write_json_row(w, rows[r].forces, o.rs[r], o.rs[r], &rows[r].F_n);
    w.end_array();
    std::cout << '\n';
    return;
  }
  std::cout << "Regular edge particle: R_p = " << significant(o.rp) << " mm, P_v = " << significant(o.pv)
            << " MPa, gamma = " << significant(o.gamma_deg) << " deg\n";
  TextTable t;
  for (auto [h, u] : {std::pair{"R_s_ij", "[mm]"},
                      {"alpha", "[rad]"},
                      {"F_dir", "[N/mm]"},
                      {"F_s_ij", "[N/mm]"},
                      {"F_indir", "[N/mm]"},
                      {"F_v", "[N/mm]"},
                      {"F_n", "[N/mm]"}})
    t.add_column(h, u);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& f = rows[r].forces;
    t.add_row({significant(o.rs[r]), significant(f.angles.alpha), significant(f.F_dir), significant(f.F_s_ij),
               significant(f.F_indir), significant(f.F_v), significant(rows[r].F_n)});
  }
  t.print(std::cout);
}

void run_general(const CalcOptions& o) {
  EdgeParticleGeometry g{o.ri, o.rj, o.rk, o.dij, o.dik, o.djk, o.rs_ij, o.rs_ik};
  require_packing_overlap(o.ri, o.rj, o.dij, "--dij");
  require_packing_overlap(o.ri, o.rk, o.dik, "--dik");
  const EdgeParticleForces f = evaluate_edge_particle(g, o.pv);
  warn(vacuum_pressure_warning(o.pv, "--pv"));
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_array();
    write_json_row(w, f, o.rs_ij, o.rs_ik, nullptr);
    w.end_array();
    std::cout << '\n';
    return;
  }
  TextTable t;
  t.add_column("quantity", "");
  t.add_column("value", "");
  t.add_column("unit", "");
  t.add_column("paper", "");
  auto row = [&](const char* name, double v, const char* unit, const char* paper) {
    t.add_row({name, significant(v, 10), unit, paper});
  };
  row("gamma", f.angles.gamma, "rad", "γ_i");
  row("gamma_deg", f.angles.gamma * 180 / std::numbers::pi, "deg", "γ_i");
  row("beta_ij", f.angles.beta_ij, "rad", "β_i-j");
  row("beta_ik", f.angles.beta_ik, "rad", "β_i-k");
  row("alpha", f.angles.alpha, "rad", "α_i, eq. 6");
  row("F_dir", f.F_dir, "N/mm", "F_v;dir, eq. 2");
  row("F_s_ij", f.F_s_ij, "N/mm", "F_s;i-j, eq. 1");
  row("F_s_ik", f.F_s_ik, "N/mm", "F_s;i-k, eq. 1");
  row("F_indir", f.F_indir, "N/mm", "F_v;indir, eq. 5");
  row("F_v", f.F_v, "N/mm", "F_v, eq. 4");
  row("F_bisector", f.F_bisector, "N/mm", "along the outward bisector");
  row("F_across", f.F_across, "N/mm", "across it, towards i-k");
  row("M", f.M, "N·mm/mm", "M_s;i, eq. 7");
  t.print(std::cout);
}

}  // namespace

void add_calc_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CalcOptions>();
  CLI::App* calc = app.add_subcommand(
      "calc", "Closed forms (eqs. 1-7) for one edge particle: regular (--rp --rs [--gamma]) or general (--ri ...)");
  auto* rp = calc->add_option("--rp", options->rp, "regular form: particle radius R_p [mm]");
  calc->add_option("--rs", options->rs, "regular form: skin radii R_s [mm], comma separated")->delimiter(',');
  calc->add_option("--gamma", options->gamma_deg, "regular form: configuration angle gamma [deg] (default 60)");
  calc->add_option("--pv", options->pv, "vacuum pressure P_v [MPa]")->required();
  auto* ri = calc->add_option("--ri", options->ri, "general form: radius R_p;i [mm]");
  calc->add_option("--rj", options->rj, "general form: radius R_p;j [mm]");
  calc->add_option("--rk", options->rk, "general form: radius R_p;k [mm]");
  calc->add_option("--dij", options->dij, "general form: centre distance d_ij [mm]");
  calc->add_option("--dik", options->dik, "general form: centre distance d_ik [mm]");
  calc->add_option("--djk", options->djk, "general form: centre distance d_jk [mm]");
  calc->add_option("--rs-ij", options->rs_ij, "general form: skin radius R_s;i-j [mm]");
  calc->add_option("--rs-ik", options->rs_ik, "general form: skin radius R_s;i-k [mm]");
  calc->add_flag("--json", options->json, "print a JSON array, numbers with 17 significant digits");
  calc->callback([options, calc, rp, ri, &exit_code] {
    if (rp->count() > 0 && ri->count() > 0)
      throw InputError("--rp and --ri: give the regular form or the general form, not both");
    if (rp->count() == 0 && ri->count() == 0) throw InputError("calc: give --rp (regular form) or --ri (general form)");
    const char* regular[] = {"--rs", "--gamma"};
    const char* general[] = {"--rj", "--rk", "--dij", "--dik", "--djk", "--rs-ij", "--rs-ik"};
    if (rp->count() > 0) {
      for (const char* name : general)
        if (calc->count(name))
          throw InputError(std::string(name) + " belongs to the general form (--ri ...), not the regular one (--rp)");
      run_regular(*options);
    } else {
      for (const char* name : regular)
        if (calc->count(name))
          throw InputError(std::string(name) + " belongs to the regular form (--rp), not the general one (--ri)");
      for (const char* name : general)
        if (!calc->count(name))
          throw InputError(std::string(name) +
                           " is missing: the general form needs --ri --rj --rk --dij --dik --djk --rs-ij --rs-ik");
      run_general(*options);
    }
    exit_code = 0;
  });
}

}  // namespace vac::cli
