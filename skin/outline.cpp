#include "skin/outline.hpp"

#include <algorithm>
#include <cmath>

namespace vac {

std::vector<OutlineArc> skin_outline_arcs(const Skin& skin, const Packing& disks) {
  std::vector<OutlineArc> arcs;
  for (std::size_t k = 0; k < skin.covered.size(); ++k) {
    const CoveredArc& a = skin.covered[k];
    const Disk& d = disks[a.particle];
    arcs.push_back({d.centre, d.radius, a.theta_start, a.alpha});
    if (k < skin.arcs.size()) {
      const SkinArc& s = skin.arcs[k];
      // The skin arc turns clockwise around its probe centre from this arc's end to the next's start.
      const Vec2 from = a.end_point - s.centre;
      arcs.push_back({s.centre, s.radius, std::atan2(from.y, from.x), -s.angle});
    }
  }
  return arcs;
}

std::vector<Vec2> skin_outline(const Skin& skin, const Packing& disks) {
  std::vector<Vec2> points;
  if (skin.covered.empty()) return points;
  double r_mean = 0;
  for (const Disk& d : disks) r_mean += d.radius / static_cast<double>(disks.size());
  for (const OutlineArc& a : skin_outline_arcs(skin, disks)) {
    if (a.sweep < 0 && a.radius >= 1e6 * r_mean) continue;  // drawn as its chord
    const int n = std::max(2, static_cast<int>(std::ceil(std::fabs(a.sweep) / (3.0 * 3.14159265358979323846 / 180.0))));
    for (int k = 0; k <= n; ++k) points.push_back(a.centre + a.radius * unit_at_angle(a.from + a.sweep * k / n));
  }
  points.push_back(points.front());
  return points;
}

}  // namespace vac
