// Closed forms of one edge particle: Table 1 of the paper, the limits of docs/physics.md, the vector
// kernel, and the refusal of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "analytic/edge_particle.hpp"
#include "analytic/prestress_kernels.hpp"
#include "core/input_error.hpp"
#include "tests/support/input_error_of.hpp"

namespace vac {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double R_p = 50.0;  // mm, Table 1
constexpr double P_v = 0.1;   // MPa, Table 1

// Table 1, as printed. Each printed value is known to within half a unit of its last digit
// (docs/physics.md); a computed value outside that band is a discrepancy, shown with its size.
struct PrintedCell {
  const char* quantity;
  double R_s;
  double printed;
  double half_unit;
};

double table1_value(const RegularEdgeForces& r, const std::string& q) {
  if (q == "alpha") return r.forces.angles.alpha;
  if (q == "F_v;dir") return r.forces.F_dir;
  if (q == "F_s") return r.forces.F_s_ij;
  if (q == "F_v;indir") return r.forces.F_indir;
  return r.F_n;
}

TEST(Table1, EveryPrintedCellMatchesOrIsTheKnownDiscrepancy) {
  const PrintedCell cells[] = {
      {"alpha", 5, 4.4, 0.05},       {"alpha", 250, 2.4, 0.05},      {"F_v;dir", 5, 8.2, 0.05},
      {"F_v;dir", 50, 10.0, 0.05},   {"F_v;dir", 250, 9.4, 0.05},    {"F_s", 5, 0.5, 0.05},
      {"F_s", 50, 5.0, 0.05},        {"F_s", 250, 25.0, 0.05},       {"F_v;indir", 5, 0.8, 0.05},
      {"F_v;indir", 50, 10.0, 0.05}, {"F_v;indir", 250, 46.9, 0.05}, {"F_n", 5, 5.2, 0.05},
      {"F_n", 50, 11.6, 0.05},       {"F_n", 250, 32.5, 0.05},
  };
  int discrepancies = 0;
  for (const auto& c : cells) {
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, pi / 3, c.R_s, P_v);
    const double computed = table1_value(r, c.quantity);
    const double excess = std::fabs(computed - c.printed) - c.half_unit;
    const bool known = std::string(c.quantity) == "F_n" && c.R_s == 50;
    if (known) {
      // The paper prints 11.6; the closed form gives F_v / sqrt(3) = 20 / sqrt(3) = 11.547 N/mm, which
      // lies 0.003 N/mm below the band [11.55, 11.65]. It is a discrepancy of the paper, kept visible:
      // this assertion fails if the computation ever moves into the band.
      EXPECT_GT(excess, 0.0) << "F_n at R_s = 50 now matches the printed 11.6";
      EXPECT_NEAR(computed, 20.0 / std::sqrt(3.0), 1e-13);
      RecordProperty("F_n_Rs50_discrepancy_N_per_mm", std::to_string(std::fabs(computed - c.printed)));
      std::printf(
          "Table 1 discrepancy: F_n at R_s = 50 mm: printed 11.6, computed %.6f N/mm, off by %.6f "
          "(%.6f outside the half-unit band)\n",
          computed, computed - c.printed, excess);
      ++discrepancies;
      continue;
    }
    EXPECT_LE(excess, 0.0) << c.quantity << " at R_s = " << c.R_s << ": printed " << c.printed << ", computed "
                           << computed;
  }
  EXPECT_EQ(discrepancies, 1);
}

TEST(Table1, AlphaIsExactlyPiAtRs50) {
  // The cell printed as the symbol pi: at R_s = R_p, beta = acos(1/2) = pi/3 and alpha = 2pi - pi/3 - 2pi/3.
  const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, pi / 3, 50.0, P_v);
  EXPECT_NEAR(r.forces.angles.alpha, pi, 4e-16);
  EXPECT_NEAR(r.forces.F_dir, 10.0, 1e-14);
  EXPECT_NEAR(r.forces.F_indir, 10.0, 1e-14);
}

TEST(EdgeParticle, GeneralFormReproducesTheRegularForm) {
  for (double rs : {0.01, 5.0, 50.0, 250.0, 1e5}) {
    for (double gamma : {0.3, pi / 3, 2.0, 3.0}) {
      const double d_jk = 4 * R_p * std::sin(gamma / 2);
      const EdgeParticleForces g = evaluate_edge_particle({R_p, R_p, R_p, 2 * R_p, 2 * R_p, d_jk, rs, rs}, P_v);
      const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, g.angles.gamma, rs, P_v);
      EXPECT_NEAR(g.angles.alpha, r.forces.angles.alpha, 1e-14);
      EXPECT_NEAR(g.F_v, r.forces.F_v, 1e-12 * r.forces.F_v);
      EXPECT_EQ(g.F_across, 0.0);
      EXPECT_EQ(g.M, 0.0);
    }
  }
}

TEST(EdgeParticle, TinySkinRadiusApproachesTheTightWrap) {
  // R_s -> 0: beta -> acos(d / (2 R_p)) (0 when touching), alpha -> 2 pi - gamma, F_indir -> 0.
  double previous_gap = INFINITY;
  for (double rs : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, pi / 3, rs, P_v);
    const double gap = (2 * pi - pi / 3) - r.forces.angles.alpha;
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, previous_gap);
    // beta = 2 atan(sqrt(R_s/(2R_p + R_s))) ~ 2 sqrt(R_s / (2 R_p)) to first order.
    EXPECT_NEAR(r.forces.angles.beta_ij, 2 * std::sqrt(rs / (2 * R_p)), 2 * rs / R_p);
    EXPECT_NEAR(r.forces.F_indir, 2 * rs * P_v * std::sin(r.forces.angles.alpha / 2), 1e-15);
    previous_gap = gap;
  }
  // Overlapping neighbours (d = 99 mm): beta tends to acos(d / (2 R_p)), where the skin spans the lens.
  const double d = 99.0;
  const auto beta = skin_contact_angle(R_p, R_p, d, 1e-10);
  EXPECT_NEAR(beta.angle, std::acos(d / (2 * R_p)), 1e-9);
}

TEST(EdgeParticle, HugeSkinRadiusApproachesTheConvexHull) {
  // R_s -> infinity: beta -> pi/2 like R_p/(R_p + R_s), alpha -> pi - gamma, F_s grows without bound.
  for (double rs : {1e4, 1e6, 1e8, 1e10}) {
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, pi / 3, rs, P_v);
    EXPECT_NEAR(pi / 2 - r.forces.angles.beta_ij, R_p / (R_p + rs), 2 * std::pow(R_p / rs, 2));
    EXPECT_NEAR(r.forces.angles.alpha, 2 * pi / 3, 2.5 * R_p / rs);
    EXPECT_DOUBLE_EQ(r.forces.F_s_ij, rs * P_v);
  }
  // A mid-edge particle of a straight edge (gamma = pi) keeps a finite indirect force: alpha ~ 2 R_p/R_s,
  // so F_indir = 2 R_s P_v sin(alpha/2) -> 2 R_p P_v = 10 N/mm. (Beyond R_s ~ 1e10 mm the double
  // nearest pi, 1.2e-16 rad short of pi, is no longer a straight edge at this precision.)
  for (double rs : {1e6, 1e8, 1e9}) {
    const RegularEdgeForces r = evaluate_regular_edge_particle(R_p, pi, rs, P_v);
    EXPECT_NEAR(r.forces.F_indir, 2 * R_p * P_v, 2 * R_p * P_v * 3 * R_p / rs);
    EXPECT_GT(r.forces.angles.alpha, 0.0);
  }
}

TEST(EdgeParticle, UnequalSkinRadiiGiveTorqueAndAcrossForce) {
  const EdgeParticleGeometry g{50, 40, 60, 90, 110, 150, 20, 80};
  const EdgeParticleForces f = evaluate_edge_particle(g, P_v);
  EXPECT_DOUBLE_EQ(f.M, (80 - 20) * P_v * 50);  // eq. 7
  EXPECT_NEAR(f.F_across, (80 - 20) * P_v * std::cos(f.angles.alpha / 2), 1e-14);
  EXPECT_NEAR(f.F_indir, (20 + 80) * P_v * std::sin(f.angles.alpha / 2), 1e-14);  // eq. 5
  // The vector kernel in the bisector frame gives the same components.
  const double half = f.angles.alpha / 2;
  const ArcPrestress v = covered_arc_prestress(50, Vec2{std::cos(-half), std::sin(-half)},
                                               Vec2{std::cos(half), std::sin(half)}, 20, 80, P_v);
  EXPECT_NEAR(v.total.x, f.F_bisector, 1e-13);
  EXPECT_NEAR(v.total.y, f.F_across, 1e-13);
  EXPECT_DOUBLE_EQ(v.torque, f.M);
  // Cross-check of eq. 7 from the application points: r x F summed over both inflection points.
  const double a = f.angles.alpha / 2;
  const double moment = cross(Vec2{50 * std::cos(-a), 50 * std::sin(-a)}, v.skin_start) +
                        cross(Vec2{50 * std::cos(a), 50 * std::sin(a)}, v.skin_end);
  EXPECT_NEAR(moment, f.M, 1e-12 * std::fabs(f.M));
}

// The kernel the skin's evaluation calls, from the arc ends' directions, against the angle form evaluated
// in long double, over covered angles from 1e-9 rad to 2 pi - 1e-9 and start angles round the circle.
// Within 4 ulps of R_p P_v (direct) and of T (each skin force), absolute: the two directions are the
// long double ones rounded (half an ulp each component), the chord e - s and the products add one each.
TEST(EdgeParticle, TheArcKernelFromDirectionsAgreesWithTheAngleForm) {
  const double R = 50, Rs_start = 20, Rs_end = 80;
  const long double pi_l = 3.141592653589793238462643383279502884L;
  int cases = 0;
  double worst = 0;
  for (long double alpha : {1e-9L, 1e-3L, 1.0L, pi_l - 1e-9L, pi_l, pi_l + 1e-6L, 2 * pi_l - 1e-6L, 2 * pi_l - 1e-9L})
    for (long double theta : {-3.0L, -1.0L, 0.0L, 0.7L, 2.5L, 3.1L}) {
      const long double end = theta + alpha, middle = theta + alpha / 2;
      const Vec2 s{static_cast<double>(std::cos(theta)), static_cast<double>(std::sin(theta))};
      const Vec2 e{static_cast<double>(std::cos(end)), static_cast<double>(std::sin(end))};
      const ArcPrestress p = covered_arc_prestress(R, s, e, Rs_start, Rs_end, P_v);
      const long double direct = 2 * R * P_v * std::sin(alpha / 2);
      const double want[] = {
          static_cast<double>(-direct * std::cos(middle)),       static_cast<double>(-direct * std::sin(middle)),
          static_cast<double>(Rs_start * P_v * std::sin(theta)), static_cast<double>(-Rs_start * P_v * std::cos(theta)),
          static_cast<double>(-Rs_end * P_v * std::sin(end)),    static_cast<double>(Rs_end * P_v * std::cos(end))};
      const double got[] = {p.direct.x, p.direct.y, p.skin_start.x, p.skin_start.y, p.skin_end.x, p.skin_end.y};
      const double scale[] = {R * P_v, R * P_v, Rs_start * P_v, Rs_start * P_v, Rs_end * P_v, Rs_end * P_v};
      for (int c = 0; c < 6; ++c) {
        const double error = std::fabs(got[c] - want[c]) / scale[c];
        EXPECT_LE(error, 4 * 2.2204460492503131e-16)
            << "alpha " << static_cast<double>(alpha) << " theta " << static_cast<double>(theta) << " component " << c;
        worst = std::max(worst, error);
      }
      EXPECT_DOUBLE_EQ(p.torque, (Rs_end - Rs_start) * P_v * R);
      ++cases;
    }
  std::printf("%d arcs; worst error %.3g of the force scale\n", cases, worst);
}

using test::input_error_of;

TEST(EdgeParticle, BadInputNamesTheParameterAndItsValue) {
  EdgeParticleGeometry g{50, 50, 50, 100, 100, 100, 50, 50};
  auto with = [&](auto change) {
    EdgeParticleGeometry h = g;
    change(h);
    return input_error_of([&] { evaluate_edge_particle(h, P_v); });
  };
  EXPECT_EQ(with([](auto& h) { h.R_j = -1; }), "R_p;j = -1 mm: must be positive and finite");
  EXPECT_EQ(with([](auto& h) { h.d_ik = NAN; }), "d_ik = nan mm: must be positive and finite");
  EXPECT_EQ(with([](auto& h) { h.Rs_ik = INFINITY; }), "R_s;i-k = inf mm: must be positive and finite");
  EXPECT_EQ(input_error_of([&] { evaluate_edge_particle(g, 0.0); }), "P_v = 0 MPa: must be positive and finite");
  EXPECT_NE(with([](auto& h) { h.d_jk = 250; }).find("violate the triangle inequality"), std::string::npos);
  // Gap i-j of 20 mm under a skin of radius 5 mm: 2 R_s = 10 mm < 20 mm.
  EXPECT_EQ(with([](auto& h) {
              h.d_ij = 120;
              h.Rs_ij = 5;
            }),
            "gap i-j = 20 mm is wider than 2 R_s;i-j = 10 mm: no skin arc of that radius touches both particles");
  // A small particle between two large ones under a large skin radius is not reached by the skin.
  EXPECT_NE(input_error_of([] {
              evaluate_edge_particle({1, 100, 100, 101, 101, 101, 1000, 1000}, P_v);
            }).find("the skin does not reach particle i"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { evaluate_regular_edge_particle(50, 0.0, 5, 0.1); }).find("gamma = 0 rad"),
            std::string::npos);
}

// Forces or a torque beyond 1.8e308 are refused, whether the lengths are evaluated as they are (the
// largest within [2^-400, 2^400] mm) or scaled; forces just inside the range are not.
TEST(EdgeParticle, ForcesBeyondTheRangeOfADoubleAreRefused) {
  const auto geometry = [](double size, double skin_ratio) {
    return EdgeParticleGeometry{size, size, size, 2 * size, 2 * size, 2 * size, size, skin_ratio * size};
  };
  const std::string beyond = "beyond the range of a double";
  // Unscaled: forces of about 1e10 mm x 1e300 MPa.
  EXPECT_NE(input_error_of([&] { evaluate_edge_particle(geometry(1e10, 1.0), 1e300); }).find(beyond),
            std::string::npos);
  // The torque alone: (R_s;i-k - R_s;i-j) P_v R_p = 1e10 x 1e290 x 1e10 mm.
  EXPECT_NE(input_error_of([&] { evaluate_edge_particle(geometry(1e10, 2.0), 1e290); }).find(beyond),
            std::string::npos);
  // Scaled: lengths of 1e200 mm, the torque 1e400 x 1e-50.
  EXPECT_NE(input_error_of([&] { evaluate_edge_particle(geometry(1e200, 2.0), 1e-50); }).find(beyond),
            std::string::npos);
  EXPECT_NE(input_error_of([] { evaluate_regular_edge_particle(1e10, 2.0, 1e10, 1e300); }).find(beyond),
            std::string::npos);
  // Inside: forces near 4e300 N/mm and no torque (equal skin radii).
  const EdgeParticleForces f = evaluate_edge_particle(geometry(1e10, 1.0), 1e290);
  EXPECT_TRUE(std::isfinite(f.F_v) && f.F_v > 1e300) << f.F_v;
  EXPECT_EQ(f.M, 0.0);
}

}  // namespace
}  // namespace vac
