#include "skin/length_solve.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/input_error.hpp"
#include "skin/skin.hpp"
#include "skin/unscaled.hpp"

namespace vac {
namespace {

// Brent on x = ln R_s, f(x) decreasing, f(lo) > 0 > f(hi). Stops when the bracket is 1e-13 relative in
// R_s wide (the answer then holds to 1e-12) or f is exactly zero.
SkinRadiusSolution brent_on_log_radius(const std::function<double(double)>& f, double lo, double hi) {
  struct Context {
    const std::function<double(double)>* f;
  } context{&f};
  gsl_function F;
  F.function = [](double x, void* p) { return (*static_cast<Context*>(p)->f)(std::exp(x)); };
  F.params = &context;
  gsl_set_error_handler_off();
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), gsl_root_fsolver_free);
  if (gsl_root_fsolver_set(solver.get(), &F, std::log(lo), std::log(hi)) != GSL_SUCCESS)
    throw InputError("the skin radius solve has no sign change between R_s = " + format_number(lo) + " and " +
                     format_number(hi) + " (in units of the packing's scale): no root is bracketed");
  SkinRadiusSolution s;
  bool converged = false;
  for (s.iterations = 1; s.iterations <= 300 && !converged; ++s.iterations) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) break;
    const double a = gsl_root_fsolver_x_lower(solver.get()), b = gsl_root_fsolver_x_upper(solver.get());
    converged = b - a < 1e-13 || f(std::exp(gsl_root_fsolver_root(solver.get()))) == 0.0;
  }
  // Brent halves a bracket of at most ln(1e21 / 1e-9) = 69 at worst every other step: 300 steps are far
  // more than 1e-13 needs, so not converging means f is not a continuous function of R_s here.
  if (!converged)
    throw InputError(
        "the skin radius solve did not meet its tolerance (1e-13 in ln R_s) in 300 Brent steps between R_s = " +
        format_number(std::exp(gsl_root_fsolver_x_lower(solver.get()))) + " and " +
        format_number(std::exp(gsl_root_fsolver_x_upper(solver.get()))) + " (in units of the packing's scale)");
  s.skin_radius = std::exp(gsl_root_fsolver_root(solver.get()));
  return s;
}

// Brackets the root of a decreasing f by doubling away from `guess`, then refines it with Brent.
SkinRadiusSolution solve_near(const std::function<double(double)>& f, double guess, const char* what) {
  double lo = guess, hi = guess;
  double f_lo = f(lo);
  if (f_lo == 0.0) return {guess, 0, 0};
  for (int k = 0; k < 200; ++k) {
    if (f_lo > 0) {
      hi = lo * 2;
      const double f_hi = f(hi);
      if (f_hi <= 0) break;
      lo = hi, f_lo = f_hi;
    } else {
      hi = lo;
      lo = lo / 2;
      f_lo = f(lo);
      if (f_lo > 0) break;
    }
    if (k == 199)
      throw InputError(std::string(what) + ": no skin radius within 2^200 of " + format_number(guess) + " mm");
  }
  return brent_on_log_radius(f, lo, hi);
}

// Every solve runs on the packing divided by 4^k (detail::scale_factor), where R_s and L are of order 1
// whatever the packing's size: a bracket search from 1e-9 r_min cannot underflow to 0 and loop forever.
// A tension T = R_s P_v is the same in both units when P_v is multiplied by the factor.
struct ScaledProblem {
  double factor;
  Packing disks;
  // Every disk checked first (detail::validate_packing), so that no search starts on a packing the skin
  // cannot resolve.
  explicit ScaledProblem(const Packing& d)
      : factor((detail::validate_packing(d, 1.0), detail::scale_factor(d))), disks(detail::scaled_packing(d, factor)) {}
  SkinRadiusSolution back(SkinRadiusSolution s) const {
    s.skin_radius *= factor;
    s.length *= factor;
    return s;
  }
};

void require_finite_circumference(const Disk& d) {
  if (!std::isfinite(2 * std::numbers::pi * d.radius))
    throw InputError("disk radius r = " + format_number(d.radius) + " mm: its circumference 2 pi r overflows a double");
}

[[noreturn]] void single_disk_length(const Disk& d) {
  require_finite_circumference(d);
  throw InputError(
      "a single disk's skin is its circumference 2 pi r = " + format_number(2 * std::numbers::pi * d.radius) +
      " mm whatever R_s: a skin length cannot set the skin radius");
}

// One disk: L = 2 pi r for any R_s, so T = EA (2 pi r - L0)/L0 sets R_s = T / P_v directly.
SkinRadiusSolution single_disk_elastic(const Disk& d, double axial_stiffness, double rest_length, double pressure) {
  require_finite_circumference(d);
  const double L = 2 * std::numbers::pi * d.radius;
  const double T = axial_stiffness * (L - rest_length) / rest_length;
  if (!(T > 0))
    throw InputError("rest length L0 = " + format_number(rest_length) + " mm is at least the disk's circumference " +
                     format_number(L) + " mm: the skin is slack and carries no tension");
  const double rs = T / pressure;
  require_positive_finite("the elastic skin's radius T / P_v", rs, "mm");
  return {rs, L, 0};
}

}  // namespace

namespace {
SkinLengthRange unscaled_range(const Packing& disks);  // below
}  // namespace

SkinRadiusSolution skin_radius_for_length_near(const Packing& disks, double target_length, double guess) {
  require_positive_finite("skin length L", target_length, "mm");
  require_positive_finite("R_s (the start of the search)", guess, "mm");
  if (disks.size() == 1) {
    if (target_length == 2 * std::numbers::pi * disks[0].radius) return {guess, target_length, 0};  // any R_s: keep it
    single_disk_length(disks[0]);
  }
  const ScaledProblem p(disks);
  const double L = target_length / p.factor;
  SkinRadiusSolution s =
      solve_near([&](double rs) { return skin_length(p.disks, rs) - L; }, guess / p.factor, "constant skin length");
  s.length = skin_length(p.disks, s.skin_radius);
  return p.back(s);
}

SkinRadiusSolution skin_radius_for_elastic_skin_near(const Packing& disks, double axial_stiffness, double rest_length,
                                                     double pressure, double guess) {
  require_positive_finite("EA", axial_stiffness, "N/mm");
  require_positive_finite("rest length L0", rest_length, "mm");
  require_positive_finite("P_v", pressure, "MPa");
  if (disks.size() == 1) return single_disk_elastic(disks[0], axial_stiffness, rest_length, pressure);
  const ScaledProblem p(disks);
  const double L0 = rest_length / p.factor, P = pressure * p.factor;
  const auto g = [&](double rs) { return axial_stiffness * (skin_length(p.disks, rs) - L0) / L0 - rs * P; };
  SkinRadiusSolution s;
  try {
    s = solve_near(g, guess / p.factor, "elastic skin");
  } catch (const InputError&) {
    // A slack skin drives the search to ever smaller R_s until the skin refuses one: name the cause.
    const SkinLengthRange range = unscaled_range(p.disks);
    if (L0 >= range.tight_wrap_length)
      throw InputError("rest length L0 = " + format_number(rest_length) + " mm is at least the tight-wrap length " +
                       format_number(range.tight_wrap_length * p.factor) +
                       " mm: the skin is slack and carries no tension");
    throw;
  }
  s.length = skin_length(p.disks, s.skin_radius);
  return p.back(s);
}

namespace {

SkinLengthRange unscaled_range(const Packing& disks) {
  // Every disk checked before any solve: a packing the skin cannot resolve (a radius below 2.3e-13 of
  // its extent) is refused here, not by every trace of the search below.
  detail::validate_packing(disks, 1.0);
  double r_min = INFINITY, r_max = 0;
  for (const Disk& d : disks) r_min = std::min(r_min, d.radius), r_max = std::max(r_max, d.radius);
  SkinLengthRange range;
  range.largest_radius = 1e12 * r_max;
  // The smallest closing radius: the least inflation at which the inflated disks are one cluster (half
  // the widest gap of the cheapest connection), by doubling and then bisection on connectivity, from
  // the smallest R_s the packing resolves (or 1e-9 r_min, if larger).
  double lo = std::max(1e-9 * r_min, detail::smallest_resolved_skin_radius(disks));
  if (!detail::inflated_disks_connected(disks, lo)) {
    // Bounds: lo >= 1e-9 r_min and the limit is 1e12 r_max, with r_max / r_min <= 1 / 2.3e-13 (the
    // resolution above), a ratio under 2^114: 120 doublings always reach it.
    constexpr int max_doublings = 120;
    double hi = lo;
    for (int k = 0; !detail::inflated_disks_connected(disks, hi); ++k) {
      hi *= 2;
      if (hi > range.largest_radius || k == max_doublings)
        throw InputError("no skin radius up to 1e12 r_max closes this packing");
    }
    // A bracket [hi / 2, hi] halved to 1e-15 of hi: 50 halvings; 64 is the bound.
    lo = hi / 2;
    for (int k = 0; k < 64 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (detail::inflated_disks_connected(disks, mid) ? hi : lo) = mid;
    }
    lo = hi;
  }
  range.smallest_radius = lo;
  range.tight_wrap_length = skin_length(disks, range.smallest_radius);
  range.hull_length = skin_length(disks, range.largest_radius);
  return range;
}

}  // namespace

SkinLengthRange skin_length_range(const Packing& disks) {
  if (disks.empty()) throw InputError("the packing has no disks");
  const ScaledProblem p(disks);
  SkinLengthRange r = unscaled_range(p.disks);
  r.smallest_radius *= p.factor, r.largest_radius *= p.factor, r.tight_wrap_length *= p.factor,
      r.hull_length *= p.factor;
  return r;
}

SkinRadiusSolution skin_radius_for_length(const Packing& disks, double target_length) {
  require_positive_finite("skin length L", target_length, "mm");
  if (disks.size() == 1) single_disk_length(disks[0]);
  const ScaledProblem p(disks);
  const SkinLengthRange range = unscaled_range(p.disks);
  const double L = target_length / p.factor;
  if (L < range.hull_length)
    throw InputError("skin length L = " + format_number(target_length) + " mm is below the convex-hull limit " +
                     format_number(range.hull_length * p.factor) + " mm: no skin radius gives it");
  if (L > range.tight_wrap_length)
    throw InputError("skin length L = " + format_number(target_length) + " mm is above the tight wrap " +
                     format_number(range.tight_wrap_length * p.factor) + " mm (at R_s = " +
                     format_number(range.smallest_radius * p.factor) + " mm): the skin would be slack");
  SkinRadiusSolution s = brent_on_log_radius([&](double rs) { return skin_length(p.disks, rs) - L; },
                                             range.smallest_radius, range.largest_radius);
  s.length = skin_length(p.disks, s.skin_radius);
  return p.back(s);
}

SkinRadiusSolution skin_radius_for_elastic_skin(const Packing& disks, double axial_stiffness, double rest_length,
                                                double pressure) {
  require_positive_finite("EA", axial_stiffness, "N/mm");
  require_positive_finite("rest length L0", rest_length, "mm");
  require_positive_finite("P_v", pressure, "MPa");
  if (disks.size() == 1) return single_disk_elastic(disks[0], axial_stiffness, rest_length, pressure);
  const ScaledProblem p(disks);
  const SkinLengthRange range = unscaled_range(p.disks);
  const double L0 = rest_length / p.factor, P = pressure * p.factor;
  if (L0 >= range.tight_wrap_length)
    throw InputError("rest length L0 = " + format_number(rest_length) + " mm is at least the tight-wrap length " +
                     format_number(range.tight_wrap_length * p.factor) +
                     " mm: the skin is slack and carries no tension");
  // g(R_s) = EA (L - L0)/L0 - R_s P_v: positive at the tight wrap, decreasing, -> -infinity.
  const auto g = [&](double rs) { return axial_stiffness * (skin_length(p.disks, rs) - L0) / L0 - rs * P; };
  if (g(range.largest_radius) > 0)
    throw InputError("EA = " + format_number(axial_stiffness) + " N/mm with L0 = " + format_number(rest_length) +
                     " mm: the skin's tension exceeds R_s P_v even at R_s = 1e12 r_max, where the skin is the convex "
                     "hull: it is inextensible to within 1e-12, so give its length instead");
  // T = R_s P_v overtakes the bounded EA strain: g(largest) <= 0 above, and from the smallest to the
  // largest radius is a ratio under 2^114 (unscaled_range), so 57 quadruplings reach it; 64 is the bound.
  double hi = range.smallest_radius;
  for (int k = 0; g(hi) > 0; ++k) {
    if (k == 64) throw std::logic_error("elastic skin: no bracket in 64 quadruplings though g(1e12 r_max) <= 0");
    hi = std::min(4 * hi, range.largest_radius);
  }
  SkinRadiusSolution s = brent_on_log_radius(g, range.smallest_radius, hi);
  s.length = skin_length(p.disks, s.skin_radius);
  return p.back(s);
}

}  // namespace vac
