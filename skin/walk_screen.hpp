#pragma once
// A cheap screen for the skin walk's choice of the next disk (skin/trace.cpp). From angle theta on the
// inflated circle of disk i, the walk goes on to the disk j whose inflated disk the circle enters first:
// the smallest turn wrap(phi_ij - beta_ij - theta), each with an atan2 and the compensated law of cosines
// of skin_contact_angle(). Most neighbours are nowhere near the smallest turn, so each is first screened
// by a pseudo-angle of the turn (no atan2, no compensated sums), and only those that can be the smallest
// are evaluated exactly, in their own order, by the walk's unchanged rule. The walk's choices, and so
// every skin, are those of evaluating all of them exactly.
//
// The pseudo-angle of a direction w (any length) is monotone in its angle over [0, 2 pi) -> [0, 4):
// y/(x + y) in the first quadrant, 1 + ... in the second, and so on; its slope is 1/(|cos| + |sin|)^2, in
// [1/2, 1], so an error of E rad in the angle is at most E in the pseudo-angle. The screened turn's angle
// error E: beta from cos beta = (d^2 + (R_i - R_j)(R_i + R_j + 2 R_s)) / (2 d (R_i + R_s)), whose
// rounding (a few ulps of a value at most about 2) moves beta by at most sqrt(2 * 10 u) = 7e-8 rad where
// sin beta -> 0 and less elsewhere; the direction of i->j is the exact code's. With the walk's tie
// tolerance t = 1e-12 rad, every j within t of the smallest exact turn has a pseudo-angle within t + 2E
// of the smallest pseudo-angle; screen_window = 1e-5 is 70 times that. Turns that wrap (a pseudo-angle
// within the window of 0 or of 4) are always evaluated exactly.
#include <algorithm>
#include <cmath>

#include "core/vec2.hpp"

namespace vac {

inline constexpr double screen_window = 1e-5;

inline double pseudo_angle(Vec2 w) {
  if (w.y >= 0) return w.x >= 0 ? w.y / (w.x + w.y) : 1.0 + (-w.x) / (w.y - w.x);
  return w.x < 0 ? 2.0 + (-w.y) / (-w.x - w.y) : 3.0 + w.x / (w.x - w.y);
}

// The screened turn from the direction `from` (unit) on the inflated circle of disk i (radius R_i) to
// where it enters the inflated disk j (R_j) at centre offset v = c_j - c_i, |v| = d, skin radius R_s.
// The pseudo-angle needs the entry direction only up to a positive factor, so it is taken as
// v N + perp(v) S with cos beta = N / D, sin beta = S / D (D = 2 d (R_i + R_s)), i.e. the unit entry
// direction times d D: no division but the pseudo-angle's own. S = sqrt((D - N)(D + N)) carries the same
// rounding as sqrt(1 - cos^2 beta) above. Precondition (the walk's own filters): |R_i - R_j| < d <
// R_i + R_j + 2 R_s.
inline double screened_turn(Vec2 from, Vec2 v, double d, double R_i, double R_j, double R_s) {
  const double D = 2.0 * d * (R_i + R_s);
  const double N = std::clamp(d * d + (R_i - R_j) * (R_i + R_j + 2.0 * R_s), -D, D);
  const double S = std::sqrt((D - N) * (D + N));
  const Vec2 entry{v.x * N + v.y * S, v.y * N - v.x * S};  // v turned by -beta, times D
  return pseudo_angle({dot(from, entry), cross(from, entry)});
}

}  // namespace vac
