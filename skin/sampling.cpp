#include "skin/sampling.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "skin/outline.hpp"

namespace vac {

std::vector<Vec2> skin_points_at_spacing(const Skin& skin, const Packing& disks, double max_spacing,
                                         std::size_t max_points) {
  if (!(max_spacing > 0) || !std::isfinite(max_spacing))
    throw InputError("bead spacing " + format_number(max_spacing) + " mm: must be a positive, finite length");
  const std::vector<OutlineArc> pieces = skin_outline_arcs(skin, disks);
  double total = 0;
  for (const OutlineArc& p : pieces) total += p.length();
  const double wanted = std::ceil(total / max_spacing);
  if (!(wanted <= static_cast<double>(max_points)))
    throw InputError("bead spacing " + format_number(max_spacing) + " mm along a skin of " + format_number(total) +
                     " mm needs more than " + std::to_string(max_points) + " beads");
  const std::size_t n = std::max<std::size_t>(3, static_cast<std::size_t>(wanted));
  std::vector<Vec2> points;
  points.reserve(n);
  // Walk the pieces once: point k sits at arc length k L / n.
  std::size_t piece = 0;
  double piece_start = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = total * static_cast<double>(k) / static_cast<double>(n);
    while (piece + 1 < pieces.size() && s >= piece_start + pieces[piece].length())
      piece_start += pieces[piece++].length();
    points.push_back(pieces[piece].at_length(std::min(s - piece_start, pieces[piece].length())));
  }
  return points;
}

}  // namespace vac
