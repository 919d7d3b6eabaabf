#pragma once
// The dimension of a scene, as a type the DEM's core is templated on: the same integrator, contact list,
// Models and engine for disks per unit depth (Planar) and for spheres (Spatial), each instantiated once.
// A 2D run executes the code it always did, operation for operation (its results are bit-identical);
// a 3D run the same code over 3-vectors.
//
// Planar: forces in N/mm, torques in N mm/mm, masses in t per mm of depth; the rotation is a scalar about
// the out-of-plane axis. Spatial: forces in N, torques in N mm, masses in t; rotations are vectors.
#include <cmath>

#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace vac::dem {

struct Planar {
  static constexpr int dimension = 2;
  using Vector = Vec2;
  using Spin = double;     // rad/s (angular velocity) or N mm/mm (torque), about z
  using Tangent = double;  // a contact's tangential spring and force: along t = n rotated by +90 degrees
  static constexpr double pi = 3.14159265358979323846;
  // Per mm of depth: a disk.
  static double mass_of(double density_t_per_mm3, double r) { return density_t_per_mm3 * pi * r * r; }
  static double inertia_of(double mass, double r) { return 0.5 * mass * r * r; }
};

struct Spatial {
  static constexpr int dimension = 3;
  using Vector = Vec3;
  using Spin = Vec3;     // rad/s or N mm
  using Tangent = Vec3;  // the spring (mm) and the force (N) in the contact's tangent plane
  static constexpr double pi = 3.14159265358979323846;
  // A solid sphere: 4/3 pi r^3 rho, I = 2/5 m r^2.
  static double mass_of(double density_t_per_mm3, double r) { return density_t_per_mm3 * (4.0 / 3.0) * pi * r * r * r; }
  static double inertia_of(double mass, double r) { return 0.4 * mass * r * r; }
};

// What the integrator and the residual need of a spin, scalar or vector alike.
inline double spin_dot(double a, double b) { return a * b; }
inline double spin_dot(Vec3 a, Vec3 b) { return dot(a, b); }
inline double spin_norm(double a) { return std::fabs(a); }
inline double spin_norm(Vec3 a) { return norm(a); }

}  // namespace vac::dem
