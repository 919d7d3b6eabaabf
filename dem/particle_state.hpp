#pragma once
// The state of every particle, as parallel arrays (structure of arrays: the force loops stream them),
// for a scene's dimension (dem/space.hpp): disks per unit depth, or spheres.
//
// Units, consistent with N and mm: time in s, so mass is in N s^2/mm = t (tonne). A density in kg/m^3
// becomes rho * 1e-12 t/mm^3. In 2D, per mm of depth: m = rho pi r^2, I = m r^2 / 2, forces N/mm. In 3D:
// m = rho 4/3 pi r^3, I = 2/5 m r^2, forces N.
#include <cstdint>
#include <vector>

#include "dem/space.hpp"

namespace vac::dem {

// Which degrees of freedom a support holds. hold_rotation holds every rotation (in 3D, all three).
enum Constraint : std::uint8_t {
  free_motion = 0,
  hold_x = 1,
  hold_y = 2,
  hold_rotation = 4,
  hold_z = 8,
  hold_all = hold_x | hold_y | hold_rotation,  // of a 2D body
  hold_all_3d = hold_x | hold_y | hold_z | hold_rotation,
};

template <class S>
struct BasicParticleState {
  using Vector = typename S::Vector;
  using Spin = typename S::Spin;
  std::vector<Vector> position;        // mm
  std::vector<Vector> velocity;        // mm/s
  std::vector<double> angle;           // rad, 2D only (a sphere's orientation is not needed: empty in 3D)
  std::vector<Spin> angular_velocity;  // rad/s
  std::vector<Vector> force;           // N/mm (2D) or N (3D), sum of every Model this step
  std::vector<Spin> torque;            // N mm/mm (2D) or N mm (3D)
  std::vector<double> radius;          // mm
  std::vector<double> mass;            // t per mm of depth (2D) or t (3D)
  std::vector<double> inertia;         // t mm^2 per mm of depth (2D) or t mm^2 (3D)
  std::vector<std::uint8_t> constraint;

  std::size_t size() const { return position.size(); }
  void add(Vector x, double r, double density_t_per_mm3) {
    position.push_back(x);
    velocity.push_back({});
    if constexpr (S::dimension == 2) angle.push_back(0);
    angular_velocity.push_back({});
    force.push_back({});
    torque.push_back({});
    radius.push_back(r);
    const double m = S::mass_of(density_t_per_mm3, r);
    mass.push_back(m);
    inertia.push_back(S::inertia_of(m, r));
    constraint.push_back(free_motion);
  }
};

using ParticleState = BasicParticleState<Planar>;
using ParticleState3D = BasicParticleState<Spatial>;

// The held translations of a body: every axis of its dimension.
template <class S>
constexpr std::uint8_t hold_translation = S::dimension == 2 ? hold_x | hold_y : hold_x | hold_y | hold_z;

}  // namespace vac::dem
