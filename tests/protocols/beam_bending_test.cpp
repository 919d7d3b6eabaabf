// Beam bending: contacts open first on the tensile side at midspan, the small-load response is
// linear, and the skin modes keep their laws at every update.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analytic/contact_laws.hpp"
#include "analytic/supported_network.hpp"
#include "protocols/beam_bending.hpp"

namespace vac::protocols {
namespace {

BeamBendingSpec small_beam() {
  BeamBendingSpec s;
  s.rows = 3;
  s.columns = 12;
  s.radius_mm = 50;
  s.material.restitution = 1;
  s.skin.pressure_MPa = 0.1;
  s.skin.skin_radius_mm = 40;
  s.levels = {0.25, 0.5, 1, 2, 3, 4, 5, 6, 8, 10};
  s.relax.tolerance = 1e-6;
  s.relax.max_steps = 20000;
  s.relax.threads = 1;
  s.opening_tolerance = 0.1;  // the first opening's bisection to 10 %: four tries (one test asks for 2 %)
  return s;
}

TEST(BeamBending, ContactsOpenFirstOnTheTensileSideAtMidspan) {
  const BeamBendingResult r = run_beam_bending(small_beam());
  ASSERT_TRUE(r.first_opening_load.has_value()) << "no contact opened up to 10 N/mm";
  ASSERT_FALSE(r.first_openings.empty());
  for (const ContactOpening& o : r.first_openings) {
    EXPECT_TRUE(o.tensile_side) << o.i << "-" << o.j << " at y = " << o.midpoint.y;
    EXPECT_LE(std::fabs(o.midpoint.x - r.span_mm / 2), r.span_mm / 6)
        << o.i << "-" << o.j << " at x = " << o.midpoint.x;
  }
  EXPECT_LE(std::fabs(r.linearity), 0.01);  // delta proportional to F at small loads, to 1 %
  // Deflection grows with load.
  for (std::size_t k = 1; k < r.deflection.size(); ++k) EXPECT_GT(r.deflection[k], r.deflection[k - 1]);
}

// The first opening is bisected like the peak: its bracket is within opening_tolerance, the contacts named
// are open at the upper end, and each end behaves as reported when the beam is loaded straight to it
// (the lower end with every initial contact closed, the upper with the named one open).
TEST(BeamBending, TheFirstOpeningIsBracketedToItsTolerance) {
  BeamBendingSpec s = small_beam();
  s.opening_tolerance = 0.02;
  const BeamBendingResult r = run_beam_bending(s);
  ASSERT_TRUE(r.first_opening_load.has_value());
  const double lower = r.opening_lower, upper = *r.first_opening_load;
  std::printf("first opening between %.6g and %.6g N/mm\n", lower, upper);
  EXPECT_LT(lower, upper);
  EXPECT_LE(upper - lower, s.opening_tolerance * upper);
  // Not simply a level: the levels are 0.25 apart or more near the opening.
  bool at_a_level = false;
  for (double v : s.levels) at_a_level = at_a_level || v == upper;
  EXPECT_FALSE(at_a_level) << upper;
  auto opened_at = [&](double load) {
    BeamBendingSpec one = s;
    one.levels = {load};
    return run_beam_bending(one);
  };
  const BeamBendingResult below = opened_at(lower), above = opened_at(upper);
  EXPECT_FALSE(below.first_opening_load.has_value()) << "the lower end keeps every contact closed";
  ASSERT_TRUE(above.first_opening_load.has_value()) << "the upper end opens";
  ASSERT_FALSE(r.first_openings.empty());
  bool named = false;
  for (const ContactOpening& o : above.first_openings)
    named = named || (o.i == r.first_openings.front().i && o.j == r.first_openings.front().j);
  EXPECT_TRUE(named) << r.first_openings.front().i << "-" << r.first_openings.front().j;
}

// The small-load EI of a static solve of the same beam: the contact network of the relaxed vacuum state
// (snapshot level 0), each contact an axial spring of its Hertz tangent stiffness 1.5 K sqrt(delta), the
// same supports and the same unit point loads, K u = f (analytic/supported_network.hpp).
double static_network_EI(const BeamBendingSpec& s, const BeamBendingResult& r) {
  EXPECT_FALSE(r.snapshots.empty());
  const dem::Snapshot& vacuum = r.snapshots.at(0).state;
  const BeamLayout l = beam_layout(s);
  const std::size_t n_beam = l.beam.size();
  Packing disks;
  for (std::size_t i = 0; i < vacuum.size(); ++i) disks.push_back({vacuum.position[i], vacuum.radius[i]});
  std::vector<NetworkSpring> springs;
  for (const dem::SnapshotContact& c : vacuum.contacts) {
    const double K = hertz_coefficient(s.material.hertz_law(), vacuum.radius[c.i], vacuum.radius[c.j]);
    springs.push_back({c.i, c.j, hertz_tangent_stiffness(K, c.overlap)});
  }
  // Under vacuum alone the beam contracts off its support disks (nothing pulls it down), and the first
  // load sets it on them; the deflection is taken against the chord of the end particles, so the
  // supports' own compliance does not count. Statically the same support is a y-hold at each end
  // particle (and the x-hold at midspan); the support disks, with no contact, are held entirely.
  const std::vector<HeldDof> held = {{n_beam, 0}, {n_beam, 1},  {n_beam + 1, 0},     {n_beam + 1, 1},
                                     {l.left, 1}, {l.right, 1}, {l.bottom_mid[0], 0}};
  std::vector<Vec2> loads(vacuum.size());
  for (std::size_t i : l.loaded) loads[i] = {0, -1.0 / static_cast<double>(l.loaded.size())};
  const std::vector<Vec2> u = solve_supported_network(disks, springs, held, loads);
  double u_mid = 0;
  for (std::size_t i : l.bottom_mid) u_mid += u[i].y / static_cast<double>(l.bottom_mid.size());
  const double deflection = 0.5 * (u[l.left].y + u[l.right].y) - u_mid;  // mm under 1 N/mm
  return std::pow(r.span_mm, 3) / (48 * deflection);
}

TEST(BeamBending, SmallLoadStiffnessMatchesTheStaticNetworkSolve) {
  BeamBendingSpec s = small_beam();
  s.levels = {0.25, 0.5};
  s.snapshot_levels = {0};
  const BeamBendingResult r = run_beam_bending(s);
  const double static_EI = static_network_EI(s, r);
  std::printf("EI: DEM %.6e, static network %.6e N mm^2/mm, ratio %.6f\n", r.flexural_rigidity, static_EI,
              r.flexural_rigidity / static_EI);
  // Measured: 1.000268. Tolerance 2e-3: the DEM's EI is a least-squares secant over 0.25 and 0.5 N/mm
  // (the beam's nonlinearity over that range is ~5e-4), the relaxation stops at a residual of 1e-6, and
  // the static solve leaves out the geometric stiffness of the contacts and the follower stiffness of
  // the skin, which nearly cancel but not exactly.
  EXPECT_NEAR(r.flexural_rigidity / static_EI, 1.0, 2e-3);
}

// A contact dashpot on top of FIRE: it once stalled the relaxation (at 2e-2 on a 4 x 40 beam), because
// it lowers the stable time step that FIRE grows towards. Now every level relaxes to 1e-6, and the
// static state is the dashpot-free one: EI agrees with the undamped beam's within the spread that the
// relaxation tolerance leaves (measured 7e-4 on the 4 x 40 beam; 2e-3 allowed).
TEST(BeamBending, ADashpotSceneRelaxesAndKeepsTheStaticState) {
  BeamBendingSpec s = small_beam();
  s.rows = 4;
  s.columns = 40;  // the beam that stalled
  s.levels = {0.25, 0.5};
  const BeamBendingResult undamped = run_beam_bending(s);
  s.material.restitution = 0.5;
  const BeamBendingResult damped = run_beam_bending(s);  // throws if a level does not relax
  ASSERT_EQ(damped.load.size(), 3u);
  EXPECT_EQ(damped.unstable_level, 0u);
  std::printf("EI with a dashpot (e = 0.5) over EI without: %.6f\n",
              damped.flexural_rigidity / undamped.flexural_rigidity);
  EXPECT_NEAR(damped.flexural_rigidity / undamped.flexural_rigidity, 1.0, 2e-3);
}

// Under load control a level past the peak is bisected: the bracket is within peak_tolerance, it lies
// between the last level that relaxed and the first that did not, and each end behaves as reported
// when the beam is loaded straight to it from the vacuum state.
TEST(BeamBending, LoadControlBracketsThePeakLoad) {
  BeamBendingSpec s = small_beam();
  s.levels = {1, 12};
  s.peak_tolerance = 0.02;
  const BeamBendingResult r = run_beam_bending(s);
  ASSERT_EQ(r.unstable_level, 2u) << "12 N/mm is expected past the peak of the 3 x 12 beam";
  std::printf("peak load between %.6g and %.6g N/mm\n", r.peak_lower, r.peak_upper);
  EXPECT_LT(r.peak_lower, r.peak_upper);
  // A bisection from another starting bracket halves other intervals; both brackets hold the one peak,
  // so they overlap (the bracket's own ends, 1 and 12, prove nothing).
  BeamBendingSpec other = s;
  other.levels = {2, 20};
  const BeamBendingResult q = run_beam_bending(other);
  ASSERT_EQ(q.unstable_level, 2u);
  std::printf("from [2, 20]: between %.6g and %.6g N/mm\n", q.peak_lower, q.peak_upper);
  EXPECT_LE(std::max(r.peak_lower, q.peak_lower), std::min(r.peak_upper, q.peak_upper))
      << "the two brackets do not overlap";
  EXPECT_LE(r.peak_upper - r.peak_lower, s.peak_tolerance * r.peak_upper);
  s.levels = {r.peak_lower};
  EXPECT_EQ(run_beam_bending(s).unstable_level, 0u) << "the lower end must relax";
  s.levels = {r.peak_upper};
  EXPECT_EQ(run_beam_bending(s).unstable_level, 1u) << "the upper end must find no equilibrium";
}

// Found by the mutation fuzz: with a vanishing vacuum no load holds, every try of the peak's bisection
// fails, hi falls towards lo = 0 and the bracket never becomes narrow relative to hi. The search stops
// after its bound, ceil(log2(1 / tolerance)) + 1 tries, with the bracket narrower than the tolerance of
// the load it began at.
TEST(BeamBending, ThePeakBisectionEndsWhereNoLoadHolds) {
  BeamBendingSpec s = small_beam();
  s.skin.pressure_MPa = 1e-300;
  s.levels = {1};
  s.peak_tolerance = 0.1;
  s.relax.max_steps = 300;
  const BeamBendingResult r = run_beam_bending(s);
  ASSERT_EQ(r.unstable_level, 1u);
  EXPECT_EQ(r.peak_lower, 0.0);
  EXPECT_GT(r.peak_upper, 0.0);
  EXPECT_LE(r.peak_upper, std::ldexp(1.0, -5)) << "5 = ceil(log2(1 / 0.1)) + 1 halvings of the bracket [0, 1]";
}

TEST(BeamBending, ConstantLengthKeepsTheSkinLengthAndElasticKeepsItsLaw) {
  BeamBendingSpec s = small_beam();
  s.levels = {0.5, 1.0};
  s.skin.mode = dem::SkinMode::constant_length;
  const BeamBendingResult a = run_beam_bending(s);
  ASSERT_GT(a.skin_lengths.size(), 10u);
  for (double L : a.skin_lengths) EXPECT_NEAR(L, a.skin_lengths.front(), 1e-9 * L);
  s.skin.mode = dem::SkinMode::elastic;
  s.skin.axial_stiffness_N_per_mm = 500;
  s.skin.rest_length_mm = 0.999 * a.skin_lengths.front();
  const BeamBendingResult b = run_beam_bending(s);
  for (std::size_t k = 0; k < b.skin_lengths.size(); ++k) {
    const double T = 500 * (b.skin_lengths[k] - *s.skin.rest_length_mm) / *s.skin.rest_length_mm;
    EXPECT_NEAR(T, b.skin_radii[k] * 0.1, 1e-9 * b.skin_radii[k] * 0.1) << k;
  }
  EXPECT_GT(a.flexural_rigidity, b.flexural_rigidity);  // inextensible is stiffer
}

TEST(BeamBending, DisplacementControlFollowsTheCurve) {
  BeamBendingSpec s = small_beam();
  s.control = BeamControl::displacement;
  s.levels = {0.05, 0.2, 0.3, 0.4};  // 0.05 mm only sets the beam onto its supports: no resolved load
  s.snapshot_levels = {0};
  const BeamBendingResult r = run_beam_bending(s);
  ASSERT_EQ(r.load.size(), 5u);
  EXPECT_LT(r.load[1], r.resolved_load);
  EXPECT_EQ(r.slope_levels, (std::vector<std::size_t>{2, 3}));
  for (std::size_t k = 1; k < r.load.size(); ++k) EXPECT_GT(r.load[k], r.load[k - 1]);
  const double static_EI = static_network_EI(s, r);
  std::printf("EI under displacement control: DEM %.6e, static network %.6e N mm^2/mm, ratio %.6f\n",
              r.flexural_rigidity, static_EI, r.flexural_rigidity / static_EI);
  EXPECT_NEAR(r.flexural_rigidity / static_EI, 1.0, 2e-3);  // the same tolerance and reasons as under load control
}

}  // namespace
}  // namespace vac::protocols

#include "core/input_error.hpp"
#include "protocols/bending_scene.hpp"

namespace vac::protocols {
namespace {

// The peak's bisection is bounded by its tolerance (ceil(log2(1 / tolerance)) tries), so a scene may not
// ask for a tolerance below 1e-6 (20 tries, each a level's run), and 1e-6 itself is taken.
TEST(BendingScene, ThePeakToleranceHasAFloorThatBoundsTheBisection) {
  const std::string beam =
      "[beam]\nrows = 2\ncolumns = 6\nradius_mm = 10.0\n[skin]\nskin_radius_mm = 8.0\n[bending]\nlevels = "
      "[1.0]\npeak_tolerance = ";
  EXPECT_DOUBLE_EQ(read_bending_scene_text(beam + "1e-6\n", "ok.toml").spec.peak_tolerance, 1e-6);
  for (const char* bad : {"9.9e-7", "1e-300", "1.0"}) {
    try {
      read_bending_scene_text(beam + bad + "\n", "bad.toml");
      ADD_FAILURE() << bad << " taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("must lie in [1e-6, 1)"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vac::protocols
