#pragma once
// When a packing moves a little, the skin walk (skin/trace.cpp) makes every choice again: a bound that
// lets a DEM carry the skin's topology from one update to the next instead of walking it afresh.
//
// At a visit to disk i, entered at theta = phi_ip + beta_ip from the previous disk p, the walk goes on
// to the disk j* whose entry angle e_j = phi_ij - beta_ij comes first counter-clockwise from theta (the
// smallest turn t_j = wrap(e_j - theta)); t_j* is the covered arc. Each of those angles belongs to a
// triangle: centres i and j at distance d, sides a = r_i + R_s at i and c = r_j + R_s opposite beta. If
// no disk moves by more than delta, d moves by at most eps = 2 delta, the direction i -> j by at most
// asin(eps / d) <= eps / (d - eps), and beta, with cos beta = (a^2 + d^2 - c^2) / (2 a d), by at most
//   eps max|d beta / d d| = eps max |d^2 - a^2 + c^2| / (4 A d)     (A the triangle's area),
// where 16 A^2 = (a + c + d)(c - a + d)(a - c + d)(a + c - d) and every factor is bounded below over
// [d - eps, d + eps] by moving d by eps the unfavourable way; where a factor reaches 0 (inflated disks
// that just touch, or one inside the other) there is no bound, and no certificate.
//
// The choices are then certain (every one of them, with the exact turns' own ordering) when, at every
// visit, for every competitor j (a disk whose inflated disk the circle of i enters):
//   bound_j + bound_j* < t_j - t_j* - tie          (j* still comes first: the walk's tie rule never runs)
//   bound_j + bound_theta < 2 pi - t_j             (j does not wrap around to a turn near 0)
// and bound_j* + bound_theta keeps the covered arc inside (skip, 2 pi - skip), and every disk that does
// not compete is further than eps beyond reach (it cannot join). The turns come from the walk: exact for
// the few it evaluates, else the screened pseudo-angle, whose slope in the angle is at most 1, so a
// difference of pseudo-angles is at most the difference of angles, less the screen's error twice
// (skin_walk_screen.hpp: 7e-8 rad by its analysis, 2.3e-8 measured; 1e-6 taken here, the bound its test
// holds it to).
#include <cstdint>
#include <vector>

#include "core/disk.hpp"

namespace vac {

// One decision's triangle: centres at distance d, sides a (at the visited disk) and c (opposite beta).
struct WalkTriangle {
  double d = 0, a = 0, c = 0;
};

// The most phi +- beta of the triangle can move (rad) while the centres' distance moves by at most eps
// and the direction by at most eps / (d - eps); INFINITY where that leaves the triangle's range.
double entry_angle_bound(const WalkTriangle& t, double eps);

struct WalkCompetitor {
  WalkTriangle triangle;
  double order_margin = 0;  // rad: t_j - t_j* - tie tolerance, a lower bound
  double wrap_margin = 0;   // rad: 2 pi - t_j, a lower bound
};

struct WalkVisitBound {
  WalkTriangle winner, entered_from;
  double covered_low = 0, covered_high = 0;  // rad: how far the covered arc may shrink, and grow
  double far_slack = 0;                      // length: every disk not competing is at least this further than reach
  std::uint32_t competitors_begin = 0, competitors_end = 0;
};

// What a fresh walk records of its choices, for the certificate.
struct WalkRecord {
  std::vector<WalkVisitBound> visits;  // in the topology's order
  std::vector<WalkCompetitor> competitors;
  bool certifiable = true;  // false: a skipped empty arc or a candidate filter, which the bound does not cover
};

// Whether every choice is certain to be made again when no disk moves by more than delta.
bool walk_holds_within(const WalkRecord& record, double delta);

// A displacement (length) under which the walk holds, found from the record's margins (0: none found
// down to 2^-30 r_min).
double certified_displacement(const WalkRecord& record, double r_min);

}  // namespace vac
