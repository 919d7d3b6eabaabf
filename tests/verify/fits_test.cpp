// The NLopt fits of the verification driver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic/edge_particle.hpp"
#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "core/input_error.hpp"
#include "skin/compute.hpp"
#include "skin/hertz_network.hpp"
#include "skin/length_solve.hpp"
#include "skin/prestress_loads.hpp"
#include "tests/support/random_packing.hpp"
#include "verify/fits.hpp"

namespace vac::verify {
namespace {

TEST(Fits, TableRowsRecoverSkinRadiusAndGammaWithinTheRoundingBound) {
  const char* rows[3][6] = {{"5", "4.4", "8.2", "0.5", "0.8", "5.2"},
                            {"50", "π", "10.0", "5.0", "10.0", "11.6"},
                            {"250", "2.4", "9.4", "25.0", "46.9", "32.5"}};
  const char* quantities[5] = {"alpha", "F_v;dir", "F_s", "F_v;indir", "F_n"};
  for (const auto& r : rows) {
    std::map<std::string, PrintedValue> row;
    for (int k = 0; k < 5; ++k) row[quantities[k]] = parse_printed_value(r[k + 1]);
    const TableRowFit fit = fit_table_row(50, 0.1, row);
    const double rs = std::stod(r[0]);
    EXPECT_LE(std::fabs(fit.skin_radius - rs), fit.bound_skin_radius) << r[0];
    EXPECT_LE(std::fabs(fit.gamma - std::numbers::pi / 3), fit.bound_gamma) << r[0];
    EXPECT_GT(fit.sigma_skin_radius, 0);
    EXPECT_LT(fit.bound_skin_radius, 0.1 * rs);  // the bound is informative, not vacuous
  }
  // Exact data (the closed form itself, printed to 12 digits) gives the parameters to ~1e-9.
  const RegularEdgeForces exact = evaluate_regular_edge_particle(50, 1.1, 30, 0.1);
  auto printed = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.12f", v);
    return parse_printed_value(b);
  };
  const TableRowFit fit = fit_table_row(50, 0.1,
                                        {{"alpha", printed(exact.forces.angles.alpha)},
                                         {"F_v;dir", printed(exact.forces.F_dir)},
                                         {"F_s", printed(exact.forces.F_s_ij)},
                                         {"F_n", printed(exact.F_n)}});
  EXPECT_NEAR(fit.skin_radius, 30, 1e-7);
  EXPECT_NEAR(fit.gamma, 1.1, 1e-9);
  // An unknown quantity is refused before NLopt runs.
  EXPECT_THROW(fit_table_row(50, 0.1, {{"F_x", parse_printed_value("1.0")}, {"F_s", parse_printed_value("5.0")}}),
               InputError);
}

TEST(Fits, ContactForcesGiveBackTheSkinRadius) {
  for (double rs : {5.0, 50.0, 250.0}) {
    const Packing p = hexagon_packing(1, 50);
    const NetworkSolution s = solve_linear_network(p, find_contacts(p), skin_prestress_loads(p, rs, 0.1));
    const SkinRadiusFit fit = fit_skin_radius_to_contact_forces(p, s.contacts, 0.1, 50);
    EXPECT_NEAR(fit.skin_radius, rs, 1e-8 * rs);
  }
}

TEST(Fits, MembraneRadiiComeOutUniformAndMatchTheConstantLengthRoot) {
  const Packing disks = test::grown_cluster(15, 1.0, 3.0, 4);
  const double base = 2.0, L = skin_length(disks, base);
  std::vector<double> start(trace_skin(disks, base).gap_count());
  for (std::size_t k = 0; k < start.size(); ++k) start[k] = base * (1 + 0.1 * std::sin(static_cast<double>(k) + 1.0));
  const MembraneFit fit = fit_membrane_radii(disks, base, L, start);
  const auto [lo, hi] = std::minmax_element(fit.radii.begin(), fit.radii.end());
  EXPECT_LE((*hi - *lo) / *lo, 1e-8);
  EXPECT_NEAR(*lo, skin_radius_for_length(disks, L).skin_radius, 1e-8 * base);
  EXPECT_NEAR(fit.length, L, 1e-9 * L);
}

}  // namespace
}  // namespace vac::verify
