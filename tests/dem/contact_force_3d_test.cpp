// The sphere contact kernel (dem/contact_force_3d.hpp): Hertz against a long-double evaluation across
// sizes, the spring carried into a turned tangent plane at its length, the Coulomb cap, the scalar and
// the two-wide paths bit for bit, the 2D law in the plane, and momentum through frictional impacts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/contact_laws.hpp"
#include "dem/contact_force.hpp"
#include "dem/contact_force_3d.hpp"

namespace vac::dem {
namespace {

using V3 = Vec3Lanes<double>;

double length(const V3& a) { return std::sqrt(dot(a, a)); }

// K = (4/3) E* sqrt(R*) of two spheres of one material (E in MPa).
double sphere_hertz_coefficient(double young, double poisson, double ri, double rj) {
  const double e_star = young / (2 * (1 - poisson * poisson));
  return 4.0 / 3.0 * e_star * std::sqrt(ri * rj / (ri + rj));
}

SpherePairInput<double> pressed(double ri, double rj, double overlap) {
  SpherePairInput<double> in{};
  in.normal = {0, 0, 1};
  in.overlap = overlap;
  in.radius_i = ri, in.radius_j = rj;
  in.reduced_mass = 1e-6;
  in.hertz_coefficient = sphere_hertz_coefficient(3000, 0.35, ri, rj);
  return in;
}

// Two spheres pressed together: F = (4/3) E* sqrt(R*) delta^(3/2) and k = dF/d delta = 1.5 F / delta,
// against the same forms in long double, over radius ratios 1e-3 to 1e3 and overlaps 1e-9 to 1e-1 of
// the smaller radius. Three roundings of a product and a root: 1e-15 relative, 1e-12 asked.
TEST(SphereContact, HertzForceAgainstLongDoubleAcrossSizes) {
  SphereLawParameters p;
  for (double ratio : {1e-3, 0.1, 1.0, 10.0, 1e3})
    for (double depth : {1e-9, 1e-6, 1e-3, 1e-1}) {
      const double ri = 2.0, rj = 2.0 * ratio, overlap = depth * std::min(ri, rj);
      V3 spring{};
      const auto out = sphere_contact_force(p, 0.0, 1e-7, pressed(ri, rj, overlap), spring);
      const long double e_star = 3000.0L / (2 * (1 - 0.35L * 0.35L));
      const long double reduced = static_cast<long double>(ri) * rj / (static_cast<long double>(ri) + rj);
      const long double f =
          4.0L / 3.0L * e_star * std::sqrt(reduced) * std::pow(static_cast<long double>(overlap), 1.5L);
      EXPECT_NEAR(out.normal_force, static_cast<double>(f), 1e-12 * static_cast<double>(f)) << ratio << " " << depth;
      EXPECT_NEAR(out.stiffness, static_cast<double>(1.5L * f / overlap),
                  1e-12 * static_cast<double>(1.5L * f / overlap));
      EXPECT_EQ(out.force_on_j.x, 0.0);
      EXPECT_EQ(out.force_on_j.z, out.normal_force);
    }
}

// A contact that turns: the spring stored in the old tangent plane is carried into the new one at its
// old length (the stored force is kept), and then advanced by the slip. With no slip (all velocities 0)
// the new spring is the old one projected and rescaled: normal part 0 to round-off, length the old one.
TEST(SphereContact, TheSpringFollowsTheTurningContactPlaneAtItsLength) {
  SphereLawParameters p;
  for (double turn : {1e-8, 1e-3, 0.3, 1.2}) {
    SpherePairInput<double> in = pressed(1.0, 1.5, 1e-3);
    in.normal = {std::sin(turn), 0, std::cos(turn)};  // turned about y from +z
    V3 spring{2e-4, 1e-4, 0};                         // in the old plane (normal +z)
    const double before = length(spring);
    const auto out = sphere_contact_force(p, 10.0, 1e-7, in, spring);  // mu 10: no sliding
    EXPECT_NEAR(dot(spring, in.normal), 0.0, 1e-18) << turn;           // eps |xi| = 5e-20
    EXPECT_NEAR(length(spring), before, 1e-15 * before) << turn;
    // The force is the spring's: -k_t xi, tangential.
    const double kt = p.tangential_stiffness_ratio * out.stiffness;
    EXPECT_NEAR(dot(out.force_on_j, in.normal), out.normal_force, 1e-12 * out.normal_force);
    EXPECT_NEAR(length(out.force_on_j - out.normal_force * in.normal), kt * before, 1e-12 * kt * before);
  }
}

// Sliding: a slip far beyond the spring's reach ends at |F_t| = mu F_n exactly (to round-off), and the
// spring where that force holds it, -F_t / k_t.
TEST(SphereContact, ASlidingContactSitsOnTheCoulombCap) {
  SphereLawParameters p;
  SpherePairInput<double> in = pressed(1.0, 1.0, 1e-3);
  in.relative_velocity = {30.0, -40.0, 0};  // mm/s, tangential
  V3 spring{};
  const double mu = 0.4;
  const auto out = sphere_contact_force(p, mu, 1e-3, in, spring);
  const V3 ft = out.force_on_j - out.normal_force * in.normal;
  EXPECT_NEAR(length(ft), mu * out.normal_force, 1e-15 * mu * out.normal_force);
  const double kt = p.tangential_stiffness_ratio * out.stiffness;
  EXPECT_NEAR(length(spring), mu * out.normal_force / kt, 1e-15 * length(spring));
  EXPECT_LT(dot(ft, in.relative_velocity), 0.0) << "friction opposes the slip";
  // Out of contact: no force, and the history is gone.
  in.overlap = -1e-6;
  const auto apart = sphere_contact_force(p, mu, 1e-3, in, spring);
  EXPECT_EQ(length(apart.force_on_j), 0.0);
  EXPECT_EQ(length(spring), 0.0);
}

// The one law, two paths: pairs (touching, apart, sticking, sliding, damped) through the scalar kernel
// one at a time and through the two-wide one two at once give the same bits.
TEST(SphereContact, TheTwoWidePathGivesTheScalarPathsBits) {
  using lanes::v2d;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SphereLawParameters p;
  p.damping_ratio = damping_ratio_from_restitution(0.5);
  int sliding = 0, apart = 0;
  for (int round = 0; round < 500; ++round) {
    SpherePairInput<double> one[2];
    V3 springs[2];
    double mu[2];
    SpherePairInput<v2d> wide{};
    Vec3Lanes<v2d> wide_spring{};
    v2d wide_mu{};
    for (int q = 0; q < 2; ++q) {
      SpherePairInput<double>& in = one[q];
      V3 n{u(rng), u(rng), u(rng)};
      n = (1.0 / length(n)) * n;
      in.normal = n;
      in.overlap = 1e-3 * (u(rng) + 0.3);
      in.radius_i = 1 + 0.5 * u(rng), in.radius_j = 1 + 0.5 * u(rng);
      in.reduced_mass = 1e-6 * (1.5 + u(rng));
      in.hertz_coefficient = sphere_hertz_coefficient(3000, 0.35, in.radius_i, in.radius_j);
      in.relative_velocity = {u(rng), u(rng), u(rng)};
      in.omega_i = {u(rng), u(rng), u(rng)}, in.omega_j = {u(rng), u(rng), u(rng)};
      springs[q] = {1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng)};
      mu[q] = 0.3 + 0.2 * u(rng);
      auto put = [&](Vec3Lanes<v2d>& w, const V3& v) { w.x[q] = v.x, w.y[q] = v.y, w.z[q] = v.z; };
      put(wide.normal, in.normal);
      wide.overlap[q] = in.overlap, wide.radius_i[q] = in.radius_i, wide.radius_j[q] = in.radius_j;
      wide.reduced_mass[q] = in.reduced_mass, wide.hertz_coefficient[q] = in.hertz_coefficient;
      put(wide.relative_velocity, in.relative_velocity), put(wide.omega_i, in.omega_i), put(wide.omega_j, in.omega_j);
      put(wide_spring, springs[q]);
      wide_mu[q] = mu[q];
    }
    const auto w = sphere_contact_force<v2d>(p, wide_mu, lanes::splat<v2d>(2e-3), wide, wide_spring);
    for (int q = 0; q < 2; ++q) {
      V3 spring = springs[q];
      const auto s = sphere_contact_force(p, mu[q], 2e-3, one[q], spring);
      const V3 ft = s.force_on_j - s.normal_force * one[q].normal;
      sliding += s.normal_force > 0 && length(ft) >= (1 - 1e-12) * mu[q] * s.normal_force;
      apart += one[q].overlap <= 0;
      EXPECT_EQ(s.force_on_j.x, w.force_on_j.x[q]);
      EXPECT_EQ(s.force_on_j.y, w.force_on_j.y[q]);
      EXPECT_EQ(s.force_on_j.z, w.force_on_j.z[q]);
      EXPECT_EQ(s.torque_i.x, w.torque_i.x[q]);
      EXPECT_EQ(s.torque_j.z, w.torque_j.z[q]);
      EXPECT_EQ(spring.x, wide_spring.x[q]);
      EXPECT_EQ(spring.y, wide_spring.y[q]);
      EXPECT_EQ(spring.z, wide_spring.z[q]);
    }
  }
  // Coverage, not a tolerance: both branches of the cap and the select of a pair out of contact ran.
  EXPECT_GT(sliding, 50);
  EXPECT_GT(apart, 50);
}

// In a plane the 3D law is the 2D one: a pair whose normal, velocities and spring lie in the xy plane,
// spinning about z, has no force or torque out of the plane, and its forces are the 2D kernel's (the
// same K): the normal force to the bit (the same operations), the tangential one to round-off (a vector
// sum against a scalar one).
TEST(SphereContact, InAPlaneTheLawIsTheTwoDimensionalOne) {
  ContactLawParameters law2;
  law2.damping_ratio = damping_ratio_from_restitution(0.7);
  law2.friction = 0.5;
  SphereLawParameters p{law2.damping_ratio, law2.tangential_stiffness_ratio};
  const double a = 0.6;
  const Vec2 n2{std::cos(a), std::sin(a)};
  SpherePairInput<double> in = pressed(1.0, 1.3, 2e-3);
  in.normal = {n2.x, n2.y, 0};
  in.relative_velocity = {0.3, -0.2, 0};
  in.omega_i = {0, 0, 0.7}, in.omega_j = {0, 0, -0.4};
  PairInput in2{n2,
                in.overlap,
                in.radius_i,
                in.radius_j,
                in.reduced_mass,
                in.hertz_coefficient,
                {in.relative_velocity.x, in.relative_velocity.y},
                in.omega_i.z,
                in.omega_j.z,
                1e-4};
  double spring2 = 3e-5;  // along t = n turned by +90 degrees
  V3 spring{-n2.y * spring2, n2.x * spring2, 0};
  for (int step = 0; step < 3; ++step) {
    const auto out = sphere_contact_force(p, 0.5, 1e-4, in, spring);
    const PairOutput o2 = contact_force<true, true, true>(law2, 0.5, in2, spring2);
    EXPECT_EQ(out.force_on_j.z, 0.0);
    EXPECT_EQ(out.torque_i.x, 0.0);
    EXPECT_EQ(out.torque_i.y, 0.0);
    EXPECT_EQ(out.normal_force, o2.normal_force);
    const V3 ft = out.force_on_j - out.normal_force * in.normal;
    const double along_t = -n2.y * ft.x + n2.x * ft.y;
    EXPECT_NEAR(along_t, o2.tangential_force, 1e-13 * std::fabs(o2.tangential_force)) << "step " << step;
    const PairTorques t2 = pair_torques(in.radius_i, in.radius_j, in.overlap, o2.tangential_force);
    EXPECT_NEAR(out.torque_i.z, t2.on_i, 1e-13 * std::fabs(t2.on_i));
    EXPECT_EQ(spring.z, 0.0);
  }
}

// Oblique frictional impacts of two free spheres (solid, I = 2/5 m r^2), by velocity Verlet with the
// kernel. At every evaluation the pair's moment about the origin, x_i x F_i + x_j x F_j + tau_i + tau_j,
// is zero to round-off (1e-15 of d |F|: the arms add up to the centre distance; arms r_i and r_j would
// leave a couple delta |F_t|, 5e-5 of it here). Verlet then conserves both momenta exactly but for
// rounding, which accumulates as a random walk over the 16000 kicks (sqrt(16000) eps = 1.4e-14): the
// linear momentum to 1e-14 of m v, the angular one about the origin (sum m x x v + I w) to 1e-13 of its
// scale (1.4e-14 to 1.6e-14 measured).
TEST(SphereContact, FrictionalImpactsConserveLinearAndAngularMomentum) {
  SphereLawParameters p;
  p.damping_ratio = damping_ratio_from_restitution(0.6);
  for (double offset : {0.0, 0.4, 1.1}) {
    const double r[2] = {1.0, 0.7}, m[2] = {4.19e-9, 1.44e-9};  // t: about 1000 kg/m^3
    const double inertia[2] = {0.4 * m[0] * r[0] * r[0], 0.4 * m[1] * r[1] * r[1]};
    // Sphere 1 approaches along -x (with a little z) from a gap of 0.01 mm: 5000 steps to contact, a
    // Hertz contact of about 900 steps, then apart.
    const double b2 = offset * offset + 0.09, start = std::sqrt((r[0] + r[1] + 0.01) * (r[0] + r[1] + 0.01) - b2);
    V3 x[2] = {{0, 0, 0}, {start, offset, 0.3}}, v[2] = {{0, 0, 0}, {-100, 0, 0}}, w[2] = {{0, 0, 20}, {-30, 10, 0}};
    V3 f[2]{}, tq[2]{}, spring{};
    double largest_moment_error = 0;
    const double dt = 2e-8;
    auto forces = [&] {
      const V3 d = x[1] - x[0];
      const double dist = length(d);
      SpherePairInput<double> in{};
      in.normal = (1.0 / dist) * d;
      in.overlap = r[0] + r[1] - dist;
      in.radius_i = r[0], in.radius_j = r[1];
      in.reduced_mass = m[0] * m[1] / (m[0] + m[1]);
      in.hertz_coefficient = sphere_hertz_coefficient(3000, 0.35, r[0], r[1]);
      in.relative_velocity = v[1] - v[0];
      in.omega_i = w[0], in.omega_j = w[1];
      const auto out = sphere_contact_force(p, 0.5, dt, in, spring);
      f[1] = out.force_on_j, f[0] = -1.0 * out.force_on_j;
      tq[0] = out.torque_i, tq[1] = out.torque_j;
      const V3 moment = cross(x[0], f[0]) + cross(x[1], f[1]) + tq[0] + tq[1];
      largest_moment_error = std::max(largest_moment_error, length(moment) / (dist * length(f[1]) + 1e-300));
    };
    auto momenta = [&](V3& linear, V3& angular) {
      linear = m[0] * v[0] + m[1] * v[1];
      angular = m[0] * cross(x[0], v[0]) + m[1] * cross(x[1], v[1]) + inertia[0] * w[0] + inertia[1] * w[1];
    };
    V3 p0, l0;
    momenta(p0, l0);
    forces();
    double largest_force = 0;
    for (int step = 0; step < 8000; ++step) {
      for (int b = 0; b < 2; ++b) {
        v[b] = v[b] + (0.5 * dt / m[b]) * f[b], w[b] = w[b] + (0.5 * dt / inertia[b]) * tq[b];
        x[b] = x[b] + dt * v[b];
      }
      forces();
      largest_force = std::max(largest_force, length(f[1]));
      for (int b = 0; b < 2; ++b) v[b] = v[b] + (0.5 * dt / m[b]) * f[b], w[b] = w[b] + (0.5 * dt / inertia[b]) * tq[b];
    }
    ASSERT_GT(largest_force, 0.0) << "the spheres never met";
    EXPECT_GT(length(x[1] - x[0]), r[0] + r[1]) << "still in contact after the run";
    V3 p1, l1;
    momenta(p1, l1);
    const double p_scale = m[1] * 100;
    const double l_scale = p_scale * std::sqrt(start * start + b2) + inertia[0] * 20 + inertia[1] * 31.7;
    EXPECT_LT(length(p1 - p0), 1e-14 * p_scale) << "offset " << offset;
    EXPECT_LT(length(l1 - l0), 1e-13 * l_scale) << "offset " << offset;
    EXPECT_LT(largest_moment_error, 1e-15) << "offset " << offset;
    // Friction acted: the spins changed.
    EXPECT_GT(length(w[0] - V3{0, 0, 20}), 1e-3) << "offset " << offset;
  }
}

}  // namespace
}  // namespace vac::dem
