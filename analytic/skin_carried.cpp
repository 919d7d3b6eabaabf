// carry_walk: the topology of the last fresh walk, used again while the walk's certificate holds.
#include <cmath>
#include <numbers>

#include "analytic/edge_particle.hpp"
#include "analytic/skin.hpp"
#include "analytic/skin_unscaled.hpp"

namespace vac::detail {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

double wrapped(double angle) {  // into [0, 2 pi)
  double a = std::fmod(angle, two_pi);
  return a < 0 ? a + two_pi : a;
}

// A fresh walk starts at the disk reaching furthest in +x, from its angle 0, which lies inside that
// visit's covered arc (no other inflated disk reaches the point). Carried over, the cycle is turned to
// begin at that visit, so the topology is the fresh walk's list itself. It is asked for by more than
// rounding (1e-9 rad), or the walk runs afresh.
constexpr double start_margin = 1e-9;

}  // namespace

bool carry_walk(const Packing& disks, double factor, double skin_radius, double r_max, CarriedSkin& carried,
                SkinTopology& topology) {
  const Packing& seen = carried.seen;
  if (seen.empty() || seen.size() != disks.size() || factor != carried.factor || skin_radius != carried.skin_radius)
    return false;
  // One pass: how far the furthest disk moved, whether every radius is the one the walk saw, and the
  // start a fresh walk would take (the first of equals, as trace_skin_unscaled).
  double moved_squared = 0, furthest = disks[0].centre.x + disks[0].radius;
  bool same_radii = true;
  std::size_t start = 0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const double dx = disks[i].centre.x - seen[i].centre.x, dy = disks[i].centre.y - seen[i].centre.y;
    const double m = dx * dx + dy * dy;
    moved_squared = m > moved_squared ? m : moved_squared;
    same_radii &= disks[i].radius == seen[i].radius;
    const double reach = disks[i].centre.x + disks[i].radius;
    if (reach > furthest) furthest = reach, start = i;
  }
  if (!same_radii || !(std::sqrt(moved_squared) < carried.holds_within)) return false;
  if (!connectivity_holds(disks, carried.connectivity, std::min(skin_radius, r_max))) return false;

  const std::vector<std::size_t>& cycle = carried.topology.particle;
  const std::size_t n = cycle.size();
  std::size_t first = n;
  for (std::size_t k = 0; k < n; ++k)
    if (cycle[k] == start) {
      if (first != n) return false;  // visited twice: which arc holds angle 0 is left to a fresh walk
      first = k;
    }
  if (first == n) return false;
  const Disk& d = disks[start];
  const Disk& before = disks[cycle[(first + n - 1) % n]];
  const Disk& after = disks[cycle[(first + 1) % n]];
  const Vec2 back = before.centre - d.centre, ahead = after.centre - d.centre;
  const double enter = std::atan2(back.y, back.x) + skin_contact_angle(d.radius, before.radius, norm(back), skin_radius).angle;
  const double exit = std::atan2(ahead.y, ahead.x) - skin_contact_angle(d.radius, after.radius, norm(ahead), skin_radius).angle;
  const double to_zero = wrapped(-enter), covered = wrapped(exit - enter);
  if (!(to_zero > start_margin && covered - to_zero > start_margin)) return false;

  topology.particle.resize(n);
  for (std::size_t k = 0; k < n; ++k) topology.particle[k] = cycle[(first + k) % n];
  ++carried.carried_walks;
  ++carried.connectivity.reuses;
  return true;
}

}  // namespace vac::detail
