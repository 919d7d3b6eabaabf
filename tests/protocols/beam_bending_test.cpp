// Beam bending: contacts open first on the tensile side at midspan, the small-load response is
// linear, and the skin modes keep their laws at every update.
#include <gtest/gtest.h>

#include <cmath>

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
  return s;
}

TEST(BeamBending, ContactsOpenFirstOnTheTensileSideAtMidspan) {
  const BeamBendingResult r = run_beam_bending(small_beam());
  ASSERT_TRUE(r.first_opening_load.has_value()) << "no contact opened up to 10 N/mm";
  ASSERT_FALSE(r.first_openings.empty());
  for (const ContactOpening& o : r.first_openings) {
    EXPECT_TRUE(o.tensile_side) << o.i << "-" << o.j << " at y = " << o.midpoint.y;
    EXPECT_LE(std::fabs(o.midpoint.x - r.span_mm / 2), r.span_mm / 6) << o.i << "-" << o.j << " at x = " << o.midpoint.x;
  }
  EXPECT_LE(std::fabs(r.linearity), 0.01);  // delta proportional to F at small loads, to 1 %
  EXPECT_GT(r.flexural_rigidity, 0);
  // Deflection grows with load.
  for (std::size_t k = 1; k < r.deflection.size(); ++k) EXPECT_GT(r.deflection[k], r.deflection[k - 1]);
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
  s.levels = {0.05, 0.1, 0.2};
  const BeamBendingResult r = run_beam_bending(s);
  ASSERT_EQ(r.load.size(), 4u);
  for (std::size_t k = 1; k < r.load.size(); ++k) EXPECT_GT(r.load[k], r.load[k - 1]);
  EXPECT_GT(r.flexural_rigidity, 0);
}

}  // namespace
}  // namespace vac::protocols
