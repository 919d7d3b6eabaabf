#include "analytic/edge_particle.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>

#include "analytic/compensated.hpp"
#include "core/concat.hpp"
#include "core/input_error.hpp"
#include "analytic/prestress_kernels.hpp"
#include "analytic/triangle_angle.hpp"

namespace vac {
AngleAndComplement skin_contact_angle(double R_i, double R_j, double d, double R_s, const char* pair, double unit) {
  // Triangle i, j, c: sides a = |ic| = R_i + R_s and b = |ij| = d enclose beta; c = |jc| = R_j + R_s.
  // The factors use the exact differences a - c = R_i - R_j and a + c - b = 2 R_s + (R_i + R_j - d).
  HalfAngleFactors f;
  f.c_minus_a_plus_b = accurate_sum(d, -R_i, R_j);
  f.c_plus_a_minus_b = accurate_sum(2.0 * R_s, R_i, R_j, -d);
  f.a_plus_b_minus_c = accurate_sum(d, R_i, -R_j);
  f.a_plus_b_plus_c = d + R_i + R_j + 2.0 * R_s;
  if (f.c_plus_a_minus_b < 0.0) {
    const std::string p(pair);
    throw InputError("gap " + p + " = " + format_number((d - R_i - R_j) * unit) + " mm is wider than 2 R_s;" + p + " = " +
                     format_number(2.0 * R_s * unit) + " mm: no skin arc of that radius touches both particles");
  }
  if (f.c_minus_a_plus_b < 0.0 || f.a_plus_b_minus_c < 0.0) {
    const std::string p(pair);
    throw InputError("centre distance " + p + " = " + format_number(d * unit) + " mm is less than the difference of the radii (" +
                     format_number(std::fabs(R_i - R_j) * unit) + " mm): one particle lies inside the other");
  }
  const HalfAngleLegs legs = half_angle_legs(f);
  const double beta = angle_from_legs(legs);
  const double complement = complement_by_subtraction(beta);
  if (std::fabs(complement) >= subtract_above_rad) return {beta, complement};
  // Near a right angle: x^2 - y^2 = 2 (a^2 + b^2 - c^2) = 2 (d^2 + (R_i - R_j)(R_i + R_j + 2 R_s)), from
  // exact products.
  const SumWithError delta = two_sum(R_i, -R_j);
  const double sigma = R_i + R_j + 2.0 * R_s;
  const SumWithError dd = two_product(d, d);
  const SumWithError ds = two_product(delta.sum, sigma);
  const double cos_numerator = accurate_sum(dd.sum, ds.sum, dd.error + ds.error + delta.error * sigma);
  return {beta, complement_from_legs(legs, 2.0 * cos_numerator)};
}

AngleAndComplement configuration_angle(double d_ij, double d_ik, double d_jk, double unit) {
  HalfAngleFactors f;
  f.c_minus_a_plus_b = accurate_sum(d_jk, -d_ij, d_ik);
  f.c_plus_a_minus_b = accurate_sum(d_jk, d_ij, -d_ik);
  f.a_plus_b_minus_c = accurate_sum(d_ij, d_ik, -d_jk);
  f.a_plus_b_plus_c = d_ij + d_ik + d_jk;
  if (!f.is_triangle()) {
    throw InputError("distances d_ij = " + format_number(d_ij * unit) + " mm, d_ik = " + format_number(d_ik * unit) +
                     " mm, d_jk = " + format_number(d_jk * unit) + " mm violate the triangle inequality");
  }
  const HalfAngleLegs legs = half_angle_legs(f);
  const double gamma = angle_from_legs(legs);
  return {gamma, supplement_from_legs(legs, gamma)};
}

CoveredAngle covered_angle(const AngleAndComplement& gamma, const AngleAndComplement& beta_ij,
                           const AngleAndComplement& beta_ik) {
  CoveredAngle a;
  a.gamma = gamma.angle;
  a.beta_ij = beta_ij.angle;
  a.beta_ik = beta_ik.angle;
  a.alpha = accurate_sum(gamma.complement, beta_ij.complement, beta_ik.complement);
  a.uncovered = accurate_sum(gamma.angle, beta_ij.angle, beta_ik.angle);
  // gamma itself is the better-known term when it is small, pi - (pi - gamma) when it is close to pi.
  a.pi_minus_alpha = gamma.angle <= 0.5 * std::numbers::pi
                         ? accurate_sum(gamma.angle, -beta_ij.complement, -beta_ik.complement)
                         : accurate_sum(std::numbers::pi, -gamma.complement, -beta_ij.complement, -beta_ik.complement) + pi_lo;
  if (!(a.alpha > 0.0)) {
    throw InputError("the skin does not reach particle i: gamma + beta_ij + beta_ik = " +
                     format_number(gamma.angle + beta_ij.angle + beta_ik.angle) + " rad >= 2 pi");
  }
  return a;
}

EdgeParticleForces forces_from_angles(const CoveredAngle& angles, double R_i, double Rs_ij, double Rs_ik,
                                      double P_v) {
  EdgeParticleForces f;
  f.angles = angles;
  const HalfAngle half = half_angle(angles.alpha, angles.pi_minus_alpha, angles.uncovered);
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

namespace {

// The closed forms are homogeneous: angles depend on length ratios only, forces on lengths x P_v, the
// torque on lengths^2 x P_v. So they are evaluated on lengths divided by 4^k, the even power of two at or
// below the largest input length (exact in binary floating point: results are bit for bit the same
// where nothing overflows), and multiplied back. 2 R_p of R_p = 3e307 mm then no longer overflows.
double length_scale(std::initializer_list<double> lengths) {
  double largest = 0;
  for (double l : lengths) largest = std::max(largest, l);
  // ilogb is floor(log2) exactly (log2 may round up just below a power of two; either is a power of 4).
  const int exponent = std::ilogb(largest);
  return std::ldexp(1.0, 2 * (exponent >= 0 ? exponent / 2 : -((1 - exponent) / 2)));
}

void scale_forces(EdgeParticleForces& f, double scale, double P_v) {
  for (double* v : {&f.F_dir, &f.F_s_ij, &f.F_s_ik, &f.F_indir, &f.F_v, &f.F_bisector, &f.F_across}) *v *= scale;
  f.M = f.M * scale * scale;  // in that order: 0 x scale^2 would be 0 x inf for scale = 2^1020
  for (double v : {f.F_dir, f.F_s_ij, f.F_s_ik, f.F_indir, f.F_v, f.F_across, f.M})
    if (!std::isfinite(v))
      throw InputError("P_v = " + format_number(P_v) + " MPa on lengths of up to " + format_number(scale * 4) +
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
  const double f = length_scale({g.R_i, g.R_j, g.R_k, g.d_ij, g.d_ik, g.d_jk, g.Rs_ij, g.Rs_ik});
  const CoveredAngle a = covered_angle(configuration_angle(g.d_ij / f, g.d_ik / f, g.d_jk / f, f),
                                       skin_contact_angle(g.R_i / f, g.R_j / f, g.d_ij / f, g.Rs_ij / f, "i-j", f),
                                       skin_contact_angle(g.R_i / f, g.R_k / f, g.d_ik / f, g.Rs_ik / f, "i-k", f));
  EdgeParticleForces forces = forces_from_angles(a, g.R_i / f, g.Rs_ij / f, g.Rs_ik / f, P_v);
  scale_forces(forces, f, P_v);
  return forces;
}

RegularEdgeForces evaluate_regular_edge_particle(double R_p, double gamma, double R_s, double P_v) {
  require_positive_finite("R_p", R_p, "mm");
  require_positive_finite("R_s", R_s, "mm");
  require_positive_finite("P_v", P_v, "MPa");
  if (!std::isfinite(gamma) || !(gamma > 0.0) || !(gamma < 2.0 * std::numbers::pi)) {
    throw InputError("gamma = " + format_number(gamma) + " rad: must lie strictly between 0 and 2 pi");
  }
  const double f = length_scale({R_p, R_s});
  R_p /= f, R_s /= f;
  // Touching equal disks, d = 2 R_p: tan(beta/2) = y/x = sqrt(R_s / (2 R_p + R_s)), so x^2 - y^2 = 2 R_p
  // exactly and neither beta nor pi/2 - beta suffers cancellation.
  const double y = std::sqrt(R_s), x = std::sqrt(2.0 * R_p + R_s);
  const AngleAndComplement beta{2.0 * fast_atan2(y, x), 2.0 * fast_atan2(2.0 * R_p, (x + y) * (x + y))};
  // pi - gamma from the unevaluated sum pi = pi_hi + pi_lo; pi_hi - gamma is exact for gamma near pi.
  const AngleAndComplement configuration{gamma, (std::numbers::pi - gamma) + pi_lo};
  const CoveredAngle a = covered_angle(configuration, beta, beta);
  RegularEdgeForces r;
  r.forces = forces_from_angles(a, R_p, R_s, R_s, P_v);
  scale_forces(r.forces, f, P_v);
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
