// The skin's public entry points, scale-free. The packing is divided by 4^k, the even power of two
// nearest its largest radius, before any computation, and every length of the answer multiplied back.
// A power of two is exact in binary floating point, and an even one commutes with square roots too, so
// every intermediate of the computation is exactly 4^-k times what it would be unscaled: the answers are
// bit for bit the same where nothing overflows, and radii from 1e-300 to 1e300 mm stay in range.
//
// What scaling cannot fix is refused, naming the input: a skin radius beyond 1e12 r_max (the skin is the
// convex hull there to within 1e-12 of its length, and the Hertz-type sums lose their digits), one
// below what the coordinates resolve (the gaps between touching disks would be rounding noise), and
// forces or lengths that overflow a double.
#include <immintrin.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "skin/compute.hpp"

#include "core/input_error.hpp"
#include "skin/unscaled.hpp"

namespace vac {
namespace {

struct Scaled {
  Packing disks;
  double factor = 1;                        // lengths of `disks` are the originals divided by this
  double r_min = 0, r_max = 0, extent = 0;  // of the scaled packing: radii, and max |centre| + r_max
};

// A disk's lengths times 4^-k (exact where 4^-k is a double: detail::scale_into).
inline Disk scaled_disk(const Disk& d, double inverse) {
  return {{d.centre.x * inverse, d.centre.y * inverse}, d.radius * inverse};
}

// Scaled's extremes, disk by disk.
struct Extremes {
  double r_min = INFINITY, r_max = 0, reach = 0;
  void add(const Disk& d) {
    r_min = d.radius < r_min ? d.radius : r_min;
    r_max = d.radius > r_max ? d.radius : r_max;
    const double far = std::max(std::fabs(d.centre.x), std::fabs(d.centre.y));
    reach = far > reach ? far : reach;
  }
  void into(Scaled& s) const { s.r_min = r_min, s.r_max = r_max, s.extent = reach + r_max; }
};

// The scaled copy and its extremes, into `storage` (whose capacity a caller that scales every update
// keeps: CarriedSkin::scratch).
Scaled scaled(const Packing& disks, double largest_radius, Packing storage = {}) {
  Scaled s;
  s.factor = detail::scale_factor_for(largest_radius);
  storage.resize(disks.size());
  detail::scale_into(disks, s.factor, storage);
  Extremes e;
  for (const Disk& d : storage) e.add(d);
  e.into(s);
  s.disks = std::move(storage);
  return s;
}

// The packing a fresh walk needs: the Packing itself, or the view's disks copied into `storage`.
const Packing& as_packing(const Packing& disks, Packing&) { return disks; }
const Packing& as_packing(const DiskView& disks, Packing& storage) { return storage = disks.packing(); }

}  // namespace

namespace detail {

// A function of its own with its sums in locals: inlined into its caller, GCC kept them in memory, a
// store and a load in each chain of maxima for every disk. `from` and `state` let the four-wide pass
// below hand its tail to it.
template <class Disks>
[[gnu::noinline]] CarriedPass pass_over_scalar(const Disks& disks, const Disk* seen, double inverse, std::size_t from,
                                               CarriedPass state) {
  bool valid = state.valid, same_radii = state.same_radii;
  double largest = state.largest, smallest = state.smallest, reach = state.reach, moved_squared = state.moved_squared,
         furthest = state.furthest;
  std::size_t start = state.start;
  const std::size_t n = disks.size();
  for (std::size_t i = from; i < n; ++i) {
    const Disk in = disks[i];
    valid &= int{std::isfinite(in.centre.x)} & int{std::isfinite(in.centre.y)} & int{std::isfinite(in.radius)} &
             int{in.radius > 0.0};
    largest = in.radius > largest ? in.radius : largest;
    const Disk d = scaled_disk(in, inverse);
    smallest = d.radius < smallest ? d.radius : smallest;
    const double far = std::max(std::fabs(d.centre.x), std::fabs(d.centre.y));
    reach = far > reach ? far : reach;
    const Disk& e = seen[i];
    const double dx = d.centre.x - e.centre.x, dy = d.centre.y - e.centre.y, m = dx * dx + dy * dy;
    moved_squared = m > moved_squared ? m : moved_squared;
    same_radii &= d.radius == e.radius;
    if (d.centre.x + d.radius > furthest) furthest = d.centre.x + d.radius, start = i;  // as trace_skin_unscaled
  }
  return {valid, same_radii, largest, smallest, reach, moved_squared, furthest, start};
}

namespace {

using v4d = double __attribute__((vector_size(32)));
using v4l = long long __attribute__((vector_size(32)));

// The same pass over particles read in place (no member list), four disks at a time: each lane keeps the
// scalar pass's running values over the disks k, k + 4, ... with its comparisons and selects (so NaN
// is treated alike), and the lanes are combined in the same way; the start disk, the first of the
// furthest, is the smallest index among the lanes whose furthest is the largest. (Scalar, this pass
// costs a carried update as much as all its gaps' angles.)
__attribute__((target("avx2"))) CarriedPass pass_over_view_avx2(const DiskView& disks, const Disk* seen,
                                                                double inverse) {
  const std::size_t n = disks.size(), groups = n / 4;
  const v4d zero{0, 0, 0, 0}, largest_double{DBL_MAX, DBL_MAX, DBL_MAX, DBL_MAX}, sign{-0.0, -0.0, -0.0, -0.0};
  v4l valid{-1, -1, -1, -1}, same_radii{-1, -1, -1, -1};
  v4d largest = zero, smallest{INFINITY, INFINITY, INFINITY, INFINITY}, reach = zero, moved = zero;
  // The lanes hold disks i, i + 2, i + 1, i + 3 (the order in which two in-lane unpacks leave the
  // centres' x and y): the radii and the carried copy are permuted alike, `index` names them, and each
  // lane still sees its disks in increasing order, so its first of the furthest is the first.
  v4d furthest{-INFINITY, -INFINITY, -INFINITY, -INFINITY}, start = zero, index{0, 2, 1, 3};
  const double inflation = disks.inflation;
  for (std::size_t g = 0; g < groups; ++g) {
    const std::size_t i = 4 * g;
    const v4d c01 = _mm256_loadu_pd(&disks.centre[i].x), c23 = _mm256_loadu_pd(&disks.centre[i + 2].x);
    const v4d x = _mm256_unpacklo_pd(c01, c23), y = _mm256_unpackhi_pd(c01, c23);
    const v4d r = _mm256_permute4x64_pd(_mm256_loadu_pd(disks.radius + i), 0xd8) + inflation;
    // Finite: |a| <= DBL_MAX, which NaN fails (a lambda would not take this function's target).
    valid &= reinterpret_cast<v4l>(_mm256_andnot_pd(sign, x) <= largest_double) &
             reinterpret_cast<v4l>(_mm256_andnot_pd(sign, y) <= largest_double) &
             reinterpret_cast<v4l>(_mm256_andnot_pd(sign, r) <= largest_double) & reinterpret_cast<v4l>(r > zero);
    largest = r > largest ? r : largest;
    const v4d dx_ = x * inverse, dy_ = y * inverse, dr = r * inverse;
    smallest = dr < smallest ? dr : smallest;
    const v4d ax = _mm256_andnot_pd(sign, dx_), ay = _mm256_andnot_pd(sign, dy_);
    const v4d far = ax < ay ? ay : ax;  // std::max(a, b): b where a < b
    reach = far > reach ? far : reach;
    // The carried copy's four disks, 12 doubles x0 y0 r0 x1 | y1 r1 x2 y2 | r2 x3 y3 r3, by three loads,
    // two blends and one permute a field (a gather of twelve scalars was three shuffles a field, all
    // on the one port the centres' unpacks need too).
    const double* e = &seen[i].centre.x;
    const v4d e0 = _mm256_loadu_pd(e), e1 = _mm256_loadu_pd(e + 4), e2 = _mm256_loadu_pd(e + 8);
    // x0 y0 x2 x1 -> x0 x3 x2 x1 -> x0 x2 x1 x3
    const v4d ex = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(e0, e1, 0b0100), e2, 0b0010), 0b01111000);
    // y1 y0 r0 y2 -> y1 y0 y3 y2 -> y0 y2 y1 y3
    const v4d ey = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(e0, e1, 0b1001), e2, 0b0100), 0b10001101);
    // x0 r1 r0 x1 -> r2 r1 r0 r3 -> r0 r2 r1 r3
    const v4d er = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(e0, e1, 0b0010), e2, 0b1001), 0b11010010);
    const v4d mx = dx_ - ex, my = dy_ - ey, m = mx * mx + my * my;
    moved = m > moved ? m : moved;
    same_radii &= reinterpret_cast<v4l>(dr == er);
    const v4d reach_x = dx_ + dr;
    const v4l further = reinterpret_cast<v4l>(reach_x > furthest);
    furthest = further ? reach_x : furthest;
    start = further ? index : start;
    index += 4.0;
  }
  CarriedPass p;
  p.valid = p.same_radii = true;
  for (int q = 0; q < 4; ++q) {
    p.valid &= valid[q] != 0, p.same_radii &= same_radii[q] != 0;
    p.largest = largest[q] > p.largest ? largest[q] : p.largest;
    p.smallest = smallest[q] < p.smallest ? smallest[q] : p.smallest;
    p.reach = reach[q] > p.reach ? reach[q] : p.reach;
    p.moved_squared = moved[q] > p.moved_squared ? moved[q] : p.moved_squared;
    const std::size_t at = static_cast<std::size_t>(start[q]);
    if (furthest[q] > p.furthest || (furthest[q] == p.furthest && at < p.start)) p.furthest = furthest[q], p.start = at;
  }
  return pass_over_scalar(disks, seen, inverse, 4 * groups, p);
}

}  // namespace

CarriedPass carried_pass(const Packing& disks, const Disk* seen, double inverse) {
  return pass_over_scalar(disks, seen, inverse, 0, CarriedPass{});
}
CarriedPass carried_pass(const DiskView& disks, const Disk* seen, double inverse, bool four_wide) {
  if (four_wide && !disks.members && __builtin_cpu_supports("avx2")) return pass_over_view_avx2(disks, seen, inverse);
  return pass_over_scalar(disks, seen, inverse, 0, CarriedPass{});
}

}  // namespace detail

namespace {

using detail::CarriedPass;

template <class Disks>
CarriedPass pass_over(const Disks& disks, const Disk* seen, double inverse) {
  if constexpr (std::is_same_v<Disks, DiskView>)
    return detail::carried_pass(disks, seen, inverse, true);
  else
    return detail::carried_pass(disks, seen, inverse);
}

// A carried update's one pass over the packing (after a DEM step it is no longer in the cache, and each
// pass over it cost as much as a tenth of the update): whether every disk is valid, the largest radius,
// the scaled packing's extremes and its motion from the carried walk's packing, all at once, with
// nothing stored. The scaled copy is written for the carried cycle's disks only, the ones its evaluation
// reads (`complete_scaled_copy` writes the rest where the walk is not carried after all). False, with
// nothing decided, where the packing is not the carried one's size or another scale is due (then the
// caller takes the passes one by one); a disk that is not valid is named by the validation's own error.
template <class Disks>
bool scaled_as_carried(const Disks& disks, double skin_radius, CarriedSkin& carried_skin, Scaled& s,
                       detail::CarriedMotion& motion) {
  detail::CarriedSkinAccess::State& carried = detail::CarriedSkinAccess::of(carried_skin);
  const Packing& seen = carried.seen;
  if (disks.size() == 0 || seen.size() != disks.size() || !(carried.factor >= 0x1p-1022) ||
      !std::isfinite(skin_radius) || !(skin_radius > 0.0))
    return false;
  const double inverse = 1.0 / carried.factor;  // exact, as in scale_into
  const CarriedPass pass = pass_over(disks, seen.data(), inverse);
  const bool valid = pass.valid;
  const double largest = pass.largest;
  // The scaled radii's largest is the largest radius scaled: a power of two scales without rounding.
  Extremes extremes;
  extremes.r_min = pass.smallest, extremes.r_max = largest * inverse, extremes.reach = pass.reach;
  if (!valid) {
    Packing copy;
    detail::validate_packing(as_packing(disks, copy), skin_radius);  // throws, naming the first bad disk
  }
  if (detail::scale_factor_for(largest) != carried.factor) return false;
  Packing storage = std::move(carried.scratch);
  storage.resize(disks.size());
  for (std::size_t i : carried.topology.particle) storage[i] = scaled_disk(disks[i], inverse);
  s.factor = carried.factor;
  s.disks = std::move(storage);
  extremes.into(s);
  motion = {std::sqrt(pass.moved_squared), pass.same_radii, pass.start};
  return true;
}

template <class Disks>
void complete_scaled_copy(const Disks& disks, Scaled& s) {
  const double inverse = 1.0 / s.factor;  // s.factor >= 2^-1022 where scaled_as_carried succeeded
  for (std::size_t i = 0; i < disks.size(); ++i) s.disks[i] = scaled_disk(disks[i], inverse);
}

// Below this the overlap 2 R_s of two touching inflated disks is within 2^10 ulps of the coordinates'
// rounding, and which disks the probe touches is decided by noise.
double smallest_resolved_radius(const Scaled& s) {
  return std::max(1e-12 * s.r_min, detail::smallest_resolved_fraction * s.extent);
}
constexpr double largest_radius_ratio = 1e12;

double checked_radius(const Scaled& s, double skin_radius, const std::string& name) {
  require_positive_finite(name, skin_radius, "mm");
  const double r = skin_radius / s.factor;
  if (r > largest_radius_ratio * (1 + 1e-9) * s.r_max)  // (1 + 1e-9): the root finds reach the limit through exp(log)
    throw InputError(name + " = " + format_number(skin_radius) +
                     " mm is more than 1e12 times the largest particle radius (" + format_number(s.r_max * s.factor) +
                     " mm): the skin is the convex hull there to within 1e-12 of its "
                     "length; use R_s <= " +
                     format_number(largest_radius_ratio * s.r_max * s.factor) + " mm");
  if (r < smallest_resolved_radius(s))
    throw InputError(name + " = " + format_number(skin_radius) + " mm is below what this packing resolves (" +
                     format_number(smallest_resolved_radius(s) * s.factor) +
                     " mm: 1e-12 of the smallest radius, or 1024 ulps of the coordinates), where the gaps between "
                     "touching disks are rounding noise; the skin there is the tight wrap, R_s -> 0");
  return r;
}

[[noreturn]] void throw_result_beyond_range(double pressure, const Scaled& s) {
  throw InputError("P_v = " + format_number(pressure) + " MPa on particles of up to " +
                   format_number(s.r_max * s.factor) +
                   " mm gives prestress forces or lengths beyond the range of a double (1.8e308)");
}

}  // namespace

namespace detail {

double scale_factor_for(double largest_radius) {
  return std::ldexp(1.0,
                    2 * static_cast<int>(std::floor(std::log2(largest_radius) / 2)));  // floor: 4^k never overflows
}

double scale_factor(const Packing& disks) {
  double r_max = 0;
  for (const Disk& d : disks) r_max = d.radius > r_max ? d.radius : r_max;
  return scale_factor_for(r_max);
}

void scale_into(const Packing& disks, double factor, Packing& out) {
  // x / 4^k and x * 4^-k round the same exact quotient, so they agree bit for bit wherever 4^-k is a
  // double (factor >= 2^-1022); the multiplication is several times cheaper.
  if (factor >= 0x1p-1022) {
    const double inverse = 1.0 / factor;
    for (std::size_t i = 0; i < disks.size(); ++i) out[i] = scaled_disk(disks[i], inverse);
    return;
  }
  for (std::size_t i = 0; i < disks.size(); ++i)
    out[i] = {{disks[i].centre.x / factor, disks[i].centre.y / factor}, disks[i].radius / factor};
}

double smallest_resolved_skin_radius(const Packing& disks) {
  double r_max = 0;
  for (const Disk& d : disks) r_max = d.radius > r_max ? d.radius : r_max;
  const Scaled s = scaled(disks, r_max);
  return smallest_resolved_radius(s) * s.factor;
}

Packing scaled_packing(const Packing& disks, double factor) {
  Packing p(disks.size());
  scale_into(disks, factor, p);
  return p;
}

}  // namespace detail

SkinTopology trace_skin(const Packing& disks, double skin_radius, ConnectivityCertificate* certificate) {
  const Scaled s = scaled(disks, detail::validate_packing(disks, skin_radius));
  return detail::trace_skin_unscaled(s.disks, checked_radius(s, skin_radius, "R_s"), s.factor, certificate);
}

namespace {

// Whether no force or torque of an evaluation's prestress, in the scaled lengths or scaled back, can
// overflow. A visit's forces are below 2 (r_max + R_s) P_v (a chord of its disk, two skin tensions) and its
// torque below R_s r_max P_v; a particle's sums, over at most n visits, below n times those. Below
// DBL_MAX / 16, scaled back by a power of two, they are finite, and so nothing needs its test. (No NaN
// reaches them: a visit whose turn is NaN throws.)
bool prestress_cannot_overflow(const Scaled& s, const SkinTopology& topology, double radius,
                               const std::vector<double>& gaps, double pressure) {
  double largest = radius;
  for (double r : gaps) largest = r > largest ? r : largest;
  const double n = static_cast<double>(topology.particle.size()), up = std::max(1.0, s.factor);
  const double force = n * 2.0 * (s.r_max + largest) * pressure, torque = n * largest * s.r_max * pressure;
  return force * up < DBL_MAX / 16 && torque * up * up < DBL_MAX / 16;
}

// evaluate_skin on a packing already validated and scaled, P_v checked.
// `output`: evaluate_skin_unscaled's; the DEM asks for the prestress without the outline.
Skin evaluate_scaled(const Scaled& s, const SkinTopology& topology, double skin_radius, double pressure,
                     const std::vector<double>& gap_radius, detail::SkinOutput output = detail::SkinOutput::outline) {
  const bool outline = output == detail::SkinOutput::outline;
  std::vector<double> gaps(gap_radius.size());
  for (std::size_t k = 0; k < gaps.size(); ++k)
    gaps[k] = checked_radius(s, gap_radius[k], "R_s of gap " + std::to_string(k));
  const double radius = checked_radius(s, skin_radius, "R_s");
  Skin skin = detail::evaluate_skin_unscaled(s.disks, topology, radius, pressure, gaps, s.factor, output);
  const double f = s.factor;
  if (output == detail::SkinOutput::prestress && prestress_cannot_overflow(s, topology, radius, gaps, pressure)) {
    for (ParticlePrestress& p : skin.edge_particles) {
      p.direct = {p.direct.x * f, p.direct.y * f}, p.skin = {p.skin.x * f, p.skin.y * f},
      p.total = {p.total.x * f, p.total.y * f};
      p.torque = p.torque * f * f;
    }
    return skin;
  }
  // Every scaled value is tested, once at the end: which one overflowed does not change the message.
  bool finite = true;
  auto length = [&](double& v) { v *= f, finite &= std::isfinite(v); };
  auto point = [&](Vec2& v) { length(v.x), length(v.y); };
  for (CoveredArc& a : skin.covered) {  // (none stored without the outline)
    point(a.start_point), point(a.end_point);
    point(a.prestress.direct), point(a.prestress.skin_start), point(a.prestress.skin_end), point(a.prestress.total);
    length(a.prestress.torque), length(a.prestress.torque);  // N mm/mm: force x length
  }
  for (SkinArc& a : skin.arcs) point(a.centre), length(a.radius), length(a.tension);
  for (ParticlePrestress& p : skin.edge_particles) {
    point(p.direct), point(p.skin), point(p.total);
    length(p.torque), length(p.torque);
  }
  if (output != detail::SkinOutput::prestress) length(skin.perimeter);
  if (!finite) throw_result_beyond_range(pressure, s);
  if (!outline) return skin;
  skin.area *= f * f;
  if (!std::isfinite(skin.area))
    throw InputError("the area the skin encloses, of the order of r^2 for particles of up to " +
                     format_number(s.r_max * s.factor) + " mm, overflows a double (1.8e308 mm^2)");
  return skin;
}

}  // namespace

Skin evaluate_skin(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                   const std::vector<double>& gap_radius) {
  const double largest = detail::validate_packing(disks, skin_radius);
  require_positive_finite("P_v", pressure, "MPa");
  return evaluate_scaled(scaled(disks, largest), topology, skin_radius, pressure, gap_radius);
}

// One validation and one scaled copy for both stages (the DEM's pressure Model calls this every update).
Skin compute_skin(const Packing& disks, double skin_radius, double pressure, ConnectivityCertificate* certificate) {
  const Scaled s = scaled(disks, detail::validate_packing(disks, skin_radius));
  const SkinTopology topology =
      detail::trace_skin_unscaled(s.disks, checked_radius(s, skin_radius, "R_s"), s.factor, certificate);
  require_positive_finite("P_v", pressure, "MPa");
  return evaluate_scaled(s, topology, skin_radius, pressure, {});
}

namespace {

template <class Disks>
Skin compute_carried(const Disks& disks, double skin_radius, double pressure, CarriedSkin& carried_skin,
                     detail::SkinOutput output) {
  detail::CarriedSkinAccess::State& carried = detail::CarriedSkinAccess::of(carried_skin);
  carried.has_evaluated = false;  // (its disks leave scratch below)
  detail::CarriedMotion motion;
  Scaled s;
  const bool partial = scaled_as_carried(disks, skin_radius, carried_skin, s, motion);
  if (!partial) {  // nothing to carry
    Packing copy;
    const Packing& all = as_packing(disks, copy);
    s = scaled(all, detail::validate_packing(all, skin_radius), std::move(carried.scratch));
  }
  const double radius = checked_radius(s, skin_radius, "R_s");
  SkinTopology topology;
  if (partial && detail::carry_walk(s.disks, s.factor, radius, motion, carried, topology)) {
    ++carried.carried_since_record;
    carried.record_backoff = 0;
  } else {
    if (partial) complete_scaled_copy(disks, s);
    if (carried.last_walk_recorded && carried.carried_since_record == 0) {  // the last record was never used
      carried.record_backoff = std::min<std::size_t>(carried.record_backoff ? 2 * carried.record_backoff : 1, 32);
      carried.records_to_skip = carried.record_backoff;
    }
    carried.seen.clear();
    ++carried.fresh_walks;
    if (carried.records_to_skip > 0) {
      --carried.records_to_skip;
      carried.last_walk_recorded = false;
      topology = detail::trace_skin_unscaled(s.disks, radius, s.factor, &carried.connectivity);
    } else {
      WalkRecord record;
      topology = detail::trace_skin_unscaled(s.disks, radius, s.factor, &carried.connectivity, &record);
      ++carried.recorded_walks;
      carried.carried_since_record = 0;
      carried.last_walk_recorded = true;
      // Below half the tree's slack as well, so that a carried update needs no connectivity test.
      carried.holds_within =
          std::min(certified_displacement(record, s.r_min),
                   0.499 * detail::connectivity_slack(s.disks, carried.connectivity, std::min(radius, s.r_max)));
      if (carried.holds_within > 0) {
        carried.seen = s.disks;
        carried.factor = s.factor, carried.skin_radius = radius;
        carried.topology = topology;
      }
    }
  }
  require_positive_finite("P_v", pressure, "MPa");
  Skin skin = evaluate_scaled(s, topology, skin_radius, pressure, {}, output);
  carried.scratch = std::move(s.disks);
  carried.evaluated = std::move(topology);
  carried.evaluated_radius = radius, carried.evaluated_factor = s.factor;
  carried.has_evaluated = true;
  return skin;
}

detail::SkinOutput prestress_output(SkinLength length) {
  return length == SkinLength::on_demand ? detail::SkinOutput::prestress : detail::SkinOutput::prestress_and_length;
}

}  // namespace

Skin compute_skin(const Packing& disks, double skin_radius, double pressure, CarriedSkin& carried) {
  return compute_carried(disks, skin_radius, pressure, carried, detail::SkinOutput::outline);
}

SkinPrestress compute_skin_prestress(const Packing& disks, double skin_radius, double pressure, CarriedSkin& carried,
                                     SkinLength length) {
  Skin skin = compute_carried(disks, skin_radius, pressure, carried, prestress_output(length));
  return {std::move(skin.edge_particles), skin.perimeter};
}

SkinPrestress compute_skin_prestress(const DiskView& disks, double skin_radius, double pressure, CarriedSkin& carried,
                                     SkinLength length) {
  Skin skin = compute_carried(disks, skin_radius, pressure, carried, prestress_output(length));
  return {std::move(skin.edge_particles), skin.perimeter};
}

// The evaluation's own perimeter, on the same scaled disks, topology and R_s: the same operations, so
// the same bits (the pressure enters only the forces, which are dropped).
double skin_length_of_last(const CarriedSkin& carried_skin) {
  const detail::CarriedSkinAccess::State& carried = detail::CarriedSkinAccess::of(carried_skin);
  if (!carried.has_evaluated)
    throw std::logic_error("skin_length_of_last: no skin evaluation has finished with this CarriedSkin");
  const double perimeter =
      detail::evaluate_skin_unscaled(carried.scratch, carried.evaluated, carried.evaluated_radius, 1.0, {},
                                     carried.evaluated_factor, detail::SkinOutput::prestress_and_length)
          .perimeter *
      carried.evaluated_factor;
  if (!std::isfinite(perimeter))
    throw InputError("the skin's length, on particles scaled by " + format_number(carried.evaluated_factor) +
                     " mm, overflows a double (1.8e308 mm)");
  return perimeter;
}

Packing DiskView::packing() const {
  Packing p(count);
  for (std::size_t k = 0; k < count; ++k) p[k] = (*this)[k];
  return p;
}

double skin_length(const Packing& disks, double skin_radius) {
  return evaluate_skin(disks, trace_skin(disks, skin_radius), skin_radius, 1.0).perimeter;
}

}  // namespace vac
