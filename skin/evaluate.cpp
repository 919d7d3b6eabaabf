// evaluate_skin: from the cyclic edge sequence and one radius per gap to covered arcs, skin arcs,
// prestress forces, skin length and enclosed area.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "analytic/compensated.hpp"
#include "analytic/edge_particle.hpp"
#include "analytic/fast_atan.hpp"
#include "analytic/prestress_kernels.hpp"
#include "core/input_error.hpp"
#include "skin/gap_turns.hpp"
#include "skin/skin.hpp"
#include "skin/unscaled.hpp"

namespace vac {
namespace {

using detail::two_pi;

// The segment area of an arc, r^2 (w - sin w)/2,
// by its series where w is small: w - sin w = w^3/6 (1 - w^2/20 (1 - w^2/42 (1 - w^2/72))).
double segment_area(double r, double w) {
  double w_minus_sin;
  if (w < 1e-2) {
    const double w2 = w * w;
    w_minus_sin = w * w2 / 6.0 * (1.0 - w2 / 20.0 * (1.0 - w2 / 42.0 * (1.0 - w2 / 72.0)));
  } else {
    w_minus_sin = w - std::sin(w);
  }
  return 0.5 * r * r * w_minus_sin;
}

// Both ends of every gap: beta on the "from" side and on the "to" side, as angles (their complements
// give the skin arcs' lengths; not formed for the prestress alone) and as turns, which rotate the gap's
// direction to the arcs' ends.
struct GapEnds {
  detail::GapTurns ends;  // the unit direction from -> to, and the turns (cos beta, sin beta)
  AngleAndComplement beta_from, beta_to;
};

// Buffers an evaluation fills and drops, kept per thread: a DEM evaluates every step, and the covered
// arcs of a 1e4-disk beam alone were above malloc's mmap threshold, a fresh mapping and its page faults
// every update.
struct EvaluationScratch {
  std::vector<GapEnds> gaps;
  std::vector<double> x, y, r, rs;  // the cycle's disks by visit for the four-wide gaps (the first again at the end)
  std::vector<Vec2> end_direction;
  // Each visit's place among the edge particles (sorted by particle), and the particle of each place,
  // for the cycle `slotted_cycle` (a DEM's next update has the same).
  std::vector<std::size_t> slot, slot_particle, slotted_cycle;
};
thread_local EvaluationScratch evaluation_scratch;

// Gap k's ends (from visit k to k + 1), one at a time; `angles`: the betas too, which the length needs.
void gap_ends(const Packing& disks, const SkinTopology& topology, std::size_t k, double rs, double unit, bool angles,
              GapEnds& g) {
  const std::size_t n = topology.particle.size();
  const Disk& a = disks[topology.particle[k]];
  const std::size_t next = k + 1 == n ? 0 : k + 1;  // (an integer division cost as much as a tenth of a gap)
  const Disk& b = disks[topology.particle[next]];
  const Vec2 v = b.centre - a.centre;
  const double d = norm(v);
  g.ends.along = {v.x / d, v.y / d};
  try {
    if (angles) {
      const GapContactAngles both = skin_contact_angles(a.radius, b.radius, d, rs, "", unit);
      g.beta_from = both.at_i, g.beta_to = both.at_j;
      g.ends.turn_from = both.turn_at_i, g.ends.turn_to = both.turn_at_j;
    } else {
      const GapContactTurns both = skin_contact_turns(a.radius, b.radius, d, rs, "", unit);
      g.ends.turn_from = both.turn_at_i, g.ends.turn_to = both.turn_at_j;
    }
  } catch (const InputError&) {
    // The gap's name is built for the message only, not for every gap of every evaluation.
    const std::string pair = std::to_string(topology.particle[k]) + "-" + std::to_string(topology.particle[next]);
    skin_contact_turns(a.radius, b.radius, d, rs, pair.c_str(), unit);
    throw;
  }
}

// The prestress alone: gaps 0 .. n - (n mod 4) four at a time (the same bits), a group that one lane
// cannot take (detail::four_gap_turns) one gap at a time; returns how many gaps are done. The cycle's
// disks are laid out by visit, the first again after the last, so that gap k reads entries k and k + 1.
template <class RadiusOfGap>
std::size_t four_wide_gap_ends(const Packing& disks, const SkinTopology& topology, const RadiusOfGap& radius_of_gap,
                               double unit, EvaluationScratch& scratch) {
  const std::size_t n = topology.particle.size(), groups = n / 4;
  scratch.x.resize(n + 1), scratch.y.resize(n + 1), scratch.r.resize(n + 1), scratch.rs.resize(n);
  for (std::size_t k = 0; k <= n; ++k) {
    const Disk& d = disks[topology.particle[k == n ? 0 : k]];
    scratch.x[k] = d.centre.x, scratch.y[k] = d.centre.y, scratch.r[k] = d.radius;
  }
  for (std::size_t k = 0; k < n; ++k) scratch.rs[k] = radius_of_gap(k);
  detail::GapTurns four[4];
  for (std::size_t k = 0; k < 4 * groups; k += 4) {
    if (detail::four_gap_turns(&scratch.x[k], &scratch.y[k], &scratch.r[k], &scratch.rs[k], four)) {
      for (std::size_t q = 0; q < 4; ++q) scratch.gaps[k + q].ends = four[q];
    } else {
      for (std::size_t q = k; q < k + 4; ++q) gap_ends(disks, topology, q, scratch.rs[q], unit, false, scratch.gaps[q]);
    }
  }
  return 4 * groups;
}

// Visit k's covered arc, from the direction to the previous disk turned counter-clockwise by beta_to
// to the direction to the next one turned clockwise by beta_from: its ends' unit directions.
struct ArcEnds {
  Vec2 start, end;
};
inline ArcEnds arc_ends(const GapEnds& before, const GapEnds& after) {
  const Vec2 back = -before.ends.along, c = before.ends.turn_to, e_turn = after.ends.turn_from,
             ahead = after.ends.along;
  return {{back.x * c.x - back.y * c.y, back.x * c.y + back.y * c.x},
          {ahead.x * e_turn.x + ahead.y * e_turn.y, ahead.y * e_turn.x - ahead.x * e_turn.y}};
}

[[noreturn, gnu::cold]] void throw_arc_not_positive(std::size_t particle) {
  throw InputError("particle " + std::to_string(particle) +
                   ": its covered angle is not positive at these skin radii "
                   "(the skin does not reach it)");
}

// A visit's arc added to its particle's sums.
inline void add_arc(ParticlePrestress& sums, double alpha, const ArcPrestress& prestress) {
  sums.alpha += alpha;
  sums.direct += prestress.direct;
  sums.skin += prestress.skin_start + prestress.skin_end;
  sums.total += prestress.total;
  sums.torque += prestress.torque;
}

// The visits of the prestress alone: the general loop's operations without its covered angle and its
// outline (a loop of its own, so that none of the outline's values is kept for it).
template <class RadiusOfGap>
void prestress_visits(const Packing& disks, const SkinTopology& topology, const std::vector<GapEnds>& gaps,
                      const RadiusOfGap& radius_of_gap, double pressure, const std::vector<std::size_t>& slot,
                      Skin& skin) {
  const std::size_t n = topology.particle.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = topology.particle[k], previous = k == 0 ? n - 1 : k - 1;
    const ArcEnds arc = arc_ends(gaps[previous], gaps[k]);
    if (!turn_angle_is_positive(cross(arc.start, arc.end), dot(arc.start, arc.end))) throw_arc_not_positive(i);
    add_arc(skin.edge_particles[slot[k]], 0.0,
            covered_arc_prestress(disks[i].radius, arc.start, arc.end, radius_of_gap(previous), radius_of_gap(k),
                                  pressure));
  }
}

}  // namespace

namespace detail {

Skin evaluate_skin_unscaled(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                            const std::vector<double>& gap_radius, double unit, SkinOutput output) {
  const bool outline = output == SkinOutput::outline, length = output != SkinOutput::prestress;
  require_positive_finite("P_v", pressure, "MPa");
  require_positive_finite("R_s", skin_radius, "mm");
  const std::size_t n = topology.particle.size();
  if (n == 0) throw InputError("the skin topology has no visits");
  if (!gap_radius.empty() && gap_radius.size() != topology.gap_count())
    throw InputError("per-gap skin radii: " + std::to_string(gap_radius.size()) + " given, the skin has " +
                     std::to_string(topology.gap_count()) + " gaps");
  for (std::size_t k = 0; k < gap_radius.size(); ++k)
    require_positive_finite("R_s of gap " + std::to_string(k), gap_radius[k], "mm");
  auto radius_of_gap = [&](std::size_t k) { return gap_radius.empty() ? skin_radius : gap_radius[k]; };

  Skin skin;
  if (outline) skin.topology = topology;  // (the prestress alone returns no topology)
  skin.pressure = pressure;
  // Reference point for the area, near the packing, so Green's sums do not grow with |x|.
  const Vec2 origin = disks[topology.particle[0]].centre;

  if (n == 1) {  // one disk: fully covered, the pressure cancels around it
    const Disk& d = disks[topology.particle[0]];
    CoveredArc arc;
    arc.particle = topology.particle[0];
    arc.alpha = two_pi;
    arc.start_point = arc.end_point = d.centre + Vec2{d.radius, 0};
    skin.covered.push_back(arc);
    skin.edge_particles.push_back({arc.particle, two_pi, {}, {}, {}, 0});
    skin.perimeter = two_pi * d.radius;
    skin.area = std::numbers::pi * d.radius * d.radius;
    return skin;
  }

  EvaluationScratch& scratch = evaluation_scratch;
  std::vector<GapEnds>& gaps = scratch.gaps;
  gaps.resize(n);
  const std::size_t four_wide = !length && detail::four_gap_turns_available()
                                    ? four_wide_gap_ends(disks, topology, radius_of_gap, unit, scratch)
                                    : 0;
  for (std::size_t k = four_wide; k < n; ++k) gap_ends(disks, topology, k, radius_of_gap(k), unit, length, gaps[k]);

  double perimeter = 0, area = 0;
  if (outline) skin.covered.resize(n);
  // Per particle, its arcs' forces summed in the skin's order: each visit adds to its particle's place
  // as it comes, so a particle visited twice sums them in the order of its visits.
  if (scratch.slotted_cycle != topology.particle) {
    std::vector<std::pair<std::size_t, std::size_t>> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = {topology.particle[k], k};
    std::sort(order.begin(), order.end());
    scratch.slot.resize(n);
    scratch.slot_particle.clear();
    for (const auto& [particle, k] : order) {
      if (scratch.slot_particle.empty() || scratch.slot_particle.back() != particle)
        scratch.slot_particle.push_back(particle);
      scratch.slot[k] = scratch.slot_particle.size() - 1;
    }
    scratch.slotted_cycle = topology.particle;
  }
  skin.edge_particles.resize(scratch.slot_particle.size());
  for (std::size_t e = 0; e < scratch.slot_particle.size(); ++e)
    skin.edge_particles[e].particle = scratch.slot_particle[e];
  if (!length) {
    prestress_visits(disks, topology, gaps, radius_of_gap, pressure, scratch.slot, skin);
    skin.perimeter = NAN;
    return skin;
  }
  std::vector<Vec2>& end_direction =
      scratch.end_direction;  // of each covered arc's end, where its skin arc's probe centre lies too
  end_direction.resize(outline ? n : 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = topology.particle[k];
    const Disk& d = disks[i];
    const std::size_t previous = k == 0 ? n - 1 : k - 1;
    // Gap `previous` comes into visit k (visit k is its "to" side), gap k goes out of it.
    const auto [start, end] = arc_ends(gaps[previous], gaps[k]);
    const double alpha = fast_turn_angle(cross(start, end), dot(start, end));
    if (!(alpha > 0)) throw_arc_not_positive(i);
    const ArcPrestress prestress =
        covered_arc_prestress(d.radius, start, end, radius_of_gap(previous), radius_of_gap(k), pressure);
    add_arc(skin.edge_particles[scratch.slot[k]], alpha, prestress);
    perimeter += d.radius * alpha;
    if (!outline) continue;
    CoveredArc& arc = skin.covered[k];
    arc.particle = i;
    arc.alpha = alpha;
    arc.prestress = prestress;
    arc.theta_start = std::atan2(start.y, start.x);
    arc.start_point = d.centre + d.radius * start;
    end_direction[k] = end;
    arc.end_point = d.centre + d.radius * end;
    // Green's theorem, arc by arc: the chord's triangle with the origin, plus the circular segment
    // between chord and arc (outward bulge of the particle: added).
    area += 0.5 * cross(arc.start_point - origin, arc.end_point - origin) + segment_area(d.radius, alpha);
  }
  // Without the outline, the skin arcs' lengths only (the same products, added in the same order).
  if (output == SkinOutput::prestress_and_length)
    for (std::size_t k = 0; k < n; ++k)
      perimeter += radius_of_gap(k) * (gaps[k].beta_from.complement + gaps[k].beta_to.complement);
  if (outline) skin.arcs.resize(n);
  for (std::size_t k = 0; k < n && outline; ++k) {
    const GapEnds& g = gaps[k];
    SkinArc& s = skin.arcs[k];
    s.from = topology.particle[k];
    s.to = topology.particle[(k + 1) % n];
    s.radius = radius_of_gap(k);
    // The angle at the probe centre: pi - beta_from - beta_to = (pi/2 - beta_from) + (pi/2 - beta_to),
    // small and accurate under a huge R_s.
    s.angle = g.beta_from.complement + g.beta_to.complement;
    const Disk& a = disks[s.from];
    s.centre = a.centre + (a.radius + s.radius) * end_direction[k];
    s.tension = skin_force(s.radius, pressure);
    perimeter += s.radius * s.angle;
    const Vec2 p = skin.covered[k].end_point, q = skin.covered[(k + 1) % n].start_point;
    // The skin arc bulges into the packing: its segment is taken off.
    area += 0.5 * cross(p - origin, q - origin) - segment_area(s.radius, s.angle);
  }
  skin.perimeter = perimeter;
  skin.area = area;

  return skin;
}

}  // namespace detail

}  // namespace vac
