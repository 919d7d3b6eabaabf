#pragma once
// The force of one contact between two spheres: Hertz normal force with the 2D law's dashpot, and
// Mindlin's tangential spring with history and a Coulomb cap, written once over a lane type L, so that
// the scalar path (L = double) and a vector path (L = dem::lanes::v2d, two pairs at a time) run the same
// operations in the same order and give the same bits (tests/dem/contact_force_3d_test.cpp).
//
// Normal (n unit, i -> j; overlap delta): F_el = K delta^(3/2), K = (4/3) E* sqrt(R*) (N/mm^1.5, no
// depth in 3D), tangent stiffness k = 1.5 K sqrt(delta) = 2 E* sqrt(R* delta); F_n = F_el - c v_n with
// c = 2 zeta sqrt(m* k) as in 2D (dem/contact_force.hpp), never tensile.
//
// Tangential: the spring xi (mm) is a vector in the contact's tangent plane. The plane turns as the pair
// rolls, so before each advance the spring loses its normal part and is rescaled to its old length
// (LAMMPS' pair granular does the same: a spring that turns with the contact keeps its stored force).
// It then advances by the slip of the material points, v_t dt with
//   v_t = (v_j - v_i) - ((v_j - v_i).n) n - (r_i w_i + r_j w_j) x n,
// the slip rate LAMMPS' pair granular uses (radii as arms, as in 2D). F_t = -k_t xi on j, k_t = ratio k
// (Mindlin's 8 G* a over Hertz's 2 E* a is 2 (1 - nu) / (2 - nu) for like materials). Past Coulomb's
// |F_t| <= mu F_n the force is scaled back to the cap and the spring set to -F_t / k_t (it slides).
//
// Torques act at the contact point, r_i - delta/2 from centre i and r_j - delta/2 from centre j along n:
// both are -l n x F_t, and since the arms add up to the centre distance the pair's moment about any point
// is zero (docs/physics.md, "The DEM").
#include <cmath>

namespace vac::dem {

namespace lanes {

// Two pairs at a time in GCC's vector types: SSE2, which every x86-64 has, so the lanes pass through
// functions without -march (wider lanes need a target attribute on every function they cross).
using v2d = double __attribute__((vector_size(16)));
using v2mask = decltype(v2d{} < v2d{});  // what a comparison of lanes gives

template <class L>
L splat(double x);
template <>
inline double splat<double>(double x) {
  return x;
}
template <>
inline v2d splat<v2d>(double x) {
  return v2d{x, x};
}

inline double sqrt_of(double x) { return std::sqrt(x); }
// SSE2's sqrtpd: both lanes' correctly rounded roots in one instruction, the same bits as std::sqrt.
inline v2d sqrt_of(v2d x) { return __builtin_ia32_sqrtpd(x); }
// The element of `yes` where `c` holds, of `no` elsewhere.
inline double select(bool c, double yes, double no) { return c ? yes : no; }
inline v2d select(v2mask c, v2d yes, v2d no) { return c ? yes : no; }

}  // namespace lanes

template <class L>
struct Vec3Lanes {
  L x, y, z;
};
template <class L>
inline Vec3Lanes<L> operator+(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class L>
inline Vec3Lanes<L> operator-(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class L>
inline Vec3Lanes<L> operator*(const L& s, const Vec3Lanes<L>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class L>
inline L dot(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class L>
inline Vec3Lanes<L> cross(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class L, class Mask>
inline Vec3Lanes<L> select(const Mask& c, const Vec3Lanes<L>& yes, const Vec3Lanes<L>& no) {
  return {lanes::select(c, yes.x, no.x), lanes::select(c, yes.y, no.y), lanes::select(c, yes.z, no.z)};
}

template <class L>
struct SpherePairInput {
  Vec3Lanes<L> normal;             // unit, i -> j
  L overlap;                       // mm; <= 0 out of contact (zero forces, history lost)
  L radius_i, radius_j;            // mm
  L reduced_mass;                  // t
  L hertz_coefficient;             // K = (4/3) E* sqrt(R*), N/mm^1.5 (the linear law: its stiffness, N/mm)
  Vec3Lanes<L> relative_velocity;  // v_j - v_i at the centres, mm/s
  Vec3Lanes<L> omega_i, omega_j;   // rad/s
};

struct SphereLawParameters {
  double damping_ratio = 0;                  // zeta, from the restitution coefficient
  double tangential_stiffness_ratio = 0.79;  // k_t / k_n
  // The linear law instead of Hertz: F_el = K delta with K the pair's stiffness (N/mm), k = K.
  bool linear = false;
};

template <class L>
struct SpherePairOutput {
  Vec3Lanes<L> force_on_j;          // N, normal + tangential; i gets the opposite
  Vec3Lanes<L> tangential_force;    // N, on j (in the tangent plane)
  Vec3Lanes<L> torque_i, torque_j;  // N mm
  L normal_force;                   // N, compression positive
  L stiffness;                      // N/mm, the normal tangent stiffness (for the time-step check)
};

// `spring` (mm, in the tangent plane) is the pair's history, advanced in place over `time_step` (s);
// `friction` its mu.
template <class L>
inline SpherePairOutput<L> sphere_contact_force(const SphereLawParameters& p, const L& friction, const L& time_step,
                                                const SpherePairInput<L>& in, Vec3Lanes<L>& spring) {
  const L zero = lanes::splat<L>(0.0);
  const auto touching = in.overlap > zero;
  const L overlap = lanes::select(touching, in.overlap, zero);
  const Vec3Lanes<L>& n = in.normal;
  // Hertz: K delta^(3/2) and 1.5 K delta^(1/2); linear: K delta and K (the same expressions with root 1).
  const L root = p.linear ? lanes::splat<L>(1.0) : lanes::sqrt_of(overlap);
  const L elastic = in.hertz_coefficient * overlap * root;
  const L k = lanes::splat<L>(p.linear ? 1.0 : 1.5) * in.hertz_coefficient * root;
  const L v_n = dot(in.relative_velocity, n);
  // Without a dashpot the term is 0 (and its root is not taken: m* is 0 then).
  L fn = p.damping_ratio > 0
             ? elastic - lanes::splat<L>(2.0 * p.damping_ratio) * lanes::sqrt_of(in.reduced_mass * k) * v_n
             : elastic;
  fn = lanes::select(fn > zero, fn, zero);

  // The old spring onto the new tangent plane, at its old length (zero where it had none left).
  const L old_length = lanes::sqrt_of(dot(spring, spring));
  const Vec3Lanes<L> projected = spring - dot(spring, n) * n;
  const L projected_length = lanes::sqrt_of(dot(projected, projected));
  const L rescale = lanes::select(projected_length > zero, old_length / projected_length, zero);
  // The slip of the material points, and the spring advanced by it.
  const Vec3Lanes<L> arms = in.radius_i * in.omega_i + in.radius_j * in.omega_j;
  const Vec3Lanes<L> v_t = in.relative_velocity - v_n * n - cross(arms, n);
  Vec3Lanes<L> xi = rescale * projected + time_step * v_t;
  const L kt = lanes::splat<L>(p.tangential_stiffness_ratio) * k;
  Vec3Lanes<L> ft = (zero - kt) * xi;
  // Coulomb: the force scaled back to mu F_n, the spring to where that force holds it.
  const L ft_length = lanes::sqrt_of(dot(ft, ft));
  const L cap = friction * fn;
  const auto sliding = ft_length > cap;
  const L scale = lanes::select(sliding, cap / ft_length, lanes::splat<L>(1.0));
  ft = scale * ft;
  const L inverse_kt = lanes::select(kt > zero, lanes::splat<L>(1.0) / kt, zero);
  xi = select(sliding, (zero - inverse_kt) * ft, xi);
  // Out of contact: no force, no history.
  const Vec3Lanes<L> none{zero, zero, zero};
  spring = select(touching, xi, none);
  ft = select(touching, ft, none);

  SpherePairOutput<L> out;
  out.normal_force = fn;
  out.stiffness = k;
  out.force_on_j = fn * n + ft;
  out.tangential_force = ft;
  const Vec3Lanes<L> n_cross_ft = cross(n, ft);
  const L half = lanes::splat<L>(0.5);
  out.torque_i = (zero - (in.radius_i - half * overlap)) * n_cross_ft;
  out.torque_j = (zero - (in.radius_j - half * overlap)) * n_cross_ft;
  return out;
}

}  // namespace vac::dem
