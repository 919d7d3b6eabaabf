#pragma once
// The geometry of a bead chain, apart from its dynamics: where the beads start, the rule their spacing
// must keep, and whether a point lies inside the polygon of bead centres (leakage).
//
// Generated layout: the bead centres follow the skin that the atmospheric pressure Model traces around
// the packing with every particle inflated by the bead radius r_b, at the skin radius R_s (the bead
// line of a chain that rests on the particles). As r_b -> 0 that line tends to the skin of the packing
// itself, so the chain's limit is the APM's skin exactly, not up to a fitted offset.
//
// The spacing rule: a particle of radius R passes between two beads only through a gap of 2 R between
// their surfaces. The layout keeps every gap, |x_k+1 - x_k| - 2 r_b, below R_min, the radius of the
// smallest enclosed particle: half the gap that lets it pass, so the chain may stretch by R_min / s more
// before any particle can leave (and the leakage check catches one that does).
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/disk.hpp"

namespace vac::dem {

// Bead centres at most `max_spacing` apart (mm) along the skin of `disks` inflated by `bead_radius`, at
// `skin_radius` (mm); counter-clockwise. InputError as trace_skin's when the inflated packing has no skin.
std::vector<Vec2> generated_bead_layout(const Packing& disks, double bead_radius, double max_spacing,
                                        double skin_radius);

// Twice the signed area of the polygon (positive: counter-clockwise).
double twice_signed_area(const std::vector<Vec2>& polygon);

// The first segment k (bead k to k+1, closed) whose gap breaks the spacing rule, or nullopt.
std::optional<std::size_t> segment_breaking_spacing_rule(const std::vector<Vec2>& beads, double bead_radius,
                                                         double smallest_radius);

// Point-in-polygon by crossing number, against a closed polygon's horizontal strips so that a query
// costs the few segments of its strip: O(n) to build, O(1) per point for an outline whose segments are
// short against its height.
class PolygonStrips {
public:
  // Keeps a view of `polygon`, which must outlive the queries; the buffers are reused by the next build.
  void build(std::span<const Vec2> polygon);
  bool contains(Vec2 p) const;

private:
  std::span<const Vec2> polygon_;
  double y0_ = 0, height_ = 1;
  std::vector<std::size_t> start_, segments_, fill_;
};

// The segment (bead k to k+1) nearest to p.
std::size_t nearest_segment(std::span<const Vec2> polygon, Vec2 p);

}  // namespace vac::dem
