#include "skin/walk_certificate.hpp"

#include <algorithm>
#include <cmath>

namespace vac {
namespace {

// The bound's own rounding (a few operations, each within half an ulp) is covered by this factor.
constexpr double bound_safety = 1.0 + 1e-9;

// d(phi +- beta)/d(eps) at eps = 0: the slope of entry_angle_bound, for a first estimate of delta.
double bound_slope(const WalkTriangle& t) {
  const double product = (t.a + t.c + t.d) * (t.c - t.a + t.d) * (t.a - t.c + t.d) * (t.a + t.c - t.d);
  if (!(product > 0.0)) return INFINITY;
  return 1.0 / t.d + (t.d * t.d + std::fabs(t.c * t.c - t.a * t.a)) / (std::sqrt(product) * t.d);
}

bool visit_holds(const WalkRecord& r, const WalkVisitBound& v, double eps) {
  if (!(eps < v.far_slack)) return false;
  const double winner = entry_angle_bound(v.winner, eps), theta = entry_angle_bound(v.entered_from, eps);
  if (!(winner + theta < v.covered_low) || !(winner + theta < v.covered_high)) return false;
  for (std::uint32_t k = v.competitors_begin; k < v.competitors_end; ++k) {
    const WalkCompetitor& c = r.competitors[k];
    const double own = entry_angle_bound(c.triangle, eps);
    if (!(own + winner < c.order_margin) || !(own + theta < c.wrap_margin)) return false;
  }
  return true;
}

}  // namespace

double entry_angle_bound(const WalkTriangle& t, double eps) {
  if (!(eps < t.d)) return INFINITY;
  const double nearer = t.d - eps;
  const double s1 = t.a + t.c + t.d - eps, s2 = t.c - t.a + t.d - eps, s3 = t.a - t.c + t.d - eps,
               s4 = t.a + t.c - t.d - eps;
  if (!(s2 > 0.0 && s3 > 0.0 && s4 > 0.0)) return INFINITY;
  const double direction = eps / nearer;
  const double further = t.d + eps;
  const double beta =
      eps * (further * further + std::fabs(t.c * t.c - t.a * t.a)) / (std::sqrt(s1 * s2 * s3 * s4) * nearer);
  return (direction + beta) * bound_safety;
}

bool walk_holds_within(const WalkRecord& record, double delta) {
  if (!record.certifiable || record.visits.empty()) return false;
  const double eps = 2.0 * delta;
  for (const WalkVisitBound& v : record.visits)
    if (!visit_holds(record, v, eps)) return false;
  return true;
}

double certified_displacement(const WalkRecord& record, double r_min) {
  if (!record.certifiable || record.visits.empty()) return 0.0;
  // First estimate: every bound at its slope at eps = 0 (the bounds grow faster than that, so the
  // estimate is then halved until the exact test passes).
  double delta = 0.25 * r_min;
  for (const WalkVisitBound& v : record.visits) {
    const double winner = bound_slope(v.winner), theta = bound_slope(v.entered_from);
    delta = std::min({delta, 0.5 * v.far_slack, 0.5 * v.covered_low / (2.0 * (winner + theta)),
                      0.5 * v.covered_high / (2.0 * (winner + theta))});
    for (std::uint32_t k = v.competitors_begin; k < v.competitors_end; ++k) {
      const WalkCompetitor& c = record.competitors[k];
      const double own = bound_slope(c.triangle);
      delta =
          std::min({delta, 0.5 * c.order_margin / (2.0 * (own + winner)), 0.5 * c.wrap_margin / (2.0 * (own + theta))});
    }
  }
  if (!(delta > 0x1p-30 * r_min)) return 0.0;
  for (int halvings = 0; halvings < 8; ++halvings, delta *= 0.5)
    if (walk_holds_within(record, delta)) return delta;
  return 0.0;
}

}  // namespace vac
