#include "dem/models/bead_chain_layout.hpp"

#include <algorithm>
#include <cmath>

#include "skin/compute.hpp"
#include "skin/sampling.hpp"

namespace vac::dem {

std::vector<Vec2> generated_bead_layout(const Packing& disks, double bead_radius, double max_spacing,
                                        double skin_radius) {
  Packing inflated = disks;
  for (Disk& d : inflated) d.radius += bead_radius;
  const Skin skin = compute_skin(inflated, skin_radius, 1.0);
  return skin_points_at_spacing(skin, inflated, max_spacing);
}

double twice_signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return a;
}

std::optional<std::size_t> segment_breaking_spacing_rule(const std::vector<Vec2>& beads, double bead_radius,
                                                         double smallest_radius) {
  for (std::size_t k = 0; k < beads.size(); ++k)
    if (!(norm(beads[(k + 1) % beads.size()] - beads[k]) - 2 * bead_radius < smallest_radius)) return k;
  return std::nullopt;
}

void PolygonStrips::build(std::span<const Vec2> polygon) {
  polygon_ = polygon;
  const std::size_t n = polygon.size();
  double y1 = -INFINITY;
  y0_ = INFINITY;
  for (Vec2 p : polygon) y0_ = std::min(y0_, p.y), y1 = std::max(y1, p.y);
  const std::size_t strips = std::max<std::size_t>(1, n / 4);
  height_ = (y1 - y0_) / static_cast<double>(strips);
  if (!(height_ > 0)) height_ = 1;
  auto strip_of = [&](double y) {
    const double s = std::floor((y - y0_) / height_);
    return static_cast<std::size_t>(std::clamp(s, 0.0, static_cast<double>(strips - 1)));
  };
  start_.assign(strips + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = polygon[k], b = polygon[(k + 1) % n];
    for (std::size_t s = strip_of(std::min(a.y, b.y)); s <= strip_of(std::max(a.y, b.y)); ++s) ++start_[s + 1];
  }
  for (std::size_t s = 0; s < strips; ++s) start_[s + 1] += start_[s];
  segments_.resize(start_.back());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = polygon[k], b = polygon[(k + 1) % n];
    for (std::size_t s = strip_of(std::min(a.y, b.y)); s <= strip_of(std::max(a.y, b.y)); ++s)
      segments_[fill_[s]++] = k;
  }
}

bool PolygonStrips::contains(Vec2 p) const {
  const std::span<const Vec2> poly = polygon_;
  const std::size_t strips = start_.size() - 1;
  const double s = std::floor((p.y - y0_) / height_);
  if (!(s >= 0) || s >= static_cast<double>(strips) + 1) return false;  // above or below the whole polygon
  const std::size_t strip = std::min(static_cast<std::size_t>(s), strips - 1);
  bool inside = false;
  for (std::size_t m = start_[strip]; m < start_[strip + 1]; ++m) {
    const std::size_t k = segments_[m];
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    // Half-open in y, so a ray through a vertex counts the vertex once.
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

std::size_t nearest_segment(std::span<const Vec2> polygon, Vec2 p) {
  std::size_t best = 0;
  double d_best = INFINITY;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2 a = polygon[k], d = polygon[(k + 1) % polygon.size()] - a;
    const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
    if (const double dist = norm(p - (a + t * d)); dist < d_best) d_best = dist, best = k;
  }
  return best;
}

}  // namespace vac::dem
