// Contact forces of regular packings by truss equilibrium.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic/contact_laws.hpp"
#include "analytic/edge_particle.hpp"
#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "core/input_error.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"

namespace vac {
namespace {

NetworkSolution solve(const Packing& p, double rs, double pv = 0.1) {
  return solve_linear_network(p, find_contacts(p), skin_prestress_loads(p, rs, pv));
}

TEST(TrussSolve, TriangleReproducesTable1ContactForces) {
  // Printed F_n (N/mm) and half a unit of the last digit; R_s = 50 is the paper's known discrepancy.
  const struct { double rs, printed; } rows[] = {{5, 5.2}, {50, 11.6}, {250, 32.5}};
  for (const auto& row : rows) {
    const NetworkSolution s = solve(triangle_packing(50), row.rs);
    const double closed = evaluate_regular_edge_particle(50, std::numbers::pi / 3, row.rs, 0.1).F_n;  // F_v / sqrt 3
    ASSERT_EQ(s.contacts.size(), 3u);
    for (const ContactForce& c : s.contacts) {
      EXPECT_NEAR(c.normal_force, closed, 1e-12 * closed);
      if (row.rs != 50)
        EXPECT_LE(std::fabs(c.normal_force - row.printed), 0.05) << row.rs;
      else
        EXPECT_GT(std::fabs(c.normal_force - row.printed), 0.05);  // 11.547 vs 11.6: shown, not hidden
    }
    EXPECT_LE(s.max_residual, 1e-10 * s.max_contact_force);
    EXPECT_TRUE(s.statically_determinate);
  }
  EXPECT_FALSE(solve(hexagon_packing(1, 50), 50).statically_determinate);
}

TEST(TrussSolve, SevenDiskHexagonCarriesFvOverTwoInEveryContact) {
  // Outer particle, radially: F_v = F_spoke + 2 F_ring cos 60 deg. Equal stiffness and a uniform radial
  // contraction delta shorten spokes and ring sides alike (a regular hexagon's side equals its radius),
  // so F_spoke = F_ring = F_v / 2.
  const double r = 50, rs = 50;
  const double F_v = evaluate_edge_particle({r, r, r, 2 * r, 2 * r, 2 * r * std::sqrt(3.0), rs, rs}, 0.1).F_v;
  const NetworkSolution s = solve(hexagon_packing(1, r), rs);
  ASSERT_EQ(s.contacts.size(), 12u);
  for (const ContactForce& c : s.contacts) EXPECT_NEAR(c.normal_force, F_v / 2, 1e-10 * F_v);
  EXPECT_LE(s.max_residual, 1e-10 * s.max_contact_force);
}

TEST(TrussSolve, BeamsAndLargerHexagonsBalanceAndAreSymmetric) {
  for (const Packing& p :
       {hexagon_packing(3, 50), beam_packing(4, 20, 50), beam_packing(5, 9, 50, RowOffset::shift_even_rows)}) {
    const NetworkSolution s = solve(p, 50);
    EXPECT_LE(s.max_residual, 1e-10 * s.max_contact_force);
    // Symmetry: under each reflection (about the vertical or the horizontal mid-line, or the point
    // reflection through the centre) that maps the packing onto itself, mapped contacts carry the same
    // force.
    double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
    for (const Disk& d : p) {
      x_min = std::min(x_min, d.centre.x), x_max = std::max(x_max, d.centre.x);
      y_min = std::min(y_min, d.centre.y), y_max = std::max(y_max, d.centre.y);
    }
    int compared = 0;
    for (int map = 0; map < 3; ++map) {
      auto image = [&](Vec2 c) {
        return Vec2{map != 1 ? x_min + x_max - c.x : c.x, map != 0 ? y_min + y_max - c.y : c.y};
      };
      std::vector<std::size_t> to(p.size(), p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j)
          if (norm(p[j].centre - image(p[i].centre)) < 1e-9) to[i] = j;
      if (std::count(to.begin(), to.end(), p.size()) > 0) continue;  // not a symmetry of this packing
      for (const ContactForce& c : s.contacts)
        for (const ContactForce& m : s.contacts)
          if (m.i == std::min(to[c.i], to[c.j]) && m.j == std::max(to[c.i], to[c.j])) {
            EXPECT_NEAR(c.normal_force, m.normal_force, 1e-10 * s.max_contact_force);
            ++compared;
          }
    }
    EXPECT_GT(compared, 0);
  }
}

TEST(TrussSolve, SquarePackingIsAMechanismAndBadInputIsRefused) {
  const Packing square = square_packing(3, 3, 50);
  EXPECT_THROW(solve(square, 50), InputError);
  try {
    solve(square, 50);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mechanism"), std::string::npos);
  }
  const Packing apart{{{0, 0}, 1}, {{2.5, 0}, 1}};
  EXPECT_THROW(solve_linear_network(apart, find_contacts(apart), {{}, {}}), InputError);
  EXPECT_THROW(beam_packing(0, 3, 50), InputError);
  EXPECT_THROW(hexagon_packing(0, 50), InputError);
}

}  // namespace
}  // namespace vac

namespace vac {
namespace {

TEST(HertzNetwork, TriangleTendsToTheRigidForcesAsTheMaterialStiffens) {
  // The deformed triangle stays equilateral; its overlaps change beta a little, so F_n differs from
  // the rigid F_v / sqrt(3) by O(delta / R_p), with delta ~ (F/K)^(2/3) ~ E^(-2/3).
  const Packing p = triangle_packing(50);
  const double rigid = evaluate_regular_edge_particle(50, std::numbers::pi / 3, 50, 0.1).F_n;
  double previous = INFINITY;
  for (double E : {3e2, 3e3, 3e4, 3e5, 3e6}) {
    HertzContactLaw law;
    law.young_modulus_MPa = E;
    const HertzSolution h = solve_hertz_network(p, find_contacts(p), 50, 0.1, law);
    EXPECT_LE(h.network.max_residual, 1e-10 * h.network.max_contact_force) << E;
    for (const ContactForce& c : h.network.contacts)
      EXPECT_NEAR(c.normal_force, h.network.contacts[0].normal_force, 1e-10 * rigid);
    const double gap = std::fabs(h.network.contacts[0].normal_force - rigid);
    EXPECT_LT(gap, previous) << E;
    // The overlap of the solution carries that force by the Hertz law.
    const double d = norm(h.deformed[1].centre - h.deformed[0].centre);
    EXPECT_NEAR(hertz_force(hertz_coefficient(law, 50, 50), 100 - d), h.network.contacts[0].normal_force, 1e-9 * rigid);
    previous = gap;
  }
  EXPECT_LT(previous, 1e-3 * rigid);
}

TEST(HertzNetwork, HexagonAndBeamConvergeToTheirSmallStrainLimitAtTheOrderOfTheOverlaps) {
  // In a hyperstatic packing the Hertz forces do not tend to the equal-stiffness (rigid) network: the
  // tangent stiffness 1.5 K sqrt(delta) grows with each contact's force, so the limit E -> infinity is the
  // nonlinear Hertz network on the undeformed geometry (measured: 9e-4 of the largest force from the
  // rigid network for the 19-disk hexagon, 5.5e-3 for the 4 x 20 beam). Its distance from the finite-E
  // solution is the change of geometry, O(delta / R_p) with delta ~ E^(-2/3): each factor 8 in E divides
  // the change of the forces by 8^(2/3) = 4. Measured: 4.0 for both packings. The band [3.6, 4.4] allows
  // the next order, O(E^(-4/3)), a few % of the leading one at E = 3000 MPa.
  for (const Packing& p : {hexagon_packing(2, 50), beam_packing(4, 20, 50)}) {
    std::vector<std::vector<double>> forces;
    double max_force = 0;
    for (double E : {3e3, 2.4e4, 1.92e5}) {
      HertzContactLaw law;
      law.young_modulus_MPa = E;
      const HertzSolution h = solve_hertz_network(p, find_contacts(p), 50, 0.1, law);
      EXPECT_LE(h.network.max_residual, 1e-10 * h.network.max_contact_force) << E;
      forces.emplace_back();
      for (const ContactForce& c : h.network.contacts) forces.back().push_back(c.normal_force);
      max_force = h.network.max_contact_force;
    }
    auto change = [&](std::size_t a, std::size_t b) {
      double worst = 0;
      for (std::size_t c = 0; c < forces[a].size(); ++c)
        worst = std::max(worst, std::fabs(forces[a][c] - forces[b][c]));
      return worst;
    };
    const double ratio = change(0, 1) / change(1, 2);
    EXPECT_GE(ratio, 3.6) << p.size() << " disks";
    EXPECT_LE(ratio, 4.4) << p.size() << " disks";
    EXPECT_GT(change(1, 2), 1e-6 * max_force);  // the geometry does change: the ratio is not one of round-off
  }
}

}  // namespace
}  // namespace vac
