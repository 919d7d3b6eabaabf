#pragma once
// Points at equal arc length along a skin's outline (the covered arcs and the skin arcs between them,
// counter-clockwise from the first covered arc's start): the layout of a bead chain that follows it.
#include <vector>

#include "skin/skin.hpp"

namespace vac {

// ceil(perimeter / max_spacing) points, at least 3, one arc length L/n apart along the outline; the chord
// between neighbours is then at most max_spacing. Throws InputError for a non-positive spacing or one
// that would need more than `max_points`.
std::vector<Vec2> skin_points_at_spacing(const Skin& skin, const Packing& disks, double max_spacing,
                                         std::size_t max_points = 10'000'000);

}  // namespace vac
