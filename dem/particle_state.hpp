#pragma once
// The state of every disk, as parallel arrays (structure of arrays: the force loops stream them).
//
// Units, consistent with N and mm: time in s, so mass is in N s^2/mm = t (tonne) per mm of depth.
// A density in kg/m^3 becomes rho * 1e-12 t/mm^3; mass per mm of depth = rho pi r^2, inertia m r^2 / 2.
#include <cstdint>
#include <vector>

#include "core/vec2.hpp"

namespace vac::dem {

// Which degrees of freedom a support holds.
enum Constraint : std::uint8_t {
  free_motion = 0,
  hold_x = 1,
  hold_y = 2,
  hold_rotation = 4,
  hold_all = hold_x | hold_y | hold_rotation,
};

struct ParticleState {
  std::vector<Vec2> position;            // mm
  std::vector<Vec2> velocity;            // mm/s
  std::vector<double> angle;             // rad
  std::vector<double> angular_velocity;  // rad/s
  std::vector<Vec2> force;               // N/mm, sum of every Model this step
  std::vector<double> torque;            // N mm/mm
  std::vector<double> radius;            // mm
  std::vector<double> mass;              // t per mm of depth
  std::vector<double> inertia;           // t mm^2 per mm of depth
  std::vector<std::uint8_t> constraint;

  std::size_t size() const { return position.size(); }
  void add(Vec2 x, double r, double density_t_per_mm3) {
    position.push_back(x);
    velocity.push_back({});
    angle.push_back(0);
    angular_velocity.push_back(0);
    force.push_back({});
    torque.push_back(0);
    radius.push_back(r);
    const double m = density_t_per_mm3 * 3.14159265358979323846 * r * r;
    mass.push_back(m);
    inertia.push_back(0.5 * m * r * r);
    constraint.push_back(free_motion);
  }
};

}  // namespace vac::dem
