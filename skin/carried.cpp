// carry_walk: the topology of the last fresh walk, used again while the walk's certificate holds.
#include <cmath>

#include "analytic/edge_particle.hpp"
#include "skin/carried_skin.hpp"
#include "skin/unscaled.hpp"

namespace vac::detail {
namespace {

// A fresh walk starts at the disk reaching furthest in +x, from its angle 0, which lies inside that
// visit's covered arc (no other inflated disk reaches the point). Carried over, the cycle is turned to
// begin at that visit, so the topology is the fresh walk's list itself. It is asked for by more than
// rounding (1e-9 rad), or the walk runs afresh.
constexpr double start_margin = 1e-9;

}  // namespace

bool carry_walk(const Packing& disks, double factor, double skin_radius, const CarriedMotion& motion,
                CarriedSkinAccess::State& carried, SkinTopology& topology) {
  if (carried.seen.size() != disks.size() || factor != carried.factor || skin_radius != carried.skin_radius)
    return false;
  // (holds_within is also below half the connectivity certificate's slack: its tree still joins them.)
  if (!motion.same_radii || !(motion.moved < carried.holds_within)) return false;
  const std::size_t start = motion.start;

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
  const double enter =
      std::atan2(back.y, back.x) + skin_contact_angle(d.radius, before.radius, norm(back), skin_radius).angle;
  const double exit =
      std::atan2(ahead.y, ahead.x) - skin_contact_angle(d.radius, after.radius, norm(ahead), skin_radius).angle;
  const double to_zero = wrap_positive(-enter), covered = wrap_positive(exit - enter);
  if (!(to_zero > start_margin && covered - to_zero > start_margin)) return false;

  // The cycle from `first` on, then its beginning (one integer division a visit was a tenth of an update).
  topology.particle.assign(cycle.begin() + static_cast<std::ptrdiff_t>(first), cycle.end());
  topology.particle.insert(topology.particle.end(), cycle.begin(), cycle.begin() + static_cast<std::ptrdiff_t>(first));
  ++carried.carried_walks;
  ++carried.connectivity.reuses;
  return true;
}

}  // namespace vac::detail

namespace vac {

bool CarriedSkin::seed_connectivity(std::size_t n, const std::uint32_t* first, const std::uint32_t* second,
                                    std::size_t pairs) {
  if (!state_.connectivity.edges.empty()) return false;
  state_.connectivity = connectivity_certificate_from_pairs(n, first, second, pairs);
  return true;
}

}  // namespace vac
