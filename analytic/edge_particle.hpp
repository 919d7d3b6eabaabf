#pragma once
// Closed forms of the paper for one edge particle i between its skin neighbours j and k (eqs. 1-7),
// with the angles of eq. 6 by the law of cosines in cancellation-free form.
//
// Accuracy, measured against a 50-digit evaluation in tests/analytic/edge_particle_precision_test.cpp
// over R_s/R_p 1e-12..1e12, gamma 1e-6..pi-1e-9, radius ratios 1e-2..1e2, touching, 1 % overlap and 1 %
// gap, and lengths from subnormal to 1e300 mm: angles within 1e-14 rad (3.6e-15 measured); forces within
// 2e-14 relative (3.8e-15 measured) at any covered angle, alpha near 0, pi and 2 pi too: sin(alpha/2)
// and cos(alpha/2) come from rotations by the triangles' half-angles, not from alpha.
//
// Convention: the covered arc of i runs counter-clockwise from its inflection point with the skin arc
// i-j to the one with the skin arc i-k. "Across" is positive towards the i-k end; the torque is
// counter-clockwise positive. Units: mm, MPa, N/mm, N mm/mm, rad.

#include <string_view>

#include "core/vec2.hpp"

namespace vac {

struct EdgeParticleGeometry {
  double R_i = 0, R_j = 0, R_k = 0;     // particle radii R_p;i, R_p;j, R_p;k [mm]
  double d_ij = 0, d_ik = 0, d_jk = 0;  // centre distances [mm]
  double Rs_ij = 0, Rs_ik = 0;          // skin radii R_s;i-j and R_s;i-k [mm]
};

struct CoveredAngle {
  double gamma = 0;    // configuration angle at i between i->j and i->k [rad]
  double beta_ij = 0;  // angle at i between i->j and i->(centre of skin arc i-j) [rad]
  double beta_ik = 0;
  double alpha = 0;           // covered angle, eq. 6 [rad]
  double uncovered = 0;       // 2 pi - alpha = gamma + beta_ij + beta_ik, accurate near alpha = 2 pi [rad]
  double pi_minus_alpha = 0;  // gamma - (pi/2 - beta_ij) - (pi/2 - beta_ik), accurate near alpha = pi [rad]
};

struct EdgeParticleForces {
  CoveredAngle angles;
  double F_dir = 0;   // eq. 2 [N/mm]
  double F_s_ij = 0;  // eq. 1 [N/mm]
  double F_s_ik = 0;
  double F_indir = 0;     // eq. 5 [N/mm]
  double F_v = 0;         // eq. 4 [N/mm], magnitude of the bisector component
  double F_bisector = 0;  // [N/mm] component along the outward bisector of the covered arc: -F_v
  double F_across = 0;    // [N/mm] component across the bisector, towards the i-k end
  double M = 0;           // eq. 7 [N mm/mm]
};

// An angle together with its distance from a reference angle (pi/2 for beta, pi for gamma), each
// accurate to a few ulps of itself. alpha is summed from the complements, so it keeps its relative
// accuracy when it is tiny (a mid-edge particle of a nearly straight edge under a huge R_s).
struct AngleAndComplement {
  double angle = 0;       // [rad]
  double complement = 0;  // [rad] pi/2 - beta, or pi - gamma
};

// beta for particle i (radius R_i) and neighbour j (R_j) at centre distance d, skin arc radius R_s: the
// angle at i in the triangle i, j, c with |ic| = R_i + R_s and |jc| = R_j + R_s. Names the pair in
// errors as `pair` (e.g. "i-j"). Throws InputError when no skin arc of radius R_s touches both.
// `unit` (mm) is what one input length stands for, for the numbers in the messages (scaled callers).
AngleAndComplement skin_contact_angle(double R_i, double R_j, double d, double R_s, const char* pair = "i-j",
                                      double unit = 1.0);

// Both ends of one skin gap at once: beta at i (towards j) and at j (towards i). The triangle i, j, c is
// the same, so its four half-angle factors are too, in another order: they are formed once (the
// compensated sums are most of an evaluation). Each end is as accurate as skin_contact_angle's, which is
// `at_i` to the bit.
// `turn_at_i` and `turn_at_j` are (cos beta, sin beta) of each end from the same half-angle legs, with
// no angle in between (a skin evaluation rotates directions by them instead of calling sincos): each
// component within a few ulps of 1, absolute.
struct GapContactAngles {
  AngleAndComplement at_i, at_j;
  Vec2 turn_at_i, turn_at_j;
};
GapContactAngles skin_contact_angles(double R_i, double R_j, double d, double R_s, const char* pair = "i-j",
                                     double unit = 1.0);
// The turns alone (a skin's prestress needs no angle): the same bits as skin_contact_angles' turns, and
// the same errors.
struct GapContactTurns {
  Vec2 turn_at_i, turn_at_j;
};
GapContactTurns skin_contact_turns(double R_i, double R_j, double d, double R_s, const char* pair = "i-j",
                                   double unit = 1.0);

// gamma: the angle at i of the triangle of centres. Throws InputError on the triangle inequality.
AngleAndComplement configuration_angle(double d_ij, double d_ik, double d_jk, double unit = 1.0);

// alpha = 2 pi - gamma - beta_ij - beta_ik = (pi - gamma) + (pi/2 - beta_ij) + (pi/2 - beta_ik).
// Throws InputError when it is not positive (the skin does not reach particle i).
CoveredAngle covered_angle(const AngleAndComplement& gamma, const AngleAndComplement& beta_ij,
                           const AngleAndComplement& beta_ik);

// Every input is validated (positive, finite, a triangle, reachable); errors name the parameter.
EdgeParticleForces evaluate_edge_particle(const EdgeParticleGeometry& geometry, double P_v);

// The same forces from a covered angle already known (used by the skin of any packing).
EdgeParticleForces forces_from_angles(const CoveredAngle& angles, double R_i, double Rs_ij, double Rs_ik, double P_v);

// Regular form: equal particles of radius R_p, touching both neighbours, at configuration angle gamma
// (0 < gamma < 2 pi), one skin radius. Adds the contact force of the paper's triangle,
// F_n = F_v / (2 cos(gamma/2)): the two contacts with the skin neighbours balance F_v alone. F_n is
// only meaningful for gamma < pi; it is infinite or negative otherwise.
struct RegularEdgeForces {
  EdgeParticleForces forces;
  double F_n = 0;  // [N/mm], compression positive
};
RegularEdgeForces evaluate_regular_edge_particle(double R_p, double gamma, double R_s, double P_v);

// The skin model is one of rigid disks that touch or nearly touch: an overlap beyond 10 % of the smaller
// radius is no packing (a contact of a stiff polymer bead under 1 bar overlaps by about 1e-3 of it).
// InputError naming the distance `name` (e.g. "--dij", "d_ij") otherwise.
void require_packing_overlap(double R_a, double R_b, double d, std::string_view name);

}  // namespace vac
