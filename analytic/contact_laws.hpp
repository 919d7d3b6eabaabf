#pragma once
// Stateless normal contact laws, shared by the analytic network solves and the DEM's contact Model.
// Forces are per unit depth (N/mm); the overlap delta = r_i + r_j - d is in mm, positive in contact.
#include <algorithm>
#include <cmath>

namespace vac {

// A law's elastic force and its tangent stiffness dF/d delta at one overlap, computed together (the
// DEM needs both every step, and Hertz's share one square root).
struct ElasticResponse {
  double force = 0;      // N/mm
  double stiffness = 0;  // N/mm per mm of overlap
};

// Linear spring: F = k_n delta, with k_n in N/mm per mm of overlap (= MPa).
constexpr ElasticResponse linear_response(double k_n, double overlap) {
  return overlap > 0 ? ElasticResponse{k_n * overlap, k_n} : ElasticResponse{};
}

// Hertz: F = (4/3) E* sqrt(R*) delta^(3/2) for a pair of spheres of radii r_i, r_j, spread over the
// layer depth t, so that the 2D model carries it per mm: K = (4/3) E* sqrt(R*) / t.
// E* = E / (2 (1 - nu^2)) for two equal materials, R* = r_i r_j / (r_i + r_j). The default depth is
// the diameter of a sphere in a monolayer.
struct HertzContactLaw {
  double young_modulus_MPa = 3000.0;  // a stiff polymer bead (PP/ABS), as in vacuumatic formwork tests
  double poisson_ratio = 0.35;
  double depth_mm = 0;  // 0: use 2 R* x 2 = the mean diameter of the pair
};

inline double hertz_coefficient(const HertzContactLaw& law, double r_i, double r_j) {
  const double e_star = law.young_modulus_MPa / (2.0 * (1.0 - law.poisson_ratio * law.poisson_ratio));
  const double r_star = r_i * r_j / (r_i + r_j);
  const double depth = law.depth_mm > 0 ? law.depth_mm : r_i + r_j;
  return 4.0 / 3.0 * e_star * std::sqrt(r_star) / depth;  // N/mm^(5/2) per mm of depth
}
// Two spheres (3D): K = (4/3) E* sqrt(R*) in N/mm^(3/2), no depth.
inline double hertz_coefficient_3d(const HertzContactLaw& law, double r_i, double r_j) {
  const double e_star = law.young_modulus_MPa / (2.0 * (1.0 - law.poisson_ratio * law.poisson_ratio));
  const double r_star = r_i * r_j / (r_i + r_j);
  return 4.0 / 3.0 * e_star * std::sqrt(r_star);
}
// F = K delta^(3/2), dF/d delta = 1.5 K delta^(1/2).
inline ElasticResponse hertz_response(double K, double overlap) {
  if (!(overlap > 0)) return {};
  const double root = std::sqrt(overlap);
  return {K * overlap * root, 1.5 * K * root};
}
inline double hertz_force(double K, double overlap) { return hertz_response(K, overlap).force; }
inline double hertz_tangent_stiffness(double K, double overlap) { return hertz_response(K, overlap).stiffness; }
// The overlap that carries F: delta = (F/K)^(2/3).
inline double hertz_overlap_for_force(double K, double force) {
  return force > 0 ? std::cbrt((force / K) * (force / K)) : 0.0;
}

}  // namespace vac
