// The skin of any packing against the closed forms, its conservation laws, an independent polygonal
// measure of length and area, the root finds, and the extremes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include "analytic/edge_particle.hpp"
#include "analytic/packing_generators.hpp"
#include "core/input_error.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"
#include "skin/walk_screen.hpp"
#include "tests/support/random_packing.hpp"

namespace vac {
namespace {

constexpr double pi = std::numbers::pi;

Packing hexagon(double r) {
  Packing p{{{0, 0}, r}};
  for (int k = 0; k < 6; ++k) p.push_back({2 * r * unit_at_angle(k * pi / 3), r});
  return p;
}

TEST(Skin, TriangleMatchesTheClosedFormOfTable1) {
  for (double rs : {5.0, 50.0, 250.0}) {
    const Skin skin = compute_skin(triangle_packing(50), rs, 0.1);
    const RegularEdgeForces closed = evaluate_regular_edge_particle(50, pi / 3, rs, 0.1);
    ASSERT_EQ(skin.edge_particles.size(), 3u);
    for (const ParticlePrestress& p : skin.edge_particles) {
      EXPECT_NEAR(p.alpha, closed.forces.angles.alpha, 1e-12);
      EXPECT_NEAR(norm(p.total), closed.forces.F_v, 1e-12 * closed.forces.F_v);
      EXPECT_NEAR(norm(p.direct), closed.forces.F_dir, 1e-12 * closed.forces.F_v);
      EXPECT_NEAR(p.torque, 0.0, 1e-12 * closed.forces.F_v * 50);
    }
  }
}

TEST(Skin, SevenDiskHexagonMatchesTheGeneralClosedForm) {
  const double r = 50, rs = 20, P = 0.1;
  const Skin skin = compute_skin(hexagon(r), rs, P);
  ASSERT_EQ(skin.edge_particles.size(), 6u);  // the centre disk is not reached
  // An outer particle: ring neighbours at 2r, 120 degrees apart, so d_jk = 2 r sqrt(3).
  const EdgeParticleForces closed = evaluate_edge_particle({r, r, r, 2 * r, 2 * r, 2 * r * std::sqrt(3.0), rs, rs}, P);
  for (const ParticlePrestress& p : skin.edge_particles) {
    EXPECT_NE(p.particle, 0u);
    EXPECT_NEAR(p.alpha, closed.angles.alpha, 1e-12);
    EXPECT_NEAR(norm(p.total), closed.F_v, 1e-12 * closed.F_v);
    // Inward, along the line to the centre disk.
    const Vec2 to_centre = -1.0 / (2 * r) * (hexagon(r)[p.particle].centre);
    EXPECT_NEAR(dot(p.total, to_centre), closed.F_v, 1e-12 * closed.F_v);
  }
}

// Length and area of the skin by polygons: every covered arc and skin arc cut into `segments` chords.
// Independent of evaluate_skin's closed-form sums; converges as O(1/segments^2).
std::pair<double, double> polygon_length_and_area(const Packing& disks, const Skin& skin, int segments) {
  std::vector<Vec2> points;
  const std::size_t n = skin.covered.size();
  for (std::size_t k = 0; k < n; ++k) {
    const CoveredArc& a = skin.covered[k];
    const Disk& d = disks[a.particle];
    for (int s = 0; s < segments; ++s)
      points.push_back(d.centre + d.radius * unit_at_angle(a.theta_start + a.alpha * s / segments));
    if (n == 1) break;
    const SkinArc& g = skin.arcs[k];
    // The skin arc runs clockwise around its centre, from the end of this covered arc to the next start.
    const Vec2 p = a.end_point - g.centre;
    const double t0 = std::atan2(p.y, p.x);
    for (int s = 0; s < segments; ++s)
      points.push_back(g.centre + g.radius * unit_at_angle(t0 - g.angle * s / segments));
  }
  double length = 0, area = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 a = points[k] - points[0], b = points[(k + 1) % points.size()] - points[0];
    length += norm(points[(k + 1) % points.size()] - points[k]);
    area += 0.5 * cross(a, b);
  }
  return {length, area};
}

void expect_closed_skin_balances(const Packing& disks, const Skin& skin, const std::string& what) {
  Vec2 sum;
  double moment = 0, magnitude = 0;
  for (const ParticlePrestress& p : skin.edge_particles) {
    sum += p.total;
    moment += cross(disks[p.particle].centre - disks[0].centre, p.total) + p.torque;
    magnitude += norm(p.total);
  }
  double lever = 0;
  for (const Disk& d : disks) lever = std::max(lever, norm(d.centre - disks[0].centre) + d.radius);
  EXPECT_LE(norm(sum), 1e-10 * magnitude) << what;
  EXPECT_LE(std::fabs(moment), 1e-10 * magnitude * lever) << what;
}

TEST(Skin, RandomPolydispersePackingsAreInEquilibriumAndMeasureRight) {
  int with_several_arcs = 0, with_unreached_particles = 0;
  for (std::size_t n : {10u, 100u, 1000u, 10000u}) {
    const Packing disks = test::grown_cluster(n, 1.0, 5.0, 17 + n);
    for (double rs : {0.05, 1.0, 10.0, 1000.0}) {
      const Skin skin = compute_skin(disks, rs, 0.1);
      const std::string what = "N = " + std::to_string(n) + ", R_s = " + std::to_string(rs);
      expect_closed_skin_balances(disks, skin, what);
      std::set<std::size_t> seen;
      for (const CoveredArc& a : skin.covered) with_several_arcs += !seen.insert(a.particle).second;
      // Each edge particle's sums are its covered arcs' in the skin's order, to the bit, and the edge
      // particles are sorted by index.
      std::map<std::size_t, ParticlePrestress> by_arcs;
      for (const CoveredArc& a : skin.covered) {
        ParticlePrestress& q = by_arcs[a.particle];
        q.alpha += a.alpha, q.total += a.prestress.total, q.torque += a.prestress.torque;
      }
      ASSERT_EQ(by_arcs.size(), skin.edge_particles.size()) << what;
      auto arcs = by_arcs.begin();
      for (const ParticlePrestress& p : skin.edge_particles) {
        ASSERT_EQ(p.particle, arcs->first) << what;
        ASSERT_EQ(p.alpha, arcs->second.alpha) << what << ", particle " << p.particle;
        ASSERT_EQ(p.total.x, arcs->second.total.x) << what << ", particle " << p.particle;
        ASSERT_EQ(p.total.y, arcs->second.total.y) << what << ", particle " << p.particle;
        ASSERT_EQ(p.torque, arcs->second.torque) << what << ", particle " << p.particle;
        ++arcs;
      }
      with_unreached_particles += skin.edge_particles.size() < disks.size();
      if (n > 1000) continue;  // the polygon check is O(N segments)
      // Independent polygons converge as 1/m^2: the error at 4096 chords per arc is below 1e-5 of the
      // value and at least 30x smaller than at 256 chords (ideal: 256x).
      const auto coarse = polygon_length_and_area(disks, skin, 256);
      const auto fine = polygon_length_and_area(disks, skin, 4096);
      EXPECT_LT(std::fabs(fine.first - skin.perimeter), 1e-5 * skin.perimeter) << what;
      EXPECT_LT(std::fabs(fine.second - skin.area), 1e-5 * skin.area) << what;
      EXPECT_LT(std::fabs(fine.first - skin.perimeter) * 30, std::fabs(coarse.first - skin.perimeter) + 1e-12) << what;
      EXPECT_LT(std::fabs(fine.second - skin.area) * 30, std::fabs(coarse.second - skin.area) + 1e-12) << what;
    }
  }
  EXPECT_GT(with_several_arcs, 0) << "no concave outline with a particle covered twice was exercised";
  EXPECT_GT(with_unreached_particles, 0);
}

TEST(Skin, OneAndTwoDisks) {
  const Skin one = compute_skin({{{3, 4}, 2}}, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(one.perimeter, 4 * pi);
  EXPECT_DOUBLE_EQ(one.area, 4 * pi);
  EXPECT_EQ(norm(one.edge_particles[0].total), 0.0);
  const Packing two{{{0, 0}, 1}, {{3, 0}, 2}};
  const Skin skin = compute_skin(two, 0.5, 0.1);
  ASSERT_EQ(skin.covered.size(), 2u);
  expect_closed_skin_balances(two, skin, "two disks");
  const auto poly = polygon_length_and_area(two, skin, 8192);
  EXPECT_NEAR(poly.first, skin.perimeter, 1e-6 * skin.perimeter);
  EXPECT_NEAR(poly.second, skin.area, 1e-6 * skin.area);
  // Each is pulled towards the other, along the line of centres.
  EXPECT_GT(skin.edge_particles[0].total.x, 0);
  EXPECT_LT(skin.edge_particles[1].total.x, 0);
  EXPECT_NEAR(skin.edge_particles[0].total.y, 0, 1e-15);
}

TEST(Skin, PerGapRadiiBalanceAndGiveTorque) {
  const Packing disks = test::grown_cluster(50, 1.0, 5.0, 3);
  const SkinTopology topology = trace_skin(disks, 2.0);
  std::vector<double> radii(topology.gap_count());
  // Only larger than the uniform 2 mm, so every gap the probe closed stays closed.
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 2.0 + 0.25 * (1 + std::sin(static_cast<double>(k)));
  const Skin skin = evaluate_skin(disks, topology, 2.0, 0.1, radii);
  expect_closed_skin_balances(disks, skin, "per-gap radii");
  double torque = 0;
  for (const auto& p : skin.edge_particles) torque += std::fabs(p.torque);
  EXPECT_GT(torque, 0.0);
}

TEST(Skin, LengthFallsWithSkinRadiusAndTheRootFindsConverge) {
  const Packing disks = test::grown_cluster(200, 1.0, 5.0, 11);
  double previous = INFINITY;
  for (double rs = 1e-3; rs < 1e4; rs *= 1.5) {
    const double L = skin_length(disks, rs);
    EXPECT_LT(L, previous) << rs;
    previous = L;
  }
  for (double rs0 : {0.3, 4.0, 70.0}) {
    const SkinRadiusSolution s = skin_radius_for_length(disks, skin_length(disks, rs0));
    EXPECT_NEAR(s.skin_radius, rs0, 1e-12 * rs0) << rs0;
    // Elastic: choose L0 so that EA (L - L0)/L0 = rs0 P_v holds at rs0. EA is set for a strain near 1 %:
    // the check forms L - L0 itself, which a strain of 1e-5 would leave with only 11 digits.
    const double P = 0.1, EA = 100 * rs0 * P, L = skin_length(disks, rs0);
    const double L0 = EA * L / (EA + rs0 * P);
    const SkinRadiusSolution e = skin_radius_for_elastic_skin(disks, EA, L0, P);
    EXPECT_NEAR(e.skin_radius, rs0, 1e-12 * rs0) << rs0;
    EXPECT_NEAR(EA * (e.length - L0) / L0, e.skin_radius * P, 1e-12 * e.skin_radius * P);
  }
  const SkinLengthRange range = skin_length_range(disks);
  EXPECT_THROW(skin_radius_for_length(disks, 0.99 * range.hull_length), InputError);
  EXPECT_THROW(skin_radius_for_length(disks, 1.01 * range.tight_wrap_length), InputError);
  EXPECT_THROW(skin_radius_for_elastic_skin(disks, 100, 1.01 * range.tight_wrap_length, 0.1), InputError);
}

std::set<std::size_t> hull_of_centres(const Packing& disks) {  // Andrew's monotone chain, strict turns
  std::vector<std::size_t> idx(disks.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) {
    return disks[a].centre.x < disks[b].centre.x ||
           (disks[a].centre.x == disks[b].centre.x && disks[a].centre.y < disks[b].centre.y);
  });
  std::vector<std::size_t> h;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = h.size();
    for (std::size_t i : idx) {
      while (h.size() >= base + 2 && cross(disks[h[h.size() - 1]].centre - disks[h[h.size() - 2]].centre,
                                           disks[i].centre - disks[h[h.size() - 2]].centre) <= 0)
        h.pop_back();
      h.push_back(i);
    }
    h.pop_back();
    std::reverse(idx.begin(), idx.end());
  }
  return {h.begin(), h.end()};
}

TEST(Skin, ExtremeRatiosAreFiniteAndContinuousAndTendToTheHull) {
  const Packing disks = test::grown_cluster(300, 1.0, 1.0, 5);  // equal radii: the hull is that of the centres
  for (double ratio = 1e-9; ratio <= 1e9; ratio *= 10) {
    const Skin a = compute_skin(disks, ratio, 0.1);
    const Skin b = compute_skin(disks, ratio * (1 + 1e-7), 0.1);
    EXPECT_TRUE(std::isfinite(a.perimeter) && std::isfinite(a.area)) << ratio;
    EXPECT_NEAR(a.perimeter, b.perimeter, 1e-6 * a.perimeter) << ratio;
    EXPECT_NEAR(a.area, b.area, 1e-6 * a.area) << ratio;
    for (const auto& p : a.edge_particles) EXPECT_TRUE(std::isfinite(p.total.x) && std::isfinite(p.torque)) << ratio;
    expect_closed_skin_balances(disks, a, "ratio " + std::to_string(ratio));
  }
  std::set<std::size_t> edges;
  for (const auto& p : compute_skin(disks, 1e9, 0.1).edge_particles) edges.insert(p.particle);
  EXPECT_EQ(edges, hull_of_centres(disks));
}

TEST(Skin, BadPackingsAreRefusedWithTheCause) {
  auto message = [](const Packing& p, double rs) -> std::string {
    try {
      compute_skin(p, rs, 0.1);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const Packing apart{{{0, 0}, 1}, {{2, 0}, 1}, {{10, 0}, 1}};
  EXPECT_EQ(message(apart, 0.5),
            "the inflated disks are not one connected cluster at R_s = 0.5 mm, so one skin cannot close the packing: "
            "the gap between disks 1 and 2 is 6 mm > 2 R_s = 1 mm (R_s >= 3 mm would close it)");
  EXPECT_NE(message({{{0, 0}, 1}, {{0, 0}, 2}}, 1).find("disks 0 and 1 have the same centre"), std::string::npos);
  EXPECT_NE(message({{{0, 0}, -1}}, 1).find("disk 0 radius = -1 mm"), std::string::npos);
  EXPECT_NE(message({{{NAN, 0}, 1}}, 1).find("disk 0: centre (nan, 0)"), std::string::npos);
  EXPECT_NE(message(apart, -2).find("R_s = -2 mm"), std::string::npos);
  EXPECT_NE(message({}, 1).find("no disks"), std::string::npos);
}

}  // namespace
}  // namespace vac

namespace vac {
namespace {

// Exact lattices at R_s = R_p put three disks on one probe (the notch at each end of a hex-packed beam):
// the walk decides such ties geometrically, not by rounding, so the same skin comes out of the lattice
// scaled and rotated by any amount: the same edge particles, and a length that scales with the lattice.
TEST(Skin, ExactLatticesAtTheirOwnRadiusGiveOneSkinAtAnyScaleAndRotation) {
  struct Case {
    const char* name;
    Packing lattice;
  };
  const Case cases[] = {{"beam 4 x 5", beam_packing(4, 5, 1.0)},
                        {"beam 10 x 20", beam_packing(10, 20, 1.0)},
                        {"hexagon of 37", hexagon_packing(3, 1.0)},
                        {"triangle", triangle_packing(1.0)}};
  for (const Case& c : cases) {
    const Skin reference = compute_skin(c.lattice, 1.0, 0.1);
    std::set<std::size_t> reference_edges;
    for (const ParticlePrestress& e : reference.edge_particles) reference_edges.insert(e.particle);
    for (double scale : {1e-6, 0.7, 1.25, 5.0, 50.0, 1e6})
      for (double rotation : {0.0, 0.1, 1.0, std::numbers::pi / 3, 2.0, -2.7}) {
        const Vec2 axis_x = unit_at_angle(rotation), axis_y = unit_at_angle(rotation + std::numbers::pi / 2);
        Packing p;
        for (const Disk& d : c.lattice)
          p.push_back({scale * (d.centre.x * axis_x + d.centre.y * axis_y), scale * d.radius});
        Skin s;
        ASSERT_NO_THROW(s = compute_skin(p, scale, 0.1)) << c.name << " scale " << scale << " rotation " << rotation;
        std::set<std::size_t> edges;
        for (const ParticlePrestress& e : s.edge_particles)
          if (e.alpha > 1e-9) edges.insert(e.particle);
        std::set<std::size_t> reference_with_arcs;
        for (const ParticlePrestress& e : reference.edge_particles)
          if (e.alpha > 1e-9) reference_with_arcs.insert(e.particle);
        EXPECT_EQ(edges, reference_with_arcs) << c.name << " scale " << scale << " rotation " << rotation;
        // Lengths scale with the lattice; the tolerance is the rounding of the rotated coordinates.
        EXPECT_NEAR(s.perimeter, scale * reference.perimeter, 1e-12 * scale * reference.perimeter) << c.name;
      }
  }
}

}  // namespace
}  // namespace vac

namespace vac {
namespace {

// Clusters of disks far apart (gaps much wider than the disks): their connectivity at a large R_s is
// found by cells of side R_s / sqrt 2 instead of the pair search, and must be exactly the pair search's.
// Checked by the smallest gap between clusters, which the error names, against a brute-force search.
TEST(Skin, ConnectivityAtALargeSkinRadiusIsThePairSearchs) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Packing p;
    const int clusters = 2 + trial % 4;
    for (int c = 0; c < clusters; ++c) {
      const Vec2 at{400.0 * c * (0.7 + 0.6 * unit(rng)), 300.0 * unit(rng)};
      for (int k = 0; k < 60; ++k) p.push_back({at + Vec2{60 * unit(rng), 60 * unit(rng)}, 0.5 + 1.5 * unit(rng)});
    }
    // Brute force: components of d <= r_i + r_j + 2 s, growing s until one remains; the last merge's
    // gap / 2 is the R_s that closes the packing.
    double closing = 0;
    {
      std::vector<std::tuple<double, std::size_t, std::size_t>> gaps;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
          gaps.emplace_back(norm(p[j].centre - p[i].centre) - p[i].radius - p[j].radius, i, j);
      std::sort(gaps.begin(), gaps.end());
      std::vector<std::size_t> parent(p.size());
      std::iota(parent.begin(), parent.end(), 0);
      std::function<std::size_t(std::size_t)> find = [&](std::size_t i) {
        return parent[i] == i ? i : parent[i] = find(parent[i]);
      };
      std::size_t components = p.size();
      for (const auto& [gap, i, j] : gaps) {
        if (find(i) == find(j)) continue;
        parent[find(i)] = find(j);
        if (--components == 1) {
          closing = gap / 2;
          break;
        }
      }
    }
    ASSERT_GT(closing, 4.0) << "the clusters must be apart at the small inflation, so the large one is used";
    EXPECT_NO_THROW(trace_skin(p, closing * (1 + 1e-9))) << "trial " << trial;
    try {
      trace_skin(p, closing * (1 - 1e-6));
      ADD_FAILURE() << "trial " << trial << ": connected below the closing radius " << closing;
    } catch (const InputError& e) {
      // The error names the narrowest gap out of the start's cluster, which need not be the last merge;
      // it must close no more than the closing radius.
      EXPECT_NE(std::string(e.what()).find("not one connected cluster"), std::string::npos) << e.what();
    }
  }
}

// A sparse square lattice (spacing 5 r, so disconnected at an inflation of r) at R_s = 1e3 r: the
// candidate filter runs at the packing's own closing inflation, not at r (where every disk touches the
// exterior). A probe of R_s rolls along each side touching every disk (its arcs over 5 mm sag by 3 um), so
// the skin is exactly the 76 perimeter disks of the 20 x 20 square, each once.
TEST(Skin, ASparseLatticeAtAHugeRadiusKeepsEveryPerimeterDisk) {
  Packing p;
  for (int k = 0; k < 400; ++k) p.push_back({{5.0 * (k % 20), 5.0 * (k / 20)}, 1.0});
  const SkinTopology t = trace_skin(p, 1000.0);
  std::set<std::size_t> edges(t.particle.begin(), t.particle.end());
  std::set<std::size_t> perimeter;
  for (int k = 0; k < 400; ++k)
    if (k % 20 == 0 || k % 20 == 19 || k / 20 == 0 || k / 20 == 19) perimeter.insert(static_cast<std::size_t>(k));
  EXPECT_EQ(edges, perimeter);
  EXPECT_EQ(t.particle.size(), 76u);
}

// A certificate (a spanning tree of overlapping inflated disks) spares the component search while its
// edges hold, and the topology is the fresh trace's at every step of a packing that moves; a move that
// breaks a tree edge brings the search back, which refuses a packing that came apart.
TEST(Skin, AConnectivityCertificateSparesTheSearchAndChangesNoVisit) {
  Packing p = test::grown_cluster(400, 40, 60, 5);
  ConnectivityCertificate certificate;
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> shake(-0.05, 0.05);  // mm, against gaps of R_s = 30 mm
  for (int k = 0; k < 20; ++k) {
    const SkinTopology fresh = trace_skin(p, 30);
    EXPECT_EQ(trace_skin(p, 30, &certificate).particle, fresh.particle) << "trace " << k;
    const Skin with = compute_skin(p, 30, 0.1, &certificate), without = compute_skin(p, 30, 0.1);
    ASSERT_EQ(with.edge_particles.size(), without.edge_particles.size());
    for (std::size_t e = 0; e < with.edge_particles.size(); ++e) {
      EXPECT_EQ(with.edge_particles[e].total.x, without.edge_particles[e].total.x);
      EXPECT_EQ(with.edge_particles[e].torque, without.edge_particles[e].torque);
    }
    for (Disk& d : p) d.centre = d.centre + Vec2{shake(random), shake(random)};
  }
  EXPECT_EQ(certificate.searches, 1u);
  EXPECT_EQ(certificate.reuses, 39u);
  EXPECT_EQ(certificate.edges.size(), p.size() - 1);
  // Pull the disk furthest in +x far away: its tree edge breaks, the search runs and finds the gap.
  const std::size_t outer = static_cast<std::size_t>(
      std::max_element(p.begin(), p.end(), [](const Disk& a, const Disk& b) { return a.centre.x < b.centre.x; }) -
      p.begin());
  p[outer].centre.x += 1000;
  EXPECT_THROW(trace_skin(p, 30, &certificate), InputError);
  EXPECT_EQ(certificate.searches, 2u);
  // A packing of another size never takes the old tree.
  ConnectivityCertificate fresh_one;
  const SkinTopology first = trace_skin(test::grown_cluster(50, 40, 60, 6), 30, &fresh_one);
  EXPECT_EQ(trace_skin(test::grown_cluster(60, 40, 60, 6), 30, &fresh_one).particle,
            trace_skin(test::grown_cluster(60, 40, 60, 6), 30).particle);
  EXPECT_EQ(fresh_one.searches, 2u);
  EXPECT_FALSE(first.particle.empty());
}

// A certificate from a caller's own near pairs (a DEM's contact candidates) spares the first trace's search
// where it spans the packing, and changes no visit; one from too few pairs (a forest), or with a pair of
// disks far apart, is checked, refused, and the search runs.
TEST(Skin, ACertificateFromNearPairsSparesTheFirstSearchOnlyWhereItHolds) {
  const Packing p = test::grown_cluster(400, 40, 60, 5);
  std::vector<std::uint32_t> first, second;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j)
      if (norm(p[j].centre - p[i].centre) < p[i].radius + p[j].radius + 1.0) first.push_back(i), second.push_back(j);
  const SkinTopology fresh = trace_skin(p, 30);
  ConnectivityCertificate near =
      connectivity_certificate_from_pairs(p.size(), first.data(), second.data(), first.size());
  ASSERT_EQ(near.edges.size(), p.size() - 1);  // this cluster's near pairs join it
  EXPECT_EQ(trace_skin(p, 30, &near).particle, fresh.particle);
  EXPECT_EQ(near.searches, 0u);
  EXPECT_EQ(near.reuses, 1u);
  // Half the pairs: a forest, refused.
  ConnectivityCertificate forest =
      connectivity_certificate_from_pairs(p.size(), first.data(), second.data(), first.size() / 2);
  EXPECT_LT(forest.edges.size(), p.size() - 1);
  EXPECT_EQ(trace_skin(p, 30, &forest).particle, fresh.particle);
  EXPECT_EQ(forest.searches, 1u);
  // A spanning set with one pair of disks far apart (the two furthest in x): its edge fails the check.
  const auto by_x = [&](std::size_t a, std::size_t b) { return p[a].centre.x < p[b].centre.x; };
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), by_x);
  std::vector<std::uint32_t> far_first{static_cast<std::uint32_t>(order.front())},
      far_second{static_cast<std::uint32_t>(order.back())};
  far_first.insert(far_first.end(), first.begin(), first.end());
  far_second.insert(far_second.end(), second.begin(), second.end());
  ConnectivityCertificate far =
      connectivity_certificate_from_pairs(p.size(), far_first.data(), far_second.data(), far_first.size());
  ASSERT_EQ(far.edges.size(), p.size() - 1);
  EXPECT_EQ(trace_skin(p, 30, &far).particle, fresh.particle);
  EXPECT_EQ(far.searches, 1u);
  // Indices beyond the packing are never taken.
  const std::uint32_t beyond[] = {0, 7}, other[] = {static_cast<std::uint32_t>(p.size()), 9};
  EXPECT_EQ(connectivity_certificate_from_pairs(p.size(), beyond, other, 2).edges.size(), 1u);
}

// The walk screens its neighbours by a pseudo-angle of the turn and evaluates exactly only those within
// screen_window (1e-5) of the smallest; that keeps every choice of the exhaustive walk if the screened
// turn is within E of the exact one's pseudo-angle with 2 E + 1e-12 <= 1e-5. Asked here: E <= 1e-6 (5 times
// inside that), over radius ratios 1e-3..1e3, skin radii 1e-6..1e6 times the disks, and gaps from
// overlapping to just short of 2 R_s and centre distances just above |R_i - R_j|.
TEST(Skin, TheWalksScreenedTurnIsWithinAMillionthOfTheExactTurn) {
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0), decade(-1.0, 1.0);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double R_i = 1.0, R_j = std::pow(10.0, 3.0 * decade(random)), R_s = std::pow(10.0, 6.0 * decade(random));
    const double lo = std::fabs(R_i - R_j), hi = R_i + R_j + 2.0 * R_s;
    // Spread the distance over the open interval, with many near either end (edge cases of the law of cosines).
    const double t = unit(random), shape = unit(random) < 0.3 ? std::pow(10.0, -12.0 * unit(random)) : t;
    const double d = unit(random) < 0.5 ? lo + (hi - lo) * shape : hi - (hi - lo) * shape;
    if (!(d > lo && d < hi)) continue;
    const double phi = 2.0 * std::numbers::pi * unit(random), theta = 2.0 * std::numbers::pi * unit(random);
    const Vec2 v{d * std::cos(phi), d * std::sin(phi)};
    const double exact = std::atan2(v.y, v.x) - skin_contact_angle(R_i, R_j, norm(v), R_s).angle - theta;
    const double expected = pseudo_angle(unit_at_angle(exact));
    const double screened = screened_turn(unit_at_angle(theta), v, norm(v), R_i, R_j, R_s);
    const double apart = std::fabs(screened - expected);
    worst = std::max(worst, std::min(apart, 4.0 - apart));  // pseudo-angles 0 and 4 are one direction
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_GT(worst, 0.0);  // the screen is an approximation: this test would not notice it being exact
}

}  // namespace
}  // namespace vac

namespace vac {
namespace {

// Issue 32: radii across scales. The skin resolves a disk down to 1024 ulps of the coordinates
// (detail::smallest_resolved_fraction of the packing's extent): just above that, every entry point
// answers, the length solve included; just below, and at the smallest subnormal, each refuses before any
// solve, naming the disk, its ratio and the limit.
TEST(SkinResolution, RadiiAtTheLimitAreSolvedAndBelowItRefusedBeforeAnySolve) {
  const Packing base = test::grown_cluster(15, 1.0, 2.5, 7);
  double reach = 0, r_max = 0;
  for (const Disk& d : base)
    reach = std::max({reach, std::fabs(d.centre.x), std::fabs(d.centre.y)}), r_max = std::max(r_max, d.radius);
  const double limit = 1024 * std::numeric_limits<double>::epsilon() * (reach + r_max);  // mm
  const double length = skin_length(base, 2.0);
  for (double factor : {1.01, 0.99, 1e-300 / limit, 5e-324 / limit}) {
    Packing p = base;
    p[2].radius = factor * limit;
    SCOPED_TRACE(p[2].radius);
    if (factor > 1) {
      // The tiny disk changes nothing a solve could see at this R_s: the same skin length, the same root.
      const SkinRadiusSolution s = skin_radius_for_length(p, length);
      EXPECT_NEAR(s.skin_radius, skin_radius_for_length(base, length).skin_radius, 1e-9 * s.skin_radius);
      EXPECT_GT(skin_length_range(p).tight_wrap_length, length);
      continue;
    }
    for (const std::function<void()>& solve : std::vector<std::function<void()>>{
             [&] { skin_radius_for_length(p, length); }, [&] { skin_length_range(p); },
             [&] { skin_radius_for_elastic_skin(p, 1000, 0.9 * length, 0.1); }, [&] { compute_skin(p, 2.0, 0.1); },
             [&] { skin_radius_for_length_near(p, length, 2.0); }}) {
      try {
        solve();
        ADD_FAILURE() << "not refused";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("disk 2 radius"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("the skin resolves radii down to 2.27e-13 of the extent"),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace vac
