#include "analytic/edge_particle.hpp"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "analytic/compensated.hpp"
#include "analytic/prestress_kernels.hpp"
#include "analytic/triangle_angle.hpp"
#include "core/concat.hpp"
#include "core/input_error.hpp"

namespace vac {
namespace {

[[noreturn, gnu::cold, gnu::noinline]] void throw_gap_wider_than_skin(double R_i, double R_j, double d, double R_s,
                                                                      const char* pair, double unit) {
  const std::string p(pair);
  throw InputError("gap " + p + " = " + format_number((d - R_i - R_j) * unit) + " mm is wider than 2 R_s;" + p + " = " +
                   format_number(2.0 * R_s * unit) + " mm: no skin arc of that radius touches both particles");
}

[[noreturn, gnu::cold, gnu::noinline]] void throw_one_inside_the_other(double R_i, double R_j, double d,
                                                                       const char* pair, double unit) {
  const std::string p(pair);
  throw InputError("centre distance " + p + " = " + format_number(d * unit) +
                   " mm is less than the difference of the radii (" + format_number(std::fabs(R_i - R_j) * unit) +
                   " mm): one particle lies inside the other");
}

[[noreturn, gnu::cold, gnu::noinline]] void throw_skin_misses_particle(double uncovered) {
  throw InputError("the skin does not reach particle i: gamma + beta_ij + beta_ik = " + format_number(uncovered) +
                   " rad >= 2 pi");
}

[[noreturn, gnu::cold, gnu::noinline]] void throw_not_a_triangle(double d_ij, double d_ik, double d_jk, double unit) {
  throw InputError("distances d_ij = " + format_number(d_ij * unit) + " mm, d_ik = " + format_number(d_ik * unit) +
                   " mm, d_jk = " + format_number(d_jk * unit) + " mm violate the triangle inequality");
}

// Triangle i, j, c: sides a = |ic| = R_i + R_s and b = |ij| = d enclose beta; c = |jc| = R_j + R_s.
// The factors use the exact differences a - c = R_i - R_j and a + c - b = 2 R_s + (R_i + R_j - d).
[[gnu::always_inline]] inline HalfAngleFactors skin_contact_factors(double R_i, double R_j, double d, double R_s,
                                                                    const char* pair, double unit) {
  HalfAngleFactors f;
  f.c_minus_a_plus_b = accurate_sum(d, -R_i, R_j);
  f.c_plus_a_minus_b = accurate_sum(2.0 * R_s, R_i, R_j, -d);
  f.a_plus_b_minus_c = accurate_sum(d, R_i, -R_j);
  f.a_plus_b_plus_c = d + R_i + R_j + 2.0 * R_s;
  if (f.c_plus_a_minus_b < 0.0) throw_gap_wider_than_skin(R_i, R_j, d, R_s, pair, unit);
  if (f.c_minus_a_plus_b < 0.0 || f.a_plus_b_minus_c < 0.0) throw_one_inside_the_other(R_i, R_j, d, pair, unit);
  return f;
}

// A triangle's angles depend on the ratios of its sides alone. One whose size is below 2^-400 (sides that
// far below the largest length of an evaluation, or subnormal ones) is evaluated on its sides times the
// power of two that brings its size into [1, 2): its legs would be subnormal and round, and the exact
// products below would underflow. Above 2^-400 a product can underflow only for a side d below 2^-484 (a
// neighbour almost at i's centre): what it loses, under d^2, is under d / size of the (x + y)^2 >= 4ab
// it is compared with, an absolute error in the angle far below an ulp.
[[gnu::always_inline]] inline double tiny_triangle_up(double size) {
  if (!(size < 0x1p-400)) return 1.0;
  return std::ldexp(1.0, std::min(-std::ilogb(size), 1000));
}

// The legs of the triangle of one skin contact, and what beta's complement and the covered angle's turns
// need besides: adjacent - opposite (cos(beta/2) - sin(beta/2) times their hypotenuse), relatively
// accurate near a right angle too. Near a right angle is where |pi/2 - beta| < subtract_above_rad, told
// from the legs (tan((pi/2 - beta)/2) = (x - y)/(x + y)) so nothing waits for beta's atan2. There
// x^2 - y^2 = 2 (a^2 + b^2 - c^2) = 2 (d^2 + (R_i - R_j)(R_i + R_j + 2 R_s)) comes from exact products.
struct SkinContactLegs {
  HalfAngleLegs legs;
  double legs_difference = 0;  // adjacent - opposite
  double x2_minus_y2 = 0;      // adjacent^2 - opposite^2, where near_right
  bool near_right = false;
};
inline constexpr double tan_half_subtract_above = 0.25534192122103627;  // tan(subtract_above_rad / 2)

// R_i, R_j, d and R_s in the units of the legs.
[[gnu::always_inline]] inline SkinContactLegs skin_contact_legs(const HalfAngleLegs& legs, double R_i, double R_j,
                                                                double d, double R_s) {
  SkinContactLegs t{legs, legs.adjacent - legs.opposite, 0.0, false};
  const double sum = legs.adjacent + legs.opposite;
  if (std::fabs(t.legs_difference) >= tan_half_subtract_above * sum) return t;
  const SumWithError delta = two_sum(R_i, -R_j);
  const double sigma = R_i + R_j + 2.0 * R_s;
  const SumWithError dd = two_product(d, d);
  const SumWithError ds = two_product(delta.sum, sigma);
  t.x2_minus_y2 = 2.0 * accurate_sum(dd.sum, ds.sum, dd.error + ds.error + delta.error * sigma);
  t.legs_difference = t.x2_minus_y2 / sum;
  t.near_right = true;
  return t;
}

// beta at i, and pi/2 - beta.
[[gnu::always_inline]] inline AngleAndComplement skin_contact_angle_of(const SkinContactLegs& t) {
  const double beta = angle_from_legs(t.legs);
  return {beta, t.near_right ? complement_from_legs(t.legs, t.x2_minus_y2) : complement_by_subtraction(beta)};
}

[[gnu::always_inline]] inline SkinContactLegs skin_contact_legs_inline(double R_i, double R_j, double d, double R_s,
                                                                       const char* pair, double unit) {
  const double up = tiny_triangle_up(R_i + R_j + 2.0 * R_s);  // at least d, or the gap is wider than the skin
  if (up != 1.0) R_i *= up, R_j *= up, d *= up, R_s *= up, unit /= up;
  return skin_contact_legs(half_angle_legs(skin_contact_factors(R_i, R_j, d, R_s, pair, unit)), R_i, R_j, d, R_s);
}

[[gnu::always_inline]] inline AngleAndComplement skin_contact_angle_inline(double R_i, double R_j, double d, double R_s,
                                                                           const char* pair, double unit) {
  return skin_contact_angle_of(skin_contact_legs_inline(R_i, R_j, d, R_s, pair, unit));
}

[[gnu::always_inline]] inline HalfAngleLegs configuration_legs_inline(double d_ij, double d_ik, double d_jk,
                                                                      double unit) {
  const double up = tiny_triangle_up(d_ij + d_ik + d_jk);
  if (up != 1.0) d_ij *= up, d_ik *= up, d_jk *= up, unit /= up;
  HalfAngleFactors f;
  f.c_minus_a_plus_b = accurate_sum(d_jk, -d_ij, d_ik);
  f.c_plus_a_minus_b = accurate_sum(d_jk, d_ij, -d_ik);
  f.a_plus_b_minus_c = accurate_sum(d_ij, d_ik, -d_jk);
  f.a_plus_b_plus_c = d_ij + d_ik + d_jk;
  if (!f.is_triangle()) throw_not_a_triangle(d_ij, d_ik, d_jk, unit);
  return half_angle_legs(f);
}

[[gnu::always_inline]] inline AngleAndComplement configuration_angle_from_legs(const HalfAngleLegs& legs) {
  const double gamma = angle_from_legs(legs);
  return {gamma, supplement_from_legs(legs, gamma)};
}

[[gnu::always_inline]] inline AngleAndComplement configuration_angle_inline(double d_ij, double d_ik, double d_jk,
                                                                            double unit) {
  return configuration_angle_from_legs(configuration_legs_inline(d_ij, d_ik, d_jk, unit));
}

[[gnu::always_inline]] inline CoveredAngle covered_angle_inline(const AngleAndComplement& gamma,
                                                                const AngleAndComplement& beta_ij,
                                                                const AngleAndComplement& beta_ik) {
  CoveredAngle a;
  a.gamma = gamma.angle;
  a.beta_ij = beta_ij.angle;
  a.beta_ik = beta_ik.angle;
  a.alpha = accurate_sum(gamma.complement, beta_ij.complement, beta_ik.complement);
  a.uncovered = accurate_sum(gamma.angle, beta_ij.angle, beta_ik.angle);
  // gamma itself is the better-known term when it is small, pi - (pi - gamma) when it is close to pi.
  a.pi_minus_alpha =
      gamma.angle <= 0.5 * std::numbers::pi
          ? accurate_sum(gamma.angle, -beta_ij.complement, -beta_ik.complement)
          : accurate_sum(std::numbers::pi, -gamma.complement, -beta_ij.complement, -beta_ik.complement) + pi_lo;
  if (!(a.alpha > 0.0)) throw_skin_misses_particle(gamma.angle + beta_ij.angle + beta_ik.angle);
  return a;
}

[[gnu::always_inline]] inline EdgeParticleForces forces_from_half_angle(const CoveredAngle& angles, HalfAngle half,
                                                                        double R_i, double Rs_ij, double Rs_ik,
                                                                        double P_v) {
  EdgeParticleForces f;
  f.angles = angles;
  f.F_dir = direct_force(R_i, half, P_v);
  f.F_s_ij = skin_force(Rs_ij, P_v);
  f.F_s_ik = skin_force(Rs_ik, P_v);
  f.F_indir = indirect_force(Rs_ij, Rs_ik, half, P_v);
  f.F_v = f.F_dir + f.F_indir;
  f.F_bisector = -f.F_v;
  f.F_across = across_bisector_force(Rs_ij, Rs_ik, half, P_v);
  f.M = skin_torque(R_i, Rs_ij, Rs_ik, P_v);
  return f;
}

[[gnu::always_inline]] inline EdgeParticleForces forces_from_angles_inline(const CoveredAngle& angles, double R_i,
                                                                           double Rs_ij, double Rs_ik, double P_v) {
  return forces_from_half_angle(angles, half_angle(angles.alpha, angles.pi_minus_alpha, angles.uncovered), R_i, Rs_ij,
                                Rs_ik, P_v);
}

// (cos, sin) of theta/2 from tan(theta/2) = opposite / adjacent: the legs over their hypotenuse.
// `per_leg_length` turns another length measured like the legs into the same units (the legs are scaled
// up by 2^600 first where their squares would underflow).
struct HalfTurn {
  Vec2 turn;
  double per_leg_length;
};
[[gnu::always_inline]] inline HalfTurn half_turn(const HalfAngleLegs& l) {
  double x = l.adjacent, y = l.opposite, up = 1.0;
  if (!(std::max(x, y) >= 0x1p-500)) up = 0x1p600, x *= up, y *= up;
  const double inverse = 1.0 / std::sqrt(x * x + y * y);
  return {{x * inverse, y * inverse}, up * inverse};
}

// The turn by the sum of two angles, from the turns by each; and the sine alone.
[[gnu::always_inline]] inline Vec2 compose(Vec2 a, Vec2 b) { return {a.x * b.x - a.y * b.y, a.y * b.x + a.x * b.y}; }
[[gnu::always_inline]] inline double sine_of_sum(Vec2 a, Vec2 b) { return a.y * b.x + a.x * b.y; }
[[gnu::always_inline]] inline Vec2 reverse(Vec2 turn) { return {turn.x, -turn.y}; }

// sin and cos of alpha/2 without alpha, by rotations: each term below is a turn whose cosine and sine are
// ratios of its triangle's legs, each relatively accurate. With A = (pi - gamma)/2 and B, C = pi/4 - beta/2
// for i-j and i-k,
//   alpha/2 = A + B + C,    pi - alpha/2 = gamma/2 + beta_ij/2 + beta_ik/2,
//   (pi - alpha)/2 = beta_ij/2 + beta_ik/2 - A = gamma/2 - B - C.
// Each sine is taken from the sum whose terms are small where the sine is (the forms the covered angle's
// alpha, uncovered and pi_minus_alpha use): pi - alpha/2 beyond alpha = pi, where all three terms are
// positive; (pi - alpha)/2 from beta/2 - A for gamma > pi/2 and from gamma/2 - B - C below.
[[gnu::always_inline]] inline HalfAngle covered_half_angle(const HalfAngleLegs& gamma_legs,
                                                           const SkinContactLegs& ij_contact,
                                                           const SkinContactLegs& ik_contact) {
  constexpr double sqrt_half = 0.70710678118654752440;
  const HalfTurn g = half_turn(gamma_legs), ij = half_turn(ij_contact.legs), ik = half_turn(ik_contact.legs);
  // cos and sin of pi/4 - beta/2: (cos(beta/2) + sin(beta/2), cos(beta/2) - sin(beta/2)) / sqrt 2, the
  // difference from the legs' difference (exact products near a right angle).
  const auto quarter_minus = [](const HalfTurn& half, double difference) {
    return Vec2{sqrt_half * (half.turn.x + half.turn.y), sqrt_half * (difference * half.per_leg_length)};
  };
  const Vec2 A{g.turn.y, g.turn.x}, B = quarter_minus(ij, ij_contact.legs_difference),
                                    C = quarter_minus(ik, ik_contact.legs_difference);
  const double cos_half = g.turn.x < g.turn.y ? sine_of_sum(compose(reverse(A), ij.turn), ik.turn)
                                              : sine_of_sum(compose(g.turn, reverse(B)), reverse(C));
  const double sin_half =
      cos_half >= 0.0 ? sine_of_sum(compose(A, B), C) : sine_of_sum(compose(g.turn, ij.turn), ik.turn);
  return {sin_half, cos_half};
}

// Every step of an evaluation is inlined into evaluate_edge_particle (no struct passed through memory
// between them: an evaluation is about 1300 instructions, and the glue was a fifth of them); the public
// functions below are the same bodies one at a time.
}  // namespace

AngleAndComplement skin_contact_angle(double R_i, double R_j, double d, double R_s, const char* pair, double unit) {
  return skin_contact_angle_inline(R_i, R_j, d, R_s, pair, unit);
}

namespace {

// (cos beta, sin beta) from tan(beta/2) = o/a: with t the smaller leg over the larger, cos beta =
// +-(1 - t)(1 + t)/(1 + t^2) and sin beta = 2t/(1 + t^2). The ratio keeps every intermediate near 1 for
// legs of any size, and (1 - t)(1 + t) is 1 - t^2 without its cancellation near beta = pi/2.
Vec2 turn_from_legs(const HalfAngleLegs& legs) {
  const bool obtuse = legs.opposite > legs.adjacent;
  const double t = obtuse ? legs.adjacent / legs.opposite : legs.opposite / legs.adjacent;
  const double q = 1.0 / (1.0 + t * t);
  const double c = (1.0 - t) * (1.0 + t) * q;
  return {obtuse ? -c : c, 2.0 * t * q};
}

// Both ends' half-angle legs of one gap, and its lengths in the legs' units.
struct GapLegs {
  HalfAngleLegs at_i, at_j;
  double R_i, R_j, d, R_s;
};
[[gnu::always_inline]] inline GapLegs gap_legs(double R_i, double R_j, double d, double R_s, const char* pair,
                                               double unit) {
  const double up = tiny_triangle_up(R_i + R_j + 2.0 * R_s);
  if (up != 1.0) R_i *= up, R_j *= up, d *= up, R_s *= up, unit /= up;
  const HalfAngleFactors at_i = skin_contact_factors(R_i, R_j, d, R_s, pair, unit);
  // Seen from j, d - R_j + R_i and d + R_j - R_i trade places; the other two are symmetric in i and j.
  HalfAngleFactors at_j = at_i;
  at_j.c_minus_a_plus_b = at_i.a_plus_b_minus_c, at_j.a_plus_b_minus_c = at_i.c_minus_a_plus_b;
  return {half_angle_legs(at_i), half_angle_legs(at_j), R_i, R_j, d, R_s};
}

}  // namespace

GapContactAngles skin_contact_angles(double R_i, double R_j, double d, double R_s, const char* pair, double unit) {
  const GapLegs g = gap_legs(R_i, R_j, d, R_s, pair, unit);
  return {skin_contact_angle_of(skin_contact_legs(g.at_i, g.R_i, g.R_j, g.d, g.R_s)),
          skin_contact_angle_of(skin_contact_legs(g.at_j, g.R_j, g.R_i, g.d, g.R_s)), turn_from_legs(g.at_i),
          turn_from_legs(g.at_j)};
}

GapContactTurns skin_contact_turns(double R_i, double R_j, double d, double R_s, const char* pair, double unit) {
  const GapLegs g = gap_legs(R_i, R_j, d, R_s, pair, unit);
  return {turn_from_legs(g.at_i), turn_from_legs(g.at_j)};
}

AngleAndComplement configuration_angle(double d_ij, double d_ik, double d_jk, double unit) {
  return configuration_angle_inline(d_ij, d_ik, d_jk, unit);
}

CoveredAngle covered_angle(const AngleAndComplement& gamma, const AngleAndComplement& beta_ij,
                           const AngleAndComplement& beta_ik) {
  return covered_angle_inline(gamma, beta_ij, beta_ik);
}

EdgeParticleForces forces_from_angles(const CoveredAngle& angles, double R_i, double Rs_ij, double Rs_ik, double P_v) {
  return forces_from_angles_inline(angles, R_i, Rs_ij, Rs_ik, P_v);
}

namespace {

// The closed forms are homogeneous: angles depend on length ratios only, forces on lengths x P_v, the
// torque on lengths^2 x P_v. So where the largest input length is outside [2^-400, 2^400] mm they are
// evaluated on lengths divided by 4^k, the even power of two at or below it (exact in binary floating
// point: results are bit for bit those of an unscaled evaluation where that does not overflow), and
// multiplied back. 2 R_p of R_p = 3e307 mm then no longer overflows. Inside that window nothing is
// scaled, so lengths far below the largest (subnormal ones too) are not rounded by a division.
//
// An evaluation is bound by the latency of its chain of dependent operations, so the scale and its
// inverse come from the exponent bits (no call to ilogb and ldexp, no division), and the largest length
// from a tree of comparisons.
struct LengthScale {
  double scale = 1;    // 4^k [mm per input length]
  double inverse = 0;  // 4^-k where that is normal (so the multiplication is exact), else 0: divide
  double largest = 0;  // the largest input length [mm]
  double operator()(double length) const { return inverse != 0.0 ? length * inverse : length / scale; }
};

LengthScale length_scale(const double (&lengths)[8]) {
  const double largest = std::max(std::max(std::max(lengths[0], lengths[1]), std::max(lengths[2], lengths[3])),
                                  std::max(std::max(lengths[4], lengths[5]), std::max(lengths[6], lengths[7])));
  const int biased = static_cast<int>(std::bit_cast<std::uint64_t>(largest) >> 52) & 0x7ff;
  if (biased >= 1023 - 400 && biased <= 1023 + 400) return {1.0, 1.0, largest};
  if (biased == 0) {
    // Subnormal: ilogb is floor(log2) exactly (log2 may round up just below a power of two).
    const int exponent = std::ilogb(largest);
    return {std::ldexp(1.0, 2 * -((1 - exponent) / 2)), 0.0, largest};
  }
  // floor(log2(largest)) rounded down to an even number, in [-1022, 1022], so 2^even and 2^-even are normal.
  const int exponent = biased - 1023;
  const int even = exponent >= 0 ? exponent / 2 * 2 : -((1 - exponent) / 2) * 2;
  const auto power_of_two = [](int e) { return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52); };
  return {power_of_two(even), power_of_two(-even), largest};
}

void scale_forces(EdgeParticleForces& f, const LengthScale& s, double P_v) {
  const double scale = s.scale;
  f.F_dir *= scale, f.F_s_ij *= scale, f.F_s_ik *= scale, f.F_indir *= scale, f.F_v *= scale, f.F_bisector *= scale,
      f.F_across *= scale;
  f.M = f.M * scale * scale;  // in that order: 0 x scale^2 would be 0 x inf for scale = 2^1020
  // Every length evaluated is below m = max(4, largest) in its units, so every force, scaled or not, is
  // below 4 m P_v and the torque below m^2 P_v: below this bound nothing can have overflowed (an
  // overflowing bound is inf and fails the test).
  const double m = std::max(4.0, s.largest);
  if (16.0 * P_v * m * m < DBL_MAX) return;
  // Integer ands: every test evaluated, no branch each.
  const bool finite = int{std::isfinite(f.F_dir)} & int{std::isfinite(f.F_s_ij)} & int{std::isfinite(f.F_s_ik)} &
                      int{std::isfinite(f.F_indir)} & int{std::isfinite(f.F_v)} & int{std::isfinite(f.F_across)} &
                      int{std::isfinite(f.M)};
  if (!finite)
    throw InputError("P_v = " + format_number(P_v) + " MPa on lengths of up to " + format_number(s.largest) +
                     " mm gives forces or a torque beyond the range of a double (1.8e308)");
}

}  // namespace

EdgeParticleForces evaluate_edge_particle(const EdgeParticleGeometry& geometry, double P_v) {
  const EdgeParticleGeometry& g = geometry;
  require_positive_finite("R_p;i", g.R_i, "mm");
  require_positive_finite("R_p;j", g.R_j, "mm");
  require_positive_finite("R_p;k", g.R_k, "mm");
  require_positive_finite("d_ij", g.d_ij, "mm");
  require_positive_finite("d_ik", g.d_ik, "mm");
  require_positive_finite("d_jk", g.d_jk, "mm");
  require_positive_finite("R_s;i-j", g.Rs_ij, "mm");
  require_positive_finite("R_s;i-k", g.Rs_ik, "mm");
  require_positive_finite("P_v", P_v, "MPa");
  const LengthScale s = length_scale({g.R_i, g.R_j, g.R_k, g.d_ij, g.d_ik, g.d_jk, g.Rs_ij, g.Rs_ik});
  const double f = s.scale;
  const double R_i = s(g.R_i), R_j = s(g.R_j), R_k = s(g.R_k), Rs_ij = s(g.Rs_ij), Rs_ik = s(g.Rs_ik), d_ij = s(g.d_ij),
               d_ik = s(g.d_ik), d_jk = s(g.d_jk);
  const HalfAngleLegs gamma_legs = configuration_legs_inline(d_ij, d_ik, d_jk, f);
  const SkinContactLegs ij = skin_contact_legs_inline(R_i, R_j, d_ij, Rs_ij, "i-j", f);
  const SkinContactLegs ik = skin_contact_legs_inline(R_i, R_k, d_ik, Rs_ik, "i-k", f);
  // The forces' half-angle first: its chain is the longer one, and it needs none of the angles.
  const HalfAngle half = covered_half_angle(gamma_legs, ij, ik);
  const CoveredAngle a = covered_angle_inline(configuration_angle_from_legs(gamma_legs), skin_contact_angle_of(ij),
                                              skin_contact_angle_of(ik));
  EdgeParticleForces forces = forces_from_half_angle(a, half, R_i, Rs_ij, Rs_ik, P_v);
  scale_forces(forces, s, P_v);
  return forces;
}

RegularEdgeForces evaluate_regular_edge_particle(double R_p, double gamma, double R_s, double P_v) {
  require_positive_finite("R_p", R_p, "mm");
  require_positive_finite("R_s", R_s, "mm");
  require_positive_finite("P_v", P_v, "MPa");
  if (!std::isfinite(gamma) || !(gamma > 0.0) || !(gamma < 2.0 * std::numbers::pi)) {
    throw InputError("gamma = " + format_number(gamma) + " rad: must lie strictly between 0 and 2 pi");
  }
  const LengthScale s = length_scale({R_p, R_s, R_p, R_s, R_p, R_s, R_p, R_s});
  R_p = s(R_p), R_s = s(R_s);
  // Touching equal disks, d = 2 R_p: tan(beta/2) = y/x = sqrt(R_s / (2 R_p + R_s)), so x^2 - y^2 = 2 R_p
  // exactly and neither beta nor pi/2 - beta suffers cancellation.
  const double y = std::sqrt(R_s), x = std::sqrt(2.0 * R_p + R_s);
  const AngleAndComplement beta{2.0 * fast_atan2(y, x), 2.0 * fast_atan2(2.0 * R_p, (x + y) * (x + y))};
  // pi - gamma from the unevaluated sum pi = pi_hi + pi_lo; pi_hi - gamma is exact for gamma near pi.
  const AngleAndComplement configuration{gamma, (std::numbers::pi - gamma) + pi_lo};
  const CoveredAngle a = covered_angle_inline(configuration, beta, beta);
  RegularEdgeForces r;
  r.forces = forces_from_angles_inline(a, R_p, R_s, R_s, P_v);
  scale_forces(r.forces, s, P_v);
  r.F_n = r.forces.F_v / (2.0 * std::cos(0.5 * gamma));
  return r;
}

void require_packing_overlap(double R_a, double R_b, double d, std::string_view name) {
  const double overlap = R_a + R_b - d;
  if (overlap > 0.1 * std::min(R_a, R_b))
    throw InputError(concat(name, " = ", format_number(d), " mm: the disks overlap by ", format_number(overlap),
                            " mm, more than 10 % of the smaller radius: not a packing of touching disks"));
}

}  // namespace vac
