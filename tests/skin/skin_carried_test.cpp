// The skin walk carried between updates (skin/walk_certificate.hpp, skin.hpp's CarriedSkin):
// its bound against a long-double evaluation, and the carried skin against a fresh trace, bit for bit,
// through packings that move by amounts from far inside the bound to far beyond it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "analytic/packing_generators.hpp"
#include "core/input_error.hpp"
#include "skin/compute.hpp"
#include "skin/unscaled.hpp"
#include "skin/walk_certificate.hpp"
#include "tests/support/random_packing.hpp"

namespace vac {
namespace {

// phi -+ beta of the triangle with the visited disk's centre at the origin, the other at v, sides a (at
// the origin) and c, in long double: beta by the half-angle formula, accurate to about 1e-19 over the
// whole range (acos would lose half the digits near 0 and pi).
long double entry_angle(long double vx, long double vy, long double a, long double c, int sign) {
  const long double d = std::sqrt(vx * vx + vy * vy);
  const long double opposite = (c - a + d) * (c + a - d), adjacent = (a + d - c) * (a + d + c);
  const long double beta = 2 * std::atan2(std::sqrt(opposite), std::sqrt(adjacent));
  return std::atan2(vy, vx) + sign * beta;
}

// Every move of both centres by at most eps / 2 turns phi - beta and phi + beta by at most the bound,
// over radius ratios 1e-2..1e2, distances from just above |a - c| to just below a + c (where the bound
// grows without limit), and eps from 1e-8 of the distance to the singularity up to a third of it. The
// moves that hit the bound hardest (perpendicular and along the line of centres, at full length) are
// among those tried, so the bound is also asked to be no more than 3 times what they reach.
TEST(SkinWalkCertificate, TheEntryAngleBoundHoldsAgainstALongDoubleEvaluation) {
  std::mt19937_64 random(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0), decade(-1.0, 1.0);
  double worst_ratio = 0;
  int bounded = 0;
  for (int k = 0; k < 20000; ++k) {
    const double a = 1.0, c = std::pow(10.0, 2.0 * decade(random));
    const double lo = std::fabs(a - c), hi = a + c;
    const double shape = unit(random) < 0.3 ? std::pow(10.0, -6.0 * unit(random)) : unit(random);
    const double d = unit(random) < 0.5 ? lo + (hi - lo) * shape : hi - (hi - lo) * shape;
    if (!(d > lo && d < hi)) continue;
    const double room = std::min({d - lo, hi - d, d});
    const double eps = room * std::pow(10.0, -8.0 + 7.5 * unit(random));
    const double bound = entry_angle_bound({d, a, c}, eps);
    ASSERT_TRUE(std::isfinite(bound)) << "d " << d << " a " << a << " c " << c << " eps " << eps;
    ++bounded;
    for (int sign : {-1, 1}) {
      const long double before = entry_angle(d, 0, a, c, sign);
      for (int move = 0; move < 8; ++move) {
        // Relative moves of length eps: along the line (either way), across it (either way), and random.
        const double angle = move < 4 ? 0.5 * std::numbers::pi * move : 2.0 * std::numbers::pi * unit(random);
        const double length = move < 4 ? eps : eps * unit(random);
        const long double vx = d + static_cast<long double>(length) * std::cos(static_cast<long double>(angle));
        const long double vy = static_cast<long double>(length) * std::sin(static_cast<long double>(angle));
        if (!(std::sqrt(vx * vx + vy * vy) > lo && std::sqrt(vx * vx + vy * vy) < hi)) continue;
        const double moved = static_cast<double>(std::fabs(entry_angle(vx, vy, a, c, sign) - before));
        EXPECT_LE(moved, bound) << "d " << d << " a " << a << " c " << c << " eps " << eps << " move " << move;
        worst_ratio = std::max(worst_ratio, moved / bound);
      }
    }
  }
  EXPECT_GT(bounded, 15000);
  EXPECT_GT(worst_ratio, 1.0 / 3.0);
  // Where the interval reaches a singularity there is no bound.
  EXPECT_EQ(entry_angle_bound({1.5, 1.0, 1.0}, 0.6), INFINITY);  // d + eps beyond a + c
  EXPECT_EQ(entry_angle_bound({0.6, 1.0, 0.5}, 0.2), INFINITY);  // d - eps below |a - c|
  EXPECT_EQ(entry_angle_bound({1.0, 1.0, 1.0}, 1.0), INFINITY);  // eps as far as the centre
}

// Each margin of a visit limits the certified displacement on its own: a record of one visit whose
// margins are all wide (1 rad, 1 length) except one, of 1e-4, certifies about 1e-4 / (2 (sum of the two
// bounds' slopes)) or, for the slack, 1e-4 / 2, and never a displacement the exact test refuses.
TEST(SkinWalkCertificate, EveryMarginLimitsTheDisplacement) {
  const WalkTriangle triangle{1.0, 1.0, 1.0};  // touching unit disks at R_s = 0: slope 1 + 1 / sqrt(3)
  auto record_with = [&](int narrow) {
    WalkRecord r;
    WalkVisitBound v;
    v.winner = v.entered_from = triangle;
    v.covered_low = narrow == 0 ? 1e-4 : 1.0;
    v.covered_high = narrow == 1 ? 1e-4 : 1.0;
    v.far_slack = narrow == 2 ? 1e-4 : 1.0;
    v.competitors_begin = 0, v.competitors_end = 1;
    r.visits.push_back(v);
    r.competitors.push_back({triangle, narrow == 3 ? 1e-4 : 1.0, narrow == 4 ? 1e-4 : 1.0});
    return r;
  };
  const double wide = certified_displacement(record_with(-1), 1.0);
  EXPECT_GT(wide, 1e-2);
  for (int narrow = 0; narrow < 5; ++narrow) {
    const WalkRecord r = record_with(narrow);
    const double delta = certified_displacement(r, 1.0);
    EXPECT_GT(delta, narrow == 2 ? 1e-5 : 1e-6) << "margin " << narrow;
    EXPECT_LT(delta, narrow == 2 ? 5e-5 : 2e-5) << "margin " << narrow;
    EXPECT_TRUE(walk_holds_within(r, delta)) << "margin " << narrow;
    EXPECT_FALSE(walk_holds_within(r, 1e-4)) << "margin " << narrow;
  }
  WalkRecord refused = record_with(-1);
  refused.certifiable = false;
  EXPECT_EQ(certified_displacement(refused, 1.0), 0.0);
}

// `with_alpha` false: the covered angles are not compared (SkinLength::on_demand leaves them 0).
void expect_same_edge_particles(const std::vector<ParticlePrestress>& got, const std::vector<ParticlePrestress>& fresh,
                                int step, bool with_alpha = true) {
  ASSERT_EQ(got.size(), fresh.size()) << "step " << step;
  for (std::size_t e = 0; e < fresh.size(); ++e) {
    const ParticlePrestress &a = got[e], &f = fresh[e];
    ASSERT_EQ(a.particle, f.particle) << "step " << step;
    ASSERT_EQ(a.total.x, f.total.x) << "particle " << f.particle << ", step " << step;
    ASSERT_EQ(a.total.y, f.total.y) << "particle " << f.particle << ", step " << step;
    ASSERT_EQ(a.torque, f.torque) << "particle " << f.particle << ", step " << step;
    ASSERT_EQ(a.direct.x, f.direct.x) << "particle " << f.particle << ", step " << step;
    ASSERT_EQ(a.skin.y, f.skin.y) << "particle " << f.particle << ", step " << step;
    ASSERT_EQ(a.alpha, with_alpha ? f.alpha : 0.0) << "particle " << f.particle << ", step " << step;
  }
}

void expect_same_skin(const Skin& carried, const Skin& fresh, int step) {
  ASSERT_EQ(carried.topology.particle, fresh.topology.particle) << "step " << step;
  expect_same_edge_particles(carried.edge_particles, fresh.edge_particles, step);
  ASSERT_EQ(carried.perimeter, fresh.perimeter) << "step " << step;
  ASSERT_EQ(carried.area, fresh.area) << "step " << step;
}

void expect_same_prestress(const SkinPrestress& applied, const Skin& fresh, int step) {
  ASSERT_EQ(applied.perimeter, fresh.perimeter) << "step " << step;
  expect_same_edge_particles(applied.edge_particles, fresh.edge_particles, step);
}

// SkinLength::on_demand: the same forces and torques without the covered angles and the length (NaN),
// and the length afterwards from what `carried` kept, the fresh skin's perimeter to the bit.
void expect_same_prestress_on_demand(const SkinPrestress& applied, const CarriedSkin& carried, const Skin& fresh,
                                     int step) {
  ASSERT_TRUE(std::isnan(applied.perimeter)) << "step " << step;
  expect_same_edge_particles(applied.edge_particles, fresh.edge_particles, step, false);
  ASSERT_EQ(skin_length_of_last(carried), fresh.perimeter) << "step " << step;
}

struct CarriedRun {
  std::size_t carried = 0, fresh = 0, topology_changes = 0;
};

// 300 updates of a packing whose every disk moves each time by a random step of up to
// r_mean 10^u, u uniform in [-7, -1]: many steps stay inside the certificate, some leave it, and the
// larger ones change the outline. Each update's carried skin, and its prestress alone, must be the fresh
// one's, or all must fail.
CarriedRun run_moving(Packing p, double skin_radius, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), side(-1.0, 1.0);
  double r_mean = 0;
  for (const Disk& d : p) r_mean += d.radius / static_cast<double>(p.size());
  CarriedSkin carried, prestress_only, on_demand;
  CarriedRun run;
  std::vector<std::size_t> last;
  for (int step = 0; step < 300; ++step) {
    bool fresh_failed = false;
    Skin fresh;
    try {
      fresh = compute_skin(p, skin_radius, 0.1);
    } catch (const InputError&) {
      fresh_failed = true;
    }
    if (fresh_failed) {
      EXPECT_THROW(compute_skin(p, skin_radius, 0.1, carried), InputError) << "step " << step;
      EXPECT_THROW(compute_skin_prestress(p, skin_radius, 0.1, prestress_only), InputError) << "step " << step;
      EXPECT_THROW(compute_skin_prestress(p, skin_radius, 0.1, on_demand, SkinLength::on_demand), InputError)
          << "step " << step;
      EXPECT_THROW(skin_length_of_last(on_demand), std::logic_error)
          << "step " << step;  // nothing kept from a failed one
    } else {
      const Skin with = compute_skin(p, skin_radius, 0.1, carried);
      expect_same_skin(with, fresh, step);
      // What the DEM applies, without the outline: the same bits.
      expect_same_prestress(compute_skin_prestress(p, skin_radius, 0.1, prestress_only), fresh, step);
      // Its length asked for at every other update only: a length measured late is still that update's.
      const SkinPrestress later = compute_skin_prestress(p, skin_radius, 0.1, on_demand, SkinLength::on_demand);
      if (step % 2 == 0) expect_same_prestress_on_demand(later, on_demand, fresh, step);
      if (!last.empty() && fresh.topology.particle != last) ++run.topology_changes;
      last = fresh.topology.particle;
    }
    const double size = r_mean * std::pow(10.0, -7.0 + 6.0 * unit(random));
    for (Disk& d : p) d.centre = d.centre + size * Vec2{side(random), side(random)};
  }
  run.carried = carried.carried_walks();
  run.fresh = carried.fresh_walks();
  return run;
}

TEST(CarriedSkin, EqualsAFreshTraceBitForBitWhileThePackingMoves) {
  struct Case {
    const char* name;
    Packing packing;
    double skin_radius;
  };
  const Case cases[] = {
      {"jittered lattice, R_s = 0.3 r", test::jittered_lattice(300, 1.0, 0.02, 0.02, 1), 0.3},
      {"jittered lattice, R_s = r", test::jittered_lattice(300, 1.0, 0.02, 0.02, 2), 1.0},
      {"jittered lattice, R_s = 1.9 r", test::jittered_lattice(300, 1.0, 0.02, 0.02, 3), 1.9},
      {"grown cluster of radii 0.5..1.5, R_s = 0.5", test::grown_cluster(300, 0.5, 1.5, 4), 0.5},
      {"grown cluster of radii 0.5..1.5, R_s = 2.5", test::grown_cluster(300, 0.5, 1.5, 5), 2.5},
      {"exact 4 x 40 beam (triple points) at R_s = r", beam_packing(4, 40, 1.0), 1.0},
  };
  std::uint64_t seed = 100;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CarriedRun run = run_moving(c.packing, c.skin_radius, ++seed);
    EXPECT_GT(run.carried, 40u);  // (57-256 of 300 here: the large steps waste records, and those back off)
    EXPECT_GT(run.fresh, 5u);
    EXPECT_GT(run.topology_changes, 3u);
  }
}

// A disk that comes within reach of an edge disk from outside closes the notch between them and changes
// the outline: the certificate's slack for disks outside the competition must end the carried walk
// before that. Disks of radius 1 at R_s = 0.5 (reach 3): a row A, B1, B2 and a disk C hanging off B1,
// moved towards A by 1e-3 a step; A and C come within reach at x = 1.658 (C leaves B1 only at 0.842).
TEST(CarriedSkin, ADiskThatComesWithinReachEndsTheCarriedWalk) {
  Packing p = {{{0, 0}, 1}, {{2.5, 0}, 1}, {{5, 0}, 1}, {{2.5, 2.5}, 1}};
  CarriedSkin carried;
  std::size_t changes = 0;
  std::vector<std::size_t> last;
  for (int step = 0; step < 1300; ++step) {
    const Skin fresh = compute_skin(p, 0.5, 0.1);
    expect_same_skin(compute_skin(p, 0.5, 0.1, carried), fresh, step);
    if (!last.empty() && fresh.topology.particle != last) ++changes;
    last = fresh.topology.particle;
    p[3].centre.x -= 1e-3;
  }
  EXPECT_EQ(changes, 1u);
  EXPECT_GT(carried.carried_walks(), 1000u);
}

// Another skin radius, another radius of any disk, or another number of disks: the walk runs afresh
// (its certificate is for the radii it saw), and gives the fresh trace's skin.
TEST(CarriedSkin, AnotherRadiusOrSkinRadiusOrPackingWalksAfresh) {
  Packing p = test::jittered_lattice(200, 1.0, 0.02, 0.02, 7);
  CarriedSkin carried;
  compute_skin(p, 1.0, 0.1, carried);
  compute_skin(p, 1.0, 0.1, carried);
  EXPECT_EQ(carried.fresh_walks(), 1u);
  EXPECT_EQ(carried.carried_walks(), 1u);
  expect_same_skin(compute_skin(p, 1.1, 0.1, carried), compute_skin(p, 1.1, 0.1), 0);
  EXPECT_EQ(carried.fresh_walks(), 2u);
  p[17].radius *= 1.0 + 1e-15;
  expect_same_skin(compute_skin(p, 1.1, 0.1, carried), compute_skin(p, 1.1, 0.1), 1);
  EXPECT_EQ(carried.fresh_walks(), 3u);
  p.pop_back();
  expect_same_skin(compute_skin(p, 1.1, 0.1, carried), compute_skin(p, 1.1, 0.1), 2);
  EXPECT_EQ(carried.fresh_walks(), 4u);
  EXPECT_EQ(carried.carried_walks(), 1u);
}

// A packing that moves further than any bound between updates (every disk by up to 0.1 r), or an exact
// lattice whose ties leave no bound: the walks that record their bounds back off (1, 2, 4 .. 32 fresh
// walks without a record after each one never carried), and every skin is still the fresh one.
TEST(CarriedSkin, RecordsBackOffWhereTheyAreNeverCarried) {
  for (const bool exact : {false, true}) {
    SCOPED_TRACE(exact ? "an exact lattice" : "a jittered lattice moving far");
    Packing p = exact ? beam_packing(4, 40, 1.0) : test::jittered_lattice(200, 1.0, 0.02, 0.02, 9);
    std::mt19937_64 random(10);
    std::uniform_real_distribution<double> side(-1.0, 1.0);
    CarriedSkin carried;
    for (int step = 0; step < 100; ++step) {
      expect_same_skin(compute_skin(p, 1.0, 0.1, carried), compute_skin(p, 1.0, 0.1), step);
      if (!exact)
        for (Disk& d : p) d.centre = d.centre + 0.1 * Vec2{side(random), side(random)};
    }
    EXPECT_EQ(carried.carried_walks(), 0u);
    EXPECT_EQ(carried.fresh_walks(), 100u);
    EXPECT_LE(carried.recorded_walks(), 7u);  // 1 + 1 + 2 + 4 + 8 + 16 + 32 > 63 walks, then every 33rd
    EXPECT_GE(carried.recorded_walks(), 4u);
  }
}

// A carried update validates as a fresh one does: a bad disk is named, and the next good packing is
// the fresh trace's skin again.
TEST(CarriedSkin, ABadDiskIsNamedAsAFreshTraceNamesIt) {
  Packing p = test::jittered_lattice(200, 1.0, 0.02, 0.02, 8);
  CarriedSkin carried;
  compute_skin(p, 1.0, 0.1, carried);
  ASSERT_EQ(detail::CarriedSkinAccess::of(carried).seen.size(),
            p.size());  // a walk to carry, so the updates below take the carried pass
  auto message = [&](const Packing& q) {
    try {
      compute_skin(q, 1.0, 0.1, carried);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Packing bad = p;
  bad[5].centre.x = NAN;
  EXPECT_NE(message(bad).find("disk 5: centre"), std::string::npos) << message(bad);
  bad = p;
  bad[7].radius = -1.0;
  EXPECT_NE(message(bad).find("disk 7 radius"), std::string::npos) << message(bad);
  EXPECT_NE(message(Packing{}).find("no disks"), std::string::npos);
  expect_same_skin(compute_skin(p, 1.0, 0.1, carried), compute_skin(p, 1.0, 0.1), 0);
}

// The three outputs of an evaluation throw alike: on a covered angle that is not positive (a visited disk
// whose centre is NaN: nothing upstream of evaluate_skin_unscaled looks at it, so the visit's own test must
// catch it, without the arctangent in the prestress alone) and on a gap wider than its skin arc, and each
// names the disk or the gap.
TEST(CarriedSkin, EveryOutputOfAnEvaluationThrowsWhereTheOthersThrow) {
  const Packing p = test::jittered_lattice(200, 1.0, 0.02, 0.02, 13);
  const SkinTopology topology = trace_skin(p, 0.8);
  const std::size_t visited = topology.particle[5];
  Packing bad = p;
  bad[visited].centre = {NAN, NAN};
  std::vector<double> narrow(topology.gap_count(), 0.8);
  narrow[3] = 1e-6;  // the gap after visit 3 is wider than 2e-6
  for (detail::SkinOutput output :
       {detail::SkinOutput::outline, detail::SkinOutput::prestress_and_length, detail::SkinOutput::prestress}) {
    const int which = static_cast<int>(output);
    EXPECT_NO_THROW(detail::evaluate_skin_unscaled(p, topology, 0.8, 0.1, {}, 1.0, output)) << which;
    try {
      detail::evaluate_skin_unscaled(bad, topology, 0.8, 0.1, {}, 1.0, output);
      ADD_FAILURE() << "output " << which << ": a NaN centre was evaluated";
    } catch (const InputError& e) {
      // (visit 4 is the first whose arc ends on a NaN gap)
      EXPECT_NE(std::string(e.what()).find("particle " + std::to_string(topology.particle[4]) +
                                           ": its covered angle is not positive"),
                std::string::npos)
          << which << ": " << e.what();
    }
    try {
      detail::evaluate_skin_unscaled(p, topology, 0.8, 0.1, narrow, 1.0, output);
      ADD_FAILURE() << "output " << which << ": a gap wider than its skin arc was evaluated";
    } catch (const InputError& e) {
      const std::string gap = std::to_string(topology.particle[3]) + "-" + std::to_string(topology.particle[4]);
      EXPECT_NE(std::string(e.what()).find("gap " + gap), std::string::npos) << which << ": " << e.what();
    }
  }
}

// The prestress alone skips the finite tests of its results where a bound proves them finite; at every
// pressure and scale it must throw where the prestress with its length (every value tested) throws, and
// equal it elsewhere. Packings of radius 1e-300, 1 and 1e300 mm at pressures from 1 to 1e308 MPa, so that
// the bound holds, fails with the results finite, and fails with them overflowing (forces of P_v times
// 1e300 mm overflow from 1e8 MPa).
TEST(CarriedSkin, ThePrestressAloneOverflowsWhereItsTestedFormDoes) {
  const Packing base = test::jittered_lattice(200, 1.0, 0.02, 0.02, 15);
  std::size_t thrown = 0, equal = 0;
  for (double scale : {1e-300, 1.0, 1e300}) {
    Packing p = base;
    for (Disk& d : p) d.centre = scale * d.centre, d.radius *= scale;
    for (double exponent : {0.0, 5.0, 7.0, 7.5, 8.0, 9.0, 100.0, 300.0, 305.0, 306.0, 307.0, 308.0}) {
      const double pressure = std::pow(10.0, exponent);
      CarriedSkin carried, tested;
      bool full_failed = false;
      SkinPrestress full;
      try {
        full = compute_skin_prestress(p, 0.8 * scale, pressure, tested, SkinLength::with_prestress);
      } catch (const InputError&) {
        full_failed = true;
      }
      if (full_failed) {
        EXPECT_THROW(compute_skin_prestress(p, 0.8 * scale, pressure, carried, SkinLength::on_demand), InputError)
            << "scale " << scale << ", P_v " << pressure;
        ++thrown;
        continue;
      }
      const SkinPrestress applied = compute_skin_prestress(p, 0.8 * scale, pressure, carried, SkinLength::on_demand);
      expect_same_edge_particles(applied.edge_particles, full.edge_particles, 0, false);
      ++equal;
    }
  }
  EXPECT_GT(thrown, 5u);  // both outcomes reached (coverage, not a tolerance)
  EXPECT_GT(equal, 15u);
}

// The DEM's particles read in place (DiskView: every other particle a member, the others NaN, which the
// view must never read; radii inflated by 0.05): each update's prestress is the fresh skin's of the same
// disks copied, bit for bit, through 300 updates of a moving packing, and a bad member is named by its
// disk number as the Packing overload names it.
TEST(CarriedSkin, TheParticlesReadInPlaceGiveTheCopiedPackingsSkin) {
  const Packing start = test::jittered_lattice(300, 1.0, 0.02, 0.02, 11);
  const std::size_t n = start.size();
  std::vector<Vec2> centre(2 * n, Vec2{NAN, NAN});
  std::vector<double> radius(2 * n, NAN);
  std::vector<std::size_t> members(n);
  for (std::size_t k = 0; k < n; ++k) {
    members[k] = 2 * k + 1;
    centre[members[k]] = start[k].centre;
    radius[members[k]] = start[k].radius - 0.05;
  }
  const DiskView view{centre.data(), radius.data(), 0.05, members.data(), n};
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0), side(-1.0, 1.0);
  CarriedSkin carried;
  for (int step = 0; step < 300; ++step) {
    const Packing copy = view.packing();
    const Skin fresh = compute_skin(copy, 0.8, 0.1);
    if (step % 2 == 0) {
      expect_same_prestress(compute_skin_prestress(view, 0.8, 0.1, carried), fresh, step);
    } else {
      const SkinPrestress applied = compute_skin_prestress(view, 0.8, 0.1, carried, SkinLength::on_demand);
      expect_same_prestress_on_demand(applied, carried, fresh, step);
    }
    const double size = std::pow(10.0, -7.0 + 5.0 * unit(random));  // up to 1e-2 r: most updates carry
    for (std::size_t i : members) centre[i] = centre[i] + size * Vec2{side(random), side(random)};
  }
  EXPECT_GT(carried.carried_walks(), 100u);  // coverage of both paths, not a tolerance
  EXPECT_GT(carried.fresh_walks(), 5u);
  radius[members[7]] = -1.0;
  try {
    compute_skin_prestress(view, 0.8, 0.1, carried);
    ADD_FAILURE() << "a negative radius was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disk 7 radius"), std::string::npos) << e.what();
  }
}

}  // namespace
// The carried update's pass over particles read in place, four at a time, against the scalar pass: every
// field equal, over packings of 0 to 13 disks and of 1003 (every tail length), with an inflation, moved
// and unmoved disks, several disks tied for the furthest reach in +x (the first must win, in whichever
// lane it lies), and NaN, infinite and non-positive values in every lane.
TEST(CarriedSkin, TheFourWidePassFindsWhatTheScalarOneFinds) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this processor has no AVX2: only the scalar pass runs here";
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (std::size_t n : {0ul, 1ul, 2ul, 3ul, 4ul, 5ul, 6ul, 7ul, 8ul, 9ul, 10ul, 11ul, 12ul, 13ul, 1003ul})
    for (int variant = 0; variant < 8; ++variant) {
      std::vector<Vec2> centre(n);
      std::vector<double> radius(n);
      for (std::size_t i = 0; i < n; ++i)
        centre[i] = {100 * unit(random) - 50, 100 * unit(random) - 50}, radius[i] = 0.5 + unit(random);
      // Ties for the furthest: three disks reaching exactly x + r = 60 (in distinct lanes where n allows).
      if (variant % 2 == 1)
        for (std::size_t i : {n / 3, n / 2 + 1, n - 1})
          if (i < n) centre[i].x = 59.5, radius[i] = 0.5;
      const double bad[] = {NAN, INFINITY, -INFINITY, 0.0, -1.0};
      if (variant >= 2 && n > 0) {
        const std::size_t at = static_cast<std::size_t>(variant) * 7 % n;
        const double v = bad[variant % 5];
        if (variant % 3 == 0)
          centre[at].x = v;
        else if (variant % 3 == 1)
          centre[at].y = v;
        else
          radius[at] = v;
      }
      const double inflation = variant % 4 == 3 ? 0.25 : 0.0;
      const DiskView view{centre.data(), radius.data(), inflation, nullptr, n};
      Packing seen(n);
      for (std::size_t i = 0; i < n; ++i) {
        const bool moved = unit(random) < 0.5;
        seen[i] = {{(centre[i].x + (moved ? 1e-3 * unit(random) : 0.0)) / 4, centre[i].y / 4},
                   (radius[i] + inflation) / 4};
        if (variant == 5 && i == n / 2) seen[i].radius *= 2;  // a changed radius
      }
      const detail::CarriedPass wide = detail::carried_pass(view, seen.data(), 0.25, true);
      const detail::CarriedPass one = detail::carried_pass(view, seen.data(), 0.25, false);
      const std::string where = "n " + std::to_string(n) + ", variant " + std::to_string(variant);
      EXPECT_EQ(wide.valid, one.valid) << where;
      EXPECT_EQ(wide.same_radii, one.same_radii) << where;
      EXPECT_EQ(wide.start, one.start) << where;
      if (!one.valid) continue;  // the rest is not read where a disk is not valid
      EXPECT_EQ(wide.largest, one.largest) << where;
      EXPECT_EQ(wide.smallest, one.smallest) << where;
      EXPECT_EQ(wide.reach, one.reach) << where;
      EXPECT_EQ(wide.moved_squared, one.moved_squared) << where;
      EXPECT_EQ(wide.furthest, one.furthest) << where;
      ++compared;
    }
  EXPECT_GT(compared, 40);
}

}  // namespace vac
