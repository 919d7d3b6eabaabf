#pragma once
// The skin's outline, for drawing and for sampling points on it (skin/outline.cpp).
#include <cmath>
#include <vector>

#include "core/disk.hpp"
#include "skin/skin.hpp"

namespace vac {

// The skin's outline as circular arcs, in order from the first covered arc: each covered arc
// (counter-clockwise about its particle, positive sweep) followed by its skin arc (clockwise about the
// probe centre, negative sweep).
struct OutlineArc {
  Vec2 centre;
  double radius = 0, from = 0, sweep = 0;  // mm, rad, rad
  double length() const { return radius * std::fabs(sweep); }
  Vec2 at_length(double s) const { return centre + radius * unit_at_angle(from + std::copysign(s / radius, sweep)); }
};
std::vector<OutlineArc> skin_outline_arcs(const Skin& skin, const Packing& disks);
// The skin as a closed polyline (mm) for drawing: every covered arc and skin arc sampled at about one
// point per 3 degrees (at least 2 per arc); a skin arc of more than 1e6 times the mean particle radius
// is drawn as its chord.
std::vector<Vec2> skin_outline(const Skin& skin, const Packing& disks);

}  // namespace vac
