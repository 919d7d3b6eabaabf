// The closed forms against a 50-digit evaluation of the plain law of cosines (acos and all), on the
// same double inputs. At 50 digits acos near +-1 still leaves > 30 correct digits, so the reference
// is exact for our purpose; the double code must not lose what the plain formulas lose in double.
//
// Tolerances, as the issue sets them and why they are reachable: angles within 1e-14 rad (about 50
// ulps of pi; the code's error is a few ulps); forces within 1e-12 relative, or 1e-14 (R_p + R_s) P_v
// absolute where the force is smaller than that (a force that small is the product of a tiny angle
// and a huge radius, and its absolute error is what matters to a sum of forces).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "analytic/edge_particle.hpp"
#include "core/input_error.hpp"

namespace vac {
namespace {

using Real = boost::multiprecision::cpp_bin_float_50;

struct Reference {
  bool valid = false;
  Real gamma, beta_ij, beta_ik, alpha, F_dir, F_indir, F_v, F_across, M;
};

Real beta_reference(Real Ri, Real Rj, Real d, Real Rs) {
  const Real a = Ri + Rs, c = Rj + Rs;
  return acos((d * d + a * a - c * c) / (2 * d * a));
}

Reference reference(const EdgeParticleGeometry& g, double pressure) {
  Reference r;
  const Real Ri = g.R_i, Rj = g.R_j, Rk = g.R_k, dij = g.d_ij, dik = g.d_ik, djk = g.d_jk;
  const Real Rsij = g.Rs_ij, Rsik = g.Rs_ik, P = pressure;
  if (dij + dik < djk || dij + djk < dik || dik + djk < dij) return r;
  if (Ri + Rj + 2 * Rsij < dij || Ri + Rk + 2 * Rsik < dik) return r;
  if (abs(Ri - Rj) > dij || abs(Ri - Rk) > dik) return r;
  r.gamma = acos((dij * dij + dik * dik - djk * djk) / (2 * dij * dik));
  r.beta_ij = beta_reference(Ri, Rj, dij, Rsij);
  r.beta_ik = beta_reference(Ri, Rk, dik, Rsik);
  r.alpha = 2 * boost::math::constants::pi<Real>() - r.gamma - r.beta_ij - r.beta_ik;
  if (r.alpha <= 0) return r;
  r.valid = true;
  const Real s = sin(r.alpha / 2);
  r.F_dir = 2 * Ri * P * s;
  r.F_indir = (Rsij + Rsik) * P * s;
  r.F_v = r.F_dir + r.F_indir;
  r.F_across = (Rsik - Rsij) * P * cos(r.alpha / 2);
  r.M = (Rsik - Rsij) * P * Ri;
  return r;
}

struct Stats {
  int cases = 0, invalid_agreed = 0;
  double worst_angle = 0, worst_force_rel = 0, worst_force_rel_unallowed = 0;
};

void compare(const EdgeParticleGeometry& g, double pressure, Stats& stats) {
  const Reference ref = reference(g, pressure);
  ++stats.cases;
  if (!ref.valid) {
    EXPECT_THROW(evaluate_edge_particle(g, pressure), InputError)
        << "R=" << g.R_i << "," << g.R_j << "," << g.R_k << " d=" << g.d_ij << "," << g.d_ik << "," << g.d_jk
        << " Rs=" << g.Rs_ij;
    ++stats.invalid_agreed;
    return;
  }
  const EdgeParticleForces f = evaluate_edge_particle(g, pressure);
  auto angle_ok = [&](const char* what, double got, const Real& want) {
    const double err = std::fabs(got - static_cast<double>(want));
    stats.worst_angle = std::max(stats.worst_angle, err);
    EXPECT_LE(err, 1e-14) << what << ": expected " << static_cast<double>(want) << " got " << got << " (R_i=" << g.R_i
                          << " R_j=" << g.R_j << " R_k=" << g.R_k << " d_ij=" << g.d_ij << " d_jk=" << g.d_jk
                          << " R_s=" << g.Rs_ij << ")";
  };
  angle_ok("gamma", f.angles.gamma, ref.gamma);
  angle_ok("beta_ij", f.angles.beta_ij, ref.beta_ij);
  angle_ok("beta_ik", f.angles.beta_ik, ref.beta_ik);
  angle_ok("alpha", f.angles.alpha, ref.alpha);
  const double scale = 1e-14 * (g.R_i + std::max(g.Rs_ij, g.Rs_ik)) * pressure;
  auto force_ok = [&](const char* what, double got, const Real& want_real) {
    const double want = static_cast<double>(want_real);
    const double err = std::fabs(got - want);
    // Beyond the limits: the sine and cosine of alpha/2 come from turns with no cancellation
    // where they are small, so every force keeps its relative accuracy even where the absolute allowance
    // below would excuse it (a force at alpha near pi, 2 pi or 0). 2e-14 is about 90 ulps, five times
    // the worst measured (3.8e-15, forces of a few terms each a few ulps).
    const double rel_unallowed = want == 0.0 ? (err == 0.0 ? 0.0 : INFINITY) : err / std::fabs(want);
    stats.worst_force_rel_unallowed = std::max(stats.worst_force_rel_unallowed, rel_unallowed);
    EXPECT_LE(rel_unallowed, 2e-14) << what << " (no absolute allowance): expected " << want << " got " << got
                                    << " (R_i=" << g.R_i << " R_j=" << g.R_j << " R_k=" << g.R_k << " d_ij=" << g.d_ij
                                    << " d_jk=" << g.d_jk << " R_s=" << g.Rs_ij << " alpha=" << f.angles.alpha << ")";
    if (std::fabs(want) < scale) {
      EXPECT_LE(err, scale) << what << ": expected " << want << " got " << got;
      return;
    }
    const double rel = err / std::fabs(want);
    stats.worst_force_rel = std::max(stats.worst_force_rel, rel);
    EXPECT_LE(rel, 1e-12) << what << ": expected " << want << " got " << got << " (R_i=" << g.R_i << " R_j=" << g.R_j
                          << " R_k=" << g.R_k << " d_ij=" << g.d_ij << " d_jk=" << g.d_jk << " R_s=" << g.Rs_ij
                          << " alpha=" << f.angles.alpha << ")";
  };
  force_ok("F_dir", f.F_dir, ref.F_dir);
  force_ok("F_indir", f.F_indir, ref.F_indir);
  force_ok("F_v", f.F_v, ref.F_v);
  force_ok("F_across", f.F_across, ref.F_across);
  force_ok("M", f.M, ref.M);
}

// d_jk for a configuration angle gamma between d_ij and d_ik, rounded once from 50 digits.
double third_side(double d_ij, double d_ik, double gamma) {
  const Real a = d_ij, b = d_ik;
  return static_cast<double>(sqrt(a * a + b * b - 2 * a * b * cos(Real(gamma))));
}

TEST(EdgeParticlePrecision, SweepAgainstFiftyDigits) {
  const double R_i = 50.0, pressure = 0.1;
  std::vector<double> skin_ratios;
  for (int e = -12; e <= 12; e += 2) skin_ratios.push_back(std::pow(10.0, e));
  const double gammas[] = {
      1e-6, 1e-3, 0.5, std::numbers::pi / 3, 2.0, 3.0, std::numbers::pi - 1e-6, std::numbers::pi - 1e-9};
  const double radius_ratios[] = {1e-2, 1.0, 1e2};
  const double contact[] = {0.0, -0.01, 0.01};  // touching, 1 % overlap, 1 % gap of R_i + R_j
  Stats stats;
  for (double rs_ratio : skin_ratios)
    for (double gamma : gammas)
      for (double rj_ratio : radius_ratios)
        for (double rk_ratio : {1.0, 0.5, 3.0})
          for (double c : contact) {
            EdgeParticleGeometry g;
            g.R_i = R_i;
            g.R_j = R_i * rj_ratio;
            g.R_k = R_i * rk_ratio;
            g.d_ij = (g.R_i + g.R_j) * (1 + c);
            g.d_ik = (g.R_i + g.R_k) * (1 + c);
            g.d_jk = third_side(g.d_ij, g.d_ik, gamma);
            g.Rs_ij = g.Rs_ik = R_i * rs_ratio;
            compare(g, pressure, stats);
          }
  // Unequal skin radii on the two sides, for the torque and the across-bisector force.
  for (double rs_ratio : skin_ratios)
    for (double gamma : gammas) {
      EdgeParticleGeometry g{
          R_i, R_i, R_i, 2 * R_i, 2 * R_i, third_side(2 * R_i, 2 * R_i, gamma), R_i * rs_ratio, R_i * rs_ratio * 3.7};
      compare(g, pressure, stats);
    }
  std::printf(
      "%d cases (%d invalid, refused as the reference says); worst angle error %.3g rad, worst force "
      "relative error %.3g (%.3g without the absolute allowance)\n",
      stats.cases, stats.invalid_agreed, stats.worst_angle, stats.worst_force_rel, stats.worst_force_rel_unallowed);
  EXPECT_GT(stats.cases - stats.invalid_agreed, 1000);
}

// Lengths at the ends of the range of a double. A neighbour, its distance and its skin arc 1e-200 times
// the size of the rest (and subnormal, 1e-310 mm, beside lengths of 1 mm): the exact products of beta's
// complement and the legs of that triangle would underflow unless it is evaluated at its own size (one
// such case gave alpha = 2.2e-16 rad instead of 0.186). And whole geometries from 2^-430 mm to 1e300 mm,
// on both sides of where the evaluation stops scaling (the largest length in [2^-400, 2^400] mm), with
// P_v = 0.1 MPa mm / length so the forces and the torque stay in range. The limits are the sweep's.
TEST(EdgeParticlePrecision, LengthsAtTheEndsOfTheRangeAgainstFiftyDigits) {
  Stats stats;
  for (double tiny : {1e-200, 1e-310})
    for (double gamma : {1e-3, 0.5, 2.0, 3.0, std::numbers::pi - 1e-6})
      for (double rs_small : {1e-2, 1.0, 1e2})
        for (double rs_big : {1e-3, 1.0, 1e3}) {
          EdgeParticleGeometry g;
          g.R_i = tiny, g.R_j = 0.7 * tiny, g.d_ij = g.R_i + g.R_j, g.Rs_ij = rs_small * tiny;
          g.R_k = 1.0, g.d_ik = g.R_i + g.R_k, g.Rs_ik = rs_big;
          g.d_jk = third_side(g.d_ij, g.d_ik, gamma);
          compare(g, 0.1, stats);
        }
  // A neighbour 1e-320 mm from i's centre: the legs of i's configuration triangle and of the skin contact
  // i-j are near 1e-160, their squares subnormal with a dozen bits.
  for (double gamma : {0.5, 2.0})
    for (double rs : {1e-3, 1.0, 1e3}) {
      EdgeParticleGeometry g{1.0, 1.0, 1.0, 1e-320, 2.0, 0.0, rs, rs};
      g.d_jk = third_side(g.d_ij, g.d_ik, gamma);
      compare(g, 0.1, stats);
    }
  for (double size : {0x1p-430, 1e-100, 1.0, 1e100, 0x1p410, 1e300})
    for (double gamma : {1e-6, 0.5, 2.0, std::numbers::pi - 1e-9})
      for (double rs_ratio : {1e-12, 1.0, 1e12}) {
        EdgeParticleGeometry g;
        g.R_i = size, g.R_j = 0.5 * size, g.R_k = 3.0 * size;
        g.d_ij = g.R_i + g.R_j, g.d_ik = 1.01 * (g.R_i + g.R_k), g.d_jk = third_side(g.d_ij, g.d_ik, gamma);
        g.Rs_ij = rs_ratio * size, g.Rs_ik = 3.7 * rs_ratio * size;
        if (!(g.Rs_ik < 1e307)) continue;
        compare(g, 0.1 / size, stats);
      }
  std::printf(
      "%d cases (%d invalid); worst angle error %.3g rad, worst force relative error %.3g (%.3g without the "
      "absolute allowance)\n",
      stats.cases, stats.invalid_agreed, stats.worst_angle, stats.worst_force_rel, stats.worst_force_rel_unallowed);
  EXPECT_GT(stats.cases - stats.invalid_agreed, 100);
}

// The gaps both tests below sweep: skin radii 1e-12..1e12 times R_i, radius ratios 1e-2..1e2, and centre
// distances from overlapping to a gap of nearly 2 R_s. `test(R_i, R_j, d, R_s)` for each.
template <class Test>
int for_each_gap(Test&& test) {
  int cases = 0;
  for (int e = -12; e <= 12; e += 2)
    for (double rj_ratio : {1e-2, 0.3, 1.0, 7.0, 1e2})
      for (double place : {-0.01, 0.0, 0.01, 0.5, 0.999999}) {
        const double R_i = 50.0, R_j = R_i * rj_ratio, R_s = R_i * std::pow(10.0, e);
        // place < 0.5: overlap (< 0), touching (0) or a gap of place (R_i + R_j); else that fraction of 2 R_s.
        const double d = place < 0.5 ? (R_i + R_j) * (1 + place) : R_i + R_j + 2.0 * R_s * place;
        if (!(d < R_i + R_j + 2.0 * R_s)) continue;  // a 1 % gap that a small R_s does not span
        test(R_i, R_j, d, R_s);
        ++cases;
      }
  return cases;
}

// Both ends of a gap from one set of factors (what the skin's evaluation uses): i's end is
// skin_contact_angle's to the bit, and j's end, angle and complement, is within 1e-14 rad of the 50-digit
// law of cosines.
TEST(EdgeParticlePrecision, BothEndsOfAGapAgainstFiftyDigits) {
  const Real half_pi = boost::math::constants::half_pi<Real>();
  double worst = 0;
  const int cases = for_each_gap([&](double R_i, double R_j, double d, double R_s) {
    const GapContactAngles both = skin_contact_angles(R_i, R_j, d, R_s);
    const AngleAndComplement single = skin_contact_angle(R_i, R_j, d, R_s);
    EXPECT_EQ(both.at_i.angle, single.angle);
    EXPECT_EQ(both.at_i.complement, single.complement);
    const Real beta_j = beta_reference(R_j, R_i, d, R_s);
    const double angle_error = std::fabs(both.at_j.angle - static_cast<double>(beta_j));
    const double complement_error = std::fabs(both.at_j.complement - static_cast<double>(half_pi - beta_j));
    EXPECT_LE(angle_error, 1e-14) << "R_j " << R_j << " d " << d << " R_s " << R_s;
    EXPECT_LE(complement_error, 1e-14) << "R_j " << R_j << " d " << d << " R_s " << R_s;
    worst = std::max({worst, angle_error, complement_error});
  });
  std::printf("%d gaps; worst error at j's end %.3g rad\n", cases, worst);
}

// The turns (cos beta, sin beta) the skin's evaluation rotates by, against the cosine and sine of the
// 50-digit beta at both ends, over the same gaps. Within 2e-15 absolute: the legs carry about an ulp each
// and the ratio t, 1 + t^2, its reciprocal and the products another half ulp each, with |d(cos, sin)/dt|
// <= 2, so about 10 ulps of 1.
TEST(EdgeParticlePrecision, TheTurnsOfBothEndsAgainstFiftyDigits) {
  double worst = 0;
  const int cases = for_each_gap([&](double R_i, double R_j, double d, double R_s) {
    const GapContactAngles both = skin_contact_angles(R_i, R_j, d, R_s);
    const Real beta_i = beta_reference(R_i, R_j, d, R_s), beta_j = beta_reference(R_j, R_i, d, R_s);
    const double errors[] = {std::fabs(both.turn_at_i.x - static_cast<double>(cos(beta_i))),
                             std::fabs(both.turn_at_i.y - static_cast<double>(sin(beta_i))),
                             std::fabs(both.turn_at_j.x - static_cast<double>(cos(beta_j))),
                             std::fabs(both.turn_at_j.y - static_cast<double>(sin(beta_j)))};
    for (double error : errors) {
      EXPECT_LE(error, 2e-15) << "R_j " << R_j << " d " << d << " R_s " << R_s;
      worst = std::max(worst, error);
    }
  });
  std::printf("%d gaps; worst turn error %.3g\n", cases, worst);
}

}  // namespace
}  // namespace vac
