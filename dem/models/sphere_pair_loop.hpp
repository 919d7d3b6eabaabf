#pragma once
// The 3D contact Model's pair loop over one block of the contact list (dem/contact_list.hpp), written once
// over a lane type L: W pairs a time through the one law of dem/contact_force_3d.hpp, the block's odd
// pairs through the scalar path, every pair's effect added to its particles in pair order. Internal to
// dem/models/contact_model_3d*.cpp: each translation unit that includes it instantiates it for its own
// lane types (contact_model_3d_avx512.cpp, compiled for AVX-512, for eight-wide lanes), and Lanes<L>
// says how L gathers a pair's values and hands back its results.
#include <algorithm>
#include <cstdint>

#include "dem/contact_force_3d.hpp"
#include "dem/contact_list.hpp"

namespace vac::dem::sphere_pairs {

// One pair's effect on its two particles (N, N mm).
struct Effect {
  Vec3 on_j, torque_i, torque_j;
};

// The pair loop's view of the arrays and the law (a copy per thread, kept in registers).
struct Arrays {
  const std::uint32_t* first;
  const std::uint32_t* second;
  Vec3* spring;
  double* normal_force;
  Vec3* tangential_force;
  const double* coefficient;
  const Vec3* position;
  const Vec3* velocity;
  const Vec3* omega;
  const double* radius;
  const double* mass;
  SphereLawParameters law;
  double friction, elapsed;
  bool damped, record;
};

template <class L>
struct Lanes;
template <>
struct Lanes<double> {
  static constexpr int width = 1;
  // Component `k` (0, 1, 2) of the 3-vectors a[index[0]] (stride 3 doubles), or a[index[0]] (stride 1).
  static double gather(const double* a, const std::uint32_t* index, int stride, int k) {
    return a[static_cast<std::size_t>(index[0]) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(k)];
  }
  static double load(const double* a, int stride, int k) { return a[k + 0 * stride]; }
  static double get(double x, int) { return x; }
  static void store(double* to, double x) { *to = x; }
  // W consecutive Vec3 as lanes of x, y and z, and back.
  static Vec3Lanes<double> load3(const Vec3* p) { return {p->x, p->y, p->z}; }
  // The 3-vectors a[index[q]] as lanes.
  static Vec3Lanes<double> gather3(const Vec3* a, const std::uint32_t* index) { return load3(a + index[0]); }
  static void store3(Vec3* p, const Vec3Lanes<double>& v) { *p = {v.x, v.y, v.z}; }
};
template <>
struct Lanes<lanes::v2d> {
  static constexpr int width = 2;
  static lanes::v2d gather(const double* a, const std::uint32_t* index, int stride, int k) {
    const auto at = [&](int q) {
      return a[static_cast<std::size_t>(index[q]) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(k)];
    };
    return lanes::v2d{at(0), at(1)};
  }
  static lanes::v2d load(const double* a, int stride, int k) { return lanes::v2d{a[k], a[stride + k]}; }
  static double get(lanes::v2d x, int q) { return x[q]; }
  static void store(double* to, lanes::v2d x) { to[0] = x[0], to[1] = x[1]; }
  static Vec3Lanes<lanes::v2d> gather3(const Vec3* a, const std::uint32_t* index) {
    const Vec3 p = a[index[0]], q = a[index[1]];
    return {lanes::v2d{p.x, q.x}, lanes::v2d{p.y, q.y}, lanes::v2d{p.z, q.z}};
  }
  static Vec3Lanes<lanes::v2d> load3(const Vec3* p) {
    return {lanes::v2d{p[0].x, p[1].x}, lanes::v2d{p[0].y, p[1].y}, lanes::v2d{p[0].z, p[1].z}};
  }
  static void store3(Vec3* p, const Vec3Lanes<lanes::v2d>& v) {
    p[0] = {v.x[0], v.y[0], v.z[0]};
    p[1] = {v.x[1], v.y[1], v.z[1]};
  }
};

// A group's results in lanes order, each quantity's W values together (vector stores, scalar reads).
template <std::size_t W>
struct GroupResults {
  alignas(64) double fn[W];
  alignas(64) double on_j[3][W], torque_i[3][W], torque_j[3][W];
  Vec3 on_j_of(std::size_t q) const { return {on_j[0][q], on_j[1][q], on_j[2][q]}; }
  Vec3 torque_i_of(std::size_t q) const { return {torque_i[0][q], torque_i[1][q], torque_i[2][q]}; }
  Vec3 torque_j_of(std::size_t q) const { return {torque_j[0][q], torque_j[1][q], torque_j[2][q]}; }
  Effect effect(std::size_t q) const { return {on_j_of(q), torque_i_of(q), torque_j_of(q)}; }
};

// Pairs c .. c + W - 1, each lane the same operations as the scalar path (so the same bits): their
// effects, their normal forces (N, 0 out of contact) and the largest stiffness and overlap.
template <class L, std::size_t W>
inline void evaluate(const Arrays& a, std::size_t c, GroupResults<W>& r, L& stiffest, L& deepest) {
  using Ln = Lanes<L>;
  const std::uint32_t* i = a.first + c;
  const std::uint32_t* j = a.second + c;
  const auto vector_of = [&](const Vec3* v, const std::uint32_t* index) { return Ln::gather3(v, index); };
  const Vec3Lanes<L> d = vector_of(a.position, j) - vector_of(a.position, i);
  const L distance = lanes::sqrt_of(dot(d, d));
  SpherePairInput<L> in;
  in.radius_i = Ln::gather(a.radius, i, 1, 0), in.radius_j = Ln::gather(a.radius, j, 1, 0);
  in.overlap = in.radius_i + in.radius_j - distance;
  in.normal = (lanes::splat<L>(1.0) / distance) * d;
  if (a.damped) {
    const L m_i = Ln::gather(a.mass, i, 1, 0), m_j = Ln::gather(a.mass, j, 1, 0);
    in.reduced_mass = m_i * m_j / (m_i + m_j);
  } else {
    in.reduced_mass = lanes::splat<L>(0.0);
  }
  in.hertz_coefficient = Ln::load(a.coefficient + c, 1, 0);
  in.relative_velocity = vector_of(a.velocity, j) - vector_of(a.velocity, i);
  in.omega_i = vector_of(a.omega, i);
  in.omega_j = vector_of(a.omega, j);
  Vec3Lanes<L> xi = Ln::load3(a.spring + c);
  const SpherePairOutput<L> out =
      sphere_contact_force(a.law, lanes::splat<L>(a.friction), lanes::splat<L>(a.elapsed), in, xi);

  // The largest stiffness and overlap fraction, lane by lane (the block takes the lanes' maximum at its end:
  // a maximum does not depend on the order).
  stiffest = lanes::select(out.stiffness > stiffest, out.stiffness, stiffest);
  // The overlap over the smaller radius, from the radii the law has (a division, not two more gathers).
  const L smaller = lanes::select(in.radius_i < in.radius_j, in.radius_i, in.radius_j);
  const L fraction = in.overlap / smaller;
  deepest = lanes::select(fraction > deepest, fraction, deepest);
  Ln::store3(a.spring + c, xi);
  Ln::store(r.fn, out.normal_force);
  if (a.record) {
    Ln::store(a.normal_force + c, out.normal_force);
    Ln::store3(a.tangential_force + c, out.tangential_force);
  }
  const auto store = [](double(*to)[W], const Vec3Lanes<L>& v) {
    Ln::store(to[0], v.x), Ln::store(to[1], v.y), Ln::store(to[2], v.z);
  };
  store(r.on_j, out.force_on_j);
  store(r.torque_i, out.torque_i);
  store(r.torque_j, out.torque_j);
}

inline void add_normal(ContactList3D::NormalForceSum& s, double normal_force) {
  const bool positive = normal_force > 0;
  s.sum += positive ? normal_force : 0.0;
  s.count += positive;
}

// The block's pairs [begin, end): interior ones added to their particles, cross ones (j at or past
// `last`) written to `block_cross` in order; W pairs a time where W remain, then one by one.
template <class L>
inline void sum_block(const Arrays& a, std::size_t begin, std::size_t end, std::uint32_t last, Vec3* force,
                      Vec3* torque, Effect* block_cross, ContactList3D::NormalForceSum& normal_sum, bool sum_normal,
                      double& stiffest, double& deepest) {
  constexpr std::size_t W = static_cast<std::size_t>(Lanes<L>::width);
  GroupResults<W> group;
  GroupResults<1> single;
  L stiffest_lanes = lanes::splat<L>(0.0), deepest_lanes = lanes::splat<L>(0.0);
  double stiffest_tail = 0, deepest_tail = 0;
  // A pair's effect to its particles (interior) or to the cross pass (j at or past `last`), in pair order.
  // The pairs of one i are consecutive and every pair that has i as its j comes before them (j > i), so
  // i's sums are carried in registers from its first pair to its last: the same additions in the same
  // order as through memory, without a reload after each store to a j.
  std::uint32_t current = begin < end ? a.first[begin] : 0;
  Vec3 force_i = begin < end ? force[current] : Vec3{}, torque_i = begin < end ? torque[current] : Vec3{};
  const auto add = [&](const auto& r, std::size_t q, std::size_t c) {
    if (sum_normal) add_normal(normal_sum, r.fn[q]);
    const std::uint32_t i = a.first[c], j = a.second[c];
    if (i != current) {
      force[current] = force_i, torque[current] = torque_i;
      current = i, force_i = force[i], torque_i = torque[i];
    }
    if (j >= last) {
      *block_cross++ = r.effect(q);
      return;
    }
    const Vec3 on_j = r.on_j_of(q);
    force_i -= on_j, torque_i += r.torque_i_of(q);
    force[j] += on_j, torque[j] += r.torque_j_of(q);
  };
  std::size_t c = begin;
  for (; c + W <= end; c += W) {
    evaluate<L>(a, c, group, stiffest_lanes, deepest_lanes);
    for (std::size_t q = 0; q < W; ++q) add(group, q, c + q);
  }
  for (; c < end; ++c) {
    evaluate<double>(a, c, single, stiffest_tail, deepest_tail);
    add(single, 0, c);
  }
  if (begin < end) force[current] = force_i, torque[current] = torque_i;
  for (std::size_t q = 0; q < W; ++q) {
    stiffest_tail = std::max(stiffest_tail, Lanes<L>::get(stiffest_lanes, static_cast<int>(q)));
    deepest_tail = std::max(deepest_tail, Lanes<L>::get(deepest_lanes, static_cast<int>(q)));
  }
  stiffest = std::max(stiffest, stiffest_tail);
  deepest = std::max(deepest, deepest_tail);
}

}  // namespace vac::dem::sphere_pairs
