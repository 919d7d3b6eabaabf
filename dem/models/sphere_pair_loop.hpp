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
  const double* inverse_radius;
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
};

// Pairs c .. c + W - 1, each lane the same operations as the scalar path (so the same bits): their
// effects, their normal forces (N, 0 out of contact) and the largest stiffness and overlap.
template <class L>
inline void evaluate(const Arrays& a, std::size_t c, Effect* effect, double* fn, double& stiffest, double& deepest) {
  using Ln = Lanes<L>;
  constexpr int W = Ln::width;
  const std::uint32_t* i = a.first + c;
  const std::uint32_t* j = a.second + c;
  const auto vector_of = [&](const Vec3* v, const std::uint32_t* index) {
    const double* base = &v[0].x;
    return Vec3Lanes<L>{Ln::gather(base, index, 3, 0), Ln::gather(base, index, 3, 1), Ln::gather(base, index, 3, 2)};
  };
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
  const double* spring = &a.spring[c].x;
  Vec3Lanes<L> xi{Ln::load(spring, 3, 0), Ln::load(spring, 3, 1), Ln::load(spring, 3, 2)};
  const SpherePairOutput<L> out =
      sphere_contact_force(a.law, lanes::splat<L>(a.friction), lanes::splat<L>(a.elapsed), in, xi);
  const auto vec = [](const Vec3Lanes<L>& v, int q) { return Vec3{Ln::get(v.x, q), Ln::get(v.y, q), Ln::get(v.z, q)}; };
  const L inverse_i = Ln::gather(a.inverse_radius, i, 1, 0), inverse_j = Ln::gather(a.inverse_radius, j, 1, 0);
  for (int q = 0; q < W; ++q) {
    a.spring[c + static_cast<std::size_t>(q)] = vec(xi, q);
    fn[q] = Ln::get(out.normal_force, q);
    if (a.record)
      a.normal_force[c + static_cast<std::size_t>(q)] = fn[q],
                         a.tangential_force[c + static_cast<std::size_t>(q)] = vec(out.tangential_force, q);
    effect[q] = {vec(out.force_on_j, q), vec(out.torque_i, q), vec(out.torque_j, q)};
    stiffest = std::max(stiffest, Ln::get(out.stiffness, q));
    deepest = std::max(deepest, Ln::get(in.overlap, q) * std::max(Ln::get(inverse_i, q), Ln::get(inverse_j, q)));
  }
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
  Effect e[W];
  double fn[W];
  for (std::size_t c = begin; c < end;) {
    const std::size_t width = c + W <= end ? W : 1;
    if (width == W)
      evaluate<L>(a, c, e, fn, stiffest, deepest);
    else
      evaluate<double>(a, c, e, fn, stiffest, deepest);
    for (std::size_t q = 0; q < width; ++q, ++c) {
      if (sum_normal) add_normal(normal_sum, fn[q]);
      if (a.second[c] >= last) {
        *block_cross++ = e[q];
        continue;
      }
      const std::uint32_t i = a.first[c], j = a.second[c];
      force[i] -= e[q].on_j, torque[i] += e[q].torque_i;
      force[j] += e[q].on_j, torque[j] += e[q].torque_j;
    }
  }
}

}  // namespace vac::dem::sphere_pairs
