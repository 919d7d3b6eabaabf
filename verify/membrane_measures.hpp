#pragma once
// What the bead-chain checks measure on a relaxed Snapshot: the chain's free spans (Young–Laplace), its
// wrapped arcs (the line load on a particle) and its effective skin radius.
//
// A free span is a run of beads touching no particle. In equilibrium each of its beads balances the two
// segment tensions T against the pressure on its two half segments. With equal segments of length l
// turning by dtheta at the bead: 2 T sin(dtheta/2) = P_v l cos(dtheta/2), and the beads lie on a circle
// of radius rho = l / (2 sin(dtheta/2)). Together:
//     rho = (T / P_v) sqrt(1 + (P_v l / 2T)^2),
// the discrete Young–Laplace law. The continuum law rho = T / P_v (eq. 1 read backwards) is its limit,
// with the discretisation error 1 / cos(dtheta/2) - 1 = 1 / sqrt(1 - (l / 2 rho)^2) - 1 ~ (l / rho)^2 / 8:
// it falls with the square of the bead spacing.
//
// On a wrapped arc (a bead on particle p, its neighbours on the same circle of radius a about p's
// centre, the chords l1 and l2 and tensions T1 and T2 of its two segments) the radial balance gives the
// contact force
//     F = (T1 l1 + T2 l2) / 2a + (P_v / 2) (l1 cos(phi1/2) + l2 cos(phi2/2)),  sin(phi/2) = l / 2a,
// whose continuum limit per unit length is the line load P_v + T / a of the issue. Where the chain
// leaves the particle the beads step off the circle over a few spacings (the bead contacts' compliance
// lets the load fall off gradually): the law is checked where the neighbours lie on the bead's circle.
#include <optional>
#include <vector>

#include "dem/membrane_view.hpp"

namespace vac::verify {

using dem::membrane_view;
using dem::MembraneView;

struct Circle {
  Vec2 centre;
  double radius = 0;
  double rms = 0;  // mm, of the distances from the circle
};
// Geometric least squares (Gauss-Newton from the algebraic fit); needs 3 points not on one line.
Circle fit_circle(const std::vector<Vec2>& points);

struct FreeSpan {
  std::vector<std::size_t> beads;  // chain indices, in order
  double tension = 0;              // N/mm, mean over the segments between its beads
  double spread = 0;               // (max - min) / mean of those tensions
  double segment = 0;              // mm, their mean length
  double pressure = 0;             // MPa
  Circle fit;
  double continuum_radius() const { return tension / pressure; }  // T / P_v
  double discrete_radius() const;                                 // (T / P_v) sqrt(1 + (P_v l / 2T)^2)
  double continuum_error() const { return discrete_radius() / continuum_radius() - 1; }
};
// The free spans of at least `min_beads` beads (a circle needs 3; the default keeps 5 so that the fit is
// overdetermined).
std::vector<FreeSpan> free_spans(const dem::Snapshot& s, const MembraneView& m, std::size_t min_beads = 5);

struct WrappedBead {
  std::size_t bead = 0, particle = 0;
  double contact_force = 0;                       // N/mm (normal)
  double chord[2] = {0, 0};                       // mm, the segments before and after it
  double tension[2] = {0, 0};                     // N/mm, likewise
  double radius = 0;                              // a, mm: its distance from the particle's centre
  double predicted_force(double pressure) const;  // the radial balance above
  double line_load() const { return 2 * contact_force / (chord[0] + chord[1]); }  // N/mm per mm
  double continuum_line_load(double pressure) const { return pressure + 0.5 * (tension[0] + tension[1]) / radius; }
};
// Beads touching exactly one particle whose two neighbours touch it too and lie on the bead's circle
// about its centre to `on_circle` (relative; a neighbour off the circle by e turns its chord by e / l,
// which moves F by about e a / l^2 of itself, 625 e / a for l = a / 25).
std::vector<WrappedBead> wrapped_beads(const dem::Snapshot& s, const MembraneView& m, double on_circle = 1e-11);

}  // namespace vac::verify
