// trace_skin: validation, the connectivity of the inflated disks, and the walk around the outer
// boundary of their union.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <string>

#include "analytic/edge_particle.hpp"
#include "core/cell_grid.hpp"
#include "core/input_error.hpp"
#include "skin/skin.hpp"
#include "skin/unscaled.hpp"
#include "skin/walk_certificate.hpp"
#include "skin/walk_screen.hpp"

namespace vac {
namespace {

using detail::smallest_resolved_fraction;
using detail::two_pi;

std::vector<Vec2> centres_of(const Packing& disks) {
  std::vector<Vec2> c(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) c[i] = disks[i].centre;
  return c;
}

// Union by size with path halving: a sweep over a packing joins each disk to its later neighbours, and
// without the sizes the roots formed chains whose halving was most of a fresh trace. Which pairs join
// (the spanning forest) depends on the partition alone, not on which disk is a root.
struct UnionFind {
  std::vector<std::size_t> parent, size;
  explicit UnionFind(std::size_t n) : parent(n), size(n, 1) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  // Whether a and b were in different components (then the pair is an edge of the spanning forest).
  bool unite(std::size_t a, std::size_t b) {
    std::size_t ra = find(a), rb = find(b);
    if (ra == rb) return false;
    if (size[ra] > size[rb]) std::swap(ra, rb);
    parent[ra] = rb;
    size[rb] += size[ra];
    return true;
  }
};

using TreeEdges = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// The smallest disk the coordinates resolve (skin/unscaled.hpp): named with its ratio to the
// packing's extent and the limit.
[[noreturn]] void throw_unresolved_radius(const Packing& disks, double extent) {
  std::size_t smallest = 0;
  for (std::size_t i = 1; i < disks.size(); ++i)
    if (disks[i].radius < disks[smallest].radius) smallest = i;
  const double r = disks[smallest].radius;
  // The ratio in long double (to 1e-4951): in double it underflows to 0 for a subnormal radius.
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3Lg", static_cast<long double>(r) / static_cast<long double>(extent));
  throw InputError(
      "disk " + std::to_string(smallest) + " radius " + format_number(r) + " mm is " + ratio +
      " of the packing's extent " + significant(extent, 6) +
      " mm (the largest |x| or |y| of a centre plus the largest radius): the skin resolves radii down to " +
      significant(smallest_resolved_fraction, 3) +
      " of the extent (1024 ulps of the coordinates); below that a disk's outline is rounding noise");
}

// Every edge of `tree` still an overlap of inflated disks at s (and no two disks of it at one centre),
// by the same test as components_at's, and N - 1 of them: then they span the packing, connected at s.
bool tree_still_connects(const Packing& disks, const TreeEdges& tree, double s) {
  if (tree.size() + 1 != disks.size()) return false;
  for (const auto& [i, j] : tree) {
    if (i >= disks.size() || j >= disks.size()) return false;
    const Vec2 d = disks[j].centre - disks[i].centre;
    const double reach = disks[i].radius + disks[j].radius + 2.0 * s, squared = d.x * d.x + d.y * d.y;
    if (squared < reach * reach * (1.0 - 1e-12) && squared > 0.0) continue;  // clearly overlapping, no root
    if ((d.x == 0.0 && d.y == 0.0) || !(norm(d) <= reach)) return false;
  }
  return true;
}

// Returns the largest radius (the scale needs it: one pass for both).
double validate(const Packing& disks, double skin_radius) {
  if (disks.empty()) throw InputError("the packing has no disks");
  require_positive_finite("R_s", skin_radius, "mm");
  // One test of all disks without a branch each; the loop below names the first bad one.
  bool valid = true;
  double r_min = INFINITY, r_max = 0, reach = 0;
  for (const Disk& d : disks) {
    valid &= int{std::isfinite(d.centre.x)} & int{std::isfinite(d.centre.y)} & int{std::isfinite(d.radius)} &
             int{d.radius > 0.0};
    r_min = d.radius < r_min ? d.radius : r_min;
    r_max = d.radius > r_max ? d.radius : r_max;
    const double far = std::max(std::fabs(d.centre.x), std::fabs(d.centre.y));
    reach = far > reach ? far : reach;
  }
  if (valid) {
    // Halves: reach + r_max may overflow near 1.8e308.
    if (r_min < 2 * smallest_resolved_fraction * (0.5 * reach + 0.5 * r_max))
      throw_unresolved_radius(disks, reach + r_max);
    return r_max;
  }
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    if (!std::isfinite(d.centre.x) || !std::isfinite(d.centre.y))
      throw InputError("disk " + std::to_string(i) + ": centre (" + format_number(d.centre.x) + ", " +
                       format_number(d.centre.y) + ") mm is not finite");
    if (!std::isfinite(d.radius) || !(d.radius > 0.0))  // the name built only on failure: N disks a trace
      require_positive_finite("disk " + std::to_string(i) + " radius", d.radius, "mm");
  }
  return r_max;  // (not reached: the loop above throws)
}

[[noreturn]] void throw_same_centre(const Packing& disks, std::size_t i, std::size_t j, double unit) {
  const auto [a, b] = std::minmax(i, j);
  throw InputError("disks " + std::to_string(a) + " and " + std::to_string(b) + " have the same centre (" +
                   format_number(disks[a].centre.x * unit) + ", " + format_number(disks[a].centre.y * unit) + ") mm");
}

// The same components for an inflation s much larger than the disks (s > 2 r_max), in O(N log N) where
// the pair search below would cost O(N^2) (every disk in one cell of side 2 (r_max + s)). Cells of side
// h = s / sqrt 2: an inflated disk, of radius r_i + s >= s, covers its own closed cell whole (no point of
// it is further than h sqrt 2 = s from the centre), so two disks in the same cell or in 8-adjacent cells
// (closed cells that share a point) overlap when inflated, with no test. Disks further apart overlap only
// within r_i + r_j + 2 s <= 3 s = 4.24 h, so cells up to 5 apart are tested, pair by pair, and only while
// they are in different components: across the gaps of a packing that is not connected, nowhere else.
UnionFind components_at_large_inflation(const Packing& disks, double s, double unit, TreeEdges* tree) {
  const double h = s / std::numbers::sqrt2;
  Vec2 lo = disks[0].centre;
  for (const Disk& d : disks) lo = {std::min(lo.x, d.centre.x), std::min(lo.y, d.centre.y)};
  struct Entry {
    long long cx, cy;
    std::size_t index;
  };
  std::vector<Entry> order(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i)
    order[i] = {static_cast<long long>(std::floor((disks[i].centre.x - lo.x) / h)),
                static_cast<long long>(std::floor((disks[i].centre.y - lo.y) / h)), i};
  // By cell, then by centre: two disks at the same centre end up next to each other.
  std::sort(order.begin(), order.end(), [&](const Entry& a, const Entry& b) {
    if (a.cx != b.cx || a.cy != b.cy) return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy;
    const Vec2 p = disks[a.index].centre, q = disks[b.index].centre;
    return p.x != q.x ? p.x < q.x : p.y < q.y;
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Vec2 p = disks[order[k - 1].index].centre, q = disks[order[k].index].centre;
    if (p.x == q.x && p.y == q.y) throw_same_centre(disks, order[k - 1].index, order[k].index, unit);
  }
  struct Cell {
    long long cx, cy;
    std::size_t begin, end;  // into `order`
  };
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (k == 0 || order[k].cx != order[k - 1].cx || order[k].cy != order[k - 1].cy)
      cells.push_back({order[k].cx, order[k].cy, k, k + 1});
    else
      cells.back().end = k + 1;
  auto find_cell = [&](long long cx, long long cy) -> const Cell* {
    const auto it = std::lower_bound(cells.begin(), cells.end(), std::pair{cx, cy},
                                     [](const Cell& c, const std::pair<long long, long long>& key) {
                                       return c.cx != key.first ? c.cx < key.first : c.cy < key.second;
                                     });
    return it != cells.end() && it->cx == cx && it->cy == cy ? &*it : nullptr;
  };
  UnionFind uf(disks.size());
  auto unite = [&](std::size_t a, std::size_t b) {
    if (uf.unite(a, b) && tree) tree->emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
  };
  for (const Cell& c : cells)
    for (std::size_t k = c.begin + 1; k < c.end; ++k) unite(order[k].index, order[c.begin].index);
  constexpr long long reach = 5;
  for (int pass = 0; pass < 2; ++pass)  // the free 8-adjacent unions first, so that the tests see them
    for (const Cell& a : cells)
      for (long long dx = 0; dx <= reach; ++dx)
        for (long long dy = -reach; dy <= reach; ++dy) {
          if (dx == 0 && dy <= 0) continue;  // each pair of cells once
          const bool adjacent = dx <= 1 && dy >= -1 && dy <= 1;
          if ((pass == 0) != adjacent) continue;
          const Cell* b = find_cell(a.cx + dx, a.cy + dy);
          if (!b) continue;
          const std::size_t ia = order[a.begin].index, ib = order[b->begin].index;
          if (adjacent) {
            unite(ia, ib);
            continue;
          }
          if (uf.find(ia) == uf.find(ib)) continue;
          bool joined = false;
          for (std::size_t p = a.begin; p < a.end && !joined; ++p)
            for (std::size_t q = b->begin; q < b->end && !joined; ++q) {
              const Disk &di = disks[order[p].index], &dj = disks[order[q].index];
              joined = norm(dj.centre - di.centre) <= di.radius + dj.radius + 2.0 * s;
              if (joined) unite(order[p].index, order[q].index);  // the overlapping pair: a tree edge
            }
        }
  return uf;
}

// Components of the graph "inflated disks i and j overlap" (d <= r_i + r_j + 2 s), at inflation s.
// Also refuses two disks at the same centre. O(N) for s up to a few radii; beyond, the cells above.
// `tree`, when given, receives the edges of a spanning forest (each an overlapping pair).
UnionFind components_at(const Packing& disks, double s, double r_max, double unit, TreeEdges* tree = nullptr) {
  double extent = 0;
  for (const Disk& d : disks)
    extent = std::max({extent, std::fabs(d.centre.x - disks[0].centre.x), std::fabs(d.centre.y - disks[0].centre.y)});
  // (Cell numbers must fit a long long: a spread of more than 1e15 cells takes the pair search.)
  if (s > 2.0 * r_max && extent / s < 1e15) return components_at_large_inflation(disks, s, unit, tree);
  UnionFind uf(disks.size());
  const CellGrid grid(centres_of(disks), 2.0 * (r_max + s));
  for (std::size_t i = 0; i < disks.size(); ++i) {
    grid.for_each_near(disks[i].centre, [&](std::size_t j) {
      if (j <= i) return;
      const Vec2 d = disks[j].centre - disks[i].centre;
      if (d.x == 0.0 && d.y == 0.0) throw_same_centre(disks, i, j, unit);
      if (norm(d) <= disks[i].radius + disks[j].radius + 2.0 * s && uf.unite(i, j) && tree)
        tree->emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    });
  }
  return uf;
}

// The narrowest gap between the cluster of `seed` and any other disk, named in the error.
[[noreturn]] void throw_not_connected(const Packing& disks, UnionFind& uf, std::size_t seed, double skin_radius,
                                      double unit) {
  const std::size_t root = uf.find(seed);
  double best_gap = INFINITY;
  std::size_t best_i = 0, best_j = 0;
  std::vector<std::size_t> inside, outside;
  for (std::size_t i = 0; i < disks.size(); ++i) (uf.find(i) == root ? inside : outside).push_back(i);
  for (std::size_t i : inside)
    for (std::size_t j : outside) {
      const double gap = norm(disks[j].centre - disks[i].centre) - disks[i].radius - disks[j].radius;
      if (gap < best_gap) best_gap = gap, best_i = i, best_j = j;
    }
  const auto [a, b] = std::minmax(best_i, best_j);
  throw InputError("the inflated disks are not one connected cluster at R_s = " + format_number(skin_radius * unit) +
                   " mm, so one skin cannot close the packing: the gap between disks " + std::to_string(a) + " and " +
                   std::to_string(b) + " is " + format_number(best_gap * unit) +
                   " mm > 2 R_s = " + format_number(2.0 * skin_radius * unit) +
                   " mm (R_s >= " + format_number(0.5 * best_gap * unit) + " mm would close it)");
}

// Disks that can touch the outer boundary, found by flood-filling the exterior of the union of disks
// inflated by `s` on a grid. A cell is a wall only if one inflated disk covers it whole, so every
// exterior point's cell is reached, and every disk on the outer boundary at any R_s >= s is kept: a
// probe that touches disk i from outside at R_s fits, tangent at the same point, at any smaller radius
// (the small probe inside the large one), so the edge set at R_s is a subset of the edge set at s.
std::vector<std::size_t> exterior_candidates(const Packing& disks, double s, double r_min) {
  Vec2 lo = disks[0].centre, hi = lo;
  for (const Disk& d : disks) {
    lo = {std::min(lo.x, d.centre.x - d.radius - s), std::min(lo.y, d.centre.y - d.radius - s)};
    hi = {std::max(hi.x, d.centre.x + d.radius + s), std::max(hi.y, d.centre.y + d.radius + s)};
  }
  const double h = 0.5 * (r_min + s);
  lo = lo - Vec2{h, h};  // one free ring of cells around the packing, where the flood starts
  const long nx = static_cast<long>(std::ceil((hi.x - lo.x) / h)) + 2;
  const long ny = static_cast<long>(std::ceil((hi.y - lo.y) / h)) + 2;
  if (static_cast<double>(nx) * static_cast<double>(ny) > 64.0 * static_cast<double>(disks.size()) + 4096.0) {
    std::vector<std::size_t> all(disks.size());  // a sparse spread: the filter would cost more than it saves
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  enum : unsigned char { open = 0, wall = 1, reached = 2 };
  std::vector<unsigned char> cell(static_cast<std::size_t>(nx * ny), open);
  auto at = [&](long x, long y) -> unsigned char& { return cell[static_cast<std::size_t>(y * nx + x)]; };
  const double half_diagonal = h * std::numbers::sqrt2 / 2;
  for (const Disk& d : disks) {
    const double reach = d.radius + s - half_diagonal;  // cell centres within this are covered whole
    if (reach <= 0) continue;
    const long x0 = static_cast<long>(std::floor((d.centre.x - reach - lo.x) / h));
    const long x1 = static_cast<long>(std::floor((d.centre.x + reach - lo.x) / h));
    const long y0 = static_cast<long>(std::floor((d.centre.y - reach - lo.y) / h));
    const long y1 = static_cast<long>(std::floor((d.centre.y + reach - lo.y) / h));
    for (long y = std::max(0L, y0); y <= std::min(ny - 1, y1); ++y)
      for (long x = std::max(0L, x0); x <= std::min(nx - 1, x1); ++x) {
        const Vec2 c{lo.x + (static_cast<double>(x) + 0.5) * h, lo.y + (static_cast<double>(y) + 0.5) * h};
        if (norm(c - d.centre) <= reach) at(x, y) = wall;
      }
  }
  std::vector<long> stack;
  auto push = [&](long x, long y) {
    if (x < 0 || y < 0 || x >= nx || y >= ny || at(x, y) != open) return;
    at(x, y) = reached;
    stack.push_back(y * nx + x);
  };
  push(0, 0);
  while (!stack.empty()) {
    const long c = stack.back();
    stack.pop_back();
    const long x = c % nx, y = c / nx;
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) push(x + dx, y + dy);  // 8-connected: paths may cross at corners
  }
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    const double reach = d.radius + s;
    const long x0 = static_cast<long>(std::floor((d.centre.x - reach - lo.x) / h));
    const long x1 = static_cast<long>(std::floor((d.centre.x + reach - lo.x) / h));
    const long y0 = static_cast<long>(std::floor((d.centre.y - reach - lo.y) / h));
    const long y1 = static_cast<long>(std::floor((d.centre.y + reach - lo.y) / h));
    bool touches = false;
    for (long y = std::max(0L, y0); y <= std::min(ny - 1, y1) && !touches; ++y)
      for (long x = std::max(0L, x0); x <= std::min(nx - 1, x1) && !touches; ++x) {
        if (at(x, y) != reached) continue;
        // Distance from the centre to the cell's rectangle.
        const double qx =
            std::clamp(d.centre.x, lo.x + static_cast<double>(x) * h, lo.x + static_cast<double>(x + 1) * h);
        const double qy =
            std::clamp(d.centre.y, lo.y + static_cast<double>(y) * h, lo.y + static_cast<double>(y + 1) * h);
        touches = norm(Vec2{qx, qy} - d.centre) <= reach;
      }
    if (touches) candidates.push_back(i);
  }
  return candidates;
}

// Refuses a packing whose inflated disks are not one cluster at R_s, and sets `filter_inflation` for
// the candidate filter. `tree` (if given) receives a spanning tree at s_check when the packing is
// connected there, and is left empty when it takes a larger inflation to connect it.
void trace_connectivity(const Packing& disks, double skin_radius, double r_max, double s_check, std::size_t start,
                        double unit, double& filter_inflation, TreeEdges* tree) {
  // Connected at a smaller inflation implies connected at R_s, so test cheaply first.
  UnionFind uf = components_at(disks, s_check, r_max, unit, tree);
  bool connected = true;
  for (std::size_t i = 0; i < disks.size() && connected; ++i) connected = uf.find(i) == uf.find(start);
  auto all_joined = [&](UnionFind& u) {
    for (std::size_t i = 0; i < disks.size(); ++i)
      if (u.find(i) != u.find(start)) return false;
    return true;
  };
  // The inflation at which the candidate filter below runs: the smallest found connected, because a
  // disconnected packing lets the exterior between all its disks and the filter would keep them all.
  filter_inflation = s_check;
  if (!connected && tree) tree->clear();
  if (!connected && s_check < skin_radius) {
    uf = components_at(disks, skin_radius, r_max, unit);
    connected = all_joined(uf);
    filter_inflation = skin_radius;
    // Halve towards s_check while still connected (each test O(N log N)): the edge set at R_s is a
    // subset of the exterior disks at any smaller connected inflation, and far fewer of them.
    for (int k = 0; connected && k < 12 && 0.5 * filter_inflation > s_check; ++k) {
      UnionFind smaller = components_at(disks, 0.5 * filter_inflation, r_max, unit);
      if (!all_joined(smaller)) break;
      filter_inflation *= 0.5;
    }
    // Just connected, the overlaps between neighbours are thinner than the filter's grid cells and its
    // flood leaks into the holes; four times that closes them (and stays within R_s).
    filter_inflation = std::min(skin_radius, 4.0 * filter_inflation);
  }
  if (!connected) throw_not_connected(disks, uf, start, skin_radius, unit);
}

}  // namespace

ConnectivityCertificate connectivity_certificate_from_pairs(std::size_t n, const std::uint32_t* first,
                                                            const std::uint32_t* second, std::size_t pairs) {
  ConnectivityCertificate certificate;
  UnionFind uf(n);
  for (std::size_t c = 0; c < pairs && certificate.edges.size() + 1 < n; ++c)
    if (first[c] < n && second[c] < n && uf.unite(first[c], second[c]))
      certificate.edges.emplace_back(first[c], second[c]);
  return certificate;
}

namespace {

// The radii's extremes, and the walk's start: the disk reaching furthest in +x is on the outer boundary,
// at angle 0 (the first of equals).
struct RadiiAndStart {
  double r_min = INFINITY, r_max = 0;
  std::size_t start = 0;
};
RadiiAndStart radii_and_start(const Packing& disks) {
  RadiiAndStart r;
  double furthest = disks[0].centre.x + disks[0].radius;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const double radius = disks[i].radius, reach = disks[i].centre.x + radius;
    r.r_min = radius < r.r_min ? radius : r.r_min;
    r.r_max = radius > r.r_max ? radius : r.r_max;
    if (reach > furthest) furthest = reach, r.start = i;
  }
  return r;
}

// Beyond a few radii, the walk's neighbour cells hold most of the packing: restrict them to the disks
// that can reach the outer boundary at all.
std::vector<std::size_t> walk_candidates(const Packing& disks, double skin_radius, const RadiiAndStart& radii,
                                         double filter_inflation, WalkRecord* record) {
  std::vector<std::size_t> candidates;
  if (skin_radius > 2.0 * radii.r_max && disks.size() > 256) {
    candidates = exterior_candidates(disks, std::max(radii.r_max, filter_inflation), radii.r_min);
    if (record) record->certifiable = false;  // a disk left out now may join the outline later
  } else {
    candidates.resize(disks.size());
    std::iota(candidates.begin(), candidates.end(), 0);
  }
  return candidates;
}

// Ties: where the probe touches three disks at once (exact lattices at R_s = R_p, e.g. the notch at a
// beam's end), the circle of i enters two inflated disks a and b at the same point P, and rounding
// alone would decide which comes first. The outer boundary goes on along the circle whose
// counter-clockwise arc from P leaves the other disk: moving from P along a by e t_a (t_a the unit
// tangent, P - c_a turned by +90 degrees) changes |x - c_b|^2 by 2 e t_a.(P - c_b), which is
// 2 e cross(P - c_a, P - c_b) / |P - c_a|. So a goes on where cross(P - c_a, P - c_b) > 0. Turns within
// 1e-12 rad (1e4 times the angles' rounding) count as ties; the sign of the cross product at a genuine
// triple point is that of a finite angle between the two radii, far above rounding.
constexpr double walk_tie_tolerance = 1e-12;
// With a record: the screen's error taken for the margins (rad), and the turns' own rounding.
constexpr double walk_screen_error = 1e-6, walk_turn_rounding = 1e-13;

// The walk around the outer boundary of the inflated disks' union, counter-clockwise, one visit after
// another: from where the circle of a disk is entered, the first point where it enters another
// inflated disk (next_step), until the first transition comes round again (close_from).
class OutlineWalk {
public:
  // From angle `theta` on the inflated circle of disk i, walking counter-clockwise, the first point where
  // the circle enters another inflated disk `next`: at exit_angle = phi_i,next - beta_i,next.
  struct Step {
    std::size_t next;
    double exit_angle;
  };

  OutlineWalk(const Packing& disks, double skin_radius, double r_max, std::vector<std::size_t> candidates,
              WalkRecord* record)
      : disks_(disks),
        skin_radius_(skin_radius),
        r_max_(r_max),
        candidates_(std::move(candidates)),
        grid_(centres_of_candidates(), 2.0 * (r_max + skin_radius)),
        record_(record) {}

  // The cyclic sequence of visits from `start`, whose first step is `first`.
  SkinTopology close_from(std::size_t start, const Step& first);
  Step next_step(std::size_t i, double theta);

private:
  struct Screened {
    std::size_t disk;
    double turn;         // pseudo-angle, skin/walk_screen.hpp
    double exact = NAN;  // rad, where evaluated
    double d = 0;
  };
  std::vector<Vec2> centres_of_candidates() const {
    std::vector<Vec2> c(candidates_.size());
    for (std::size_t k = 0; k < candidates_.size(); ++k) c[k] = disks_[candidates_[k]].centre;
    return c;
  }
  // Every inflated disk the circle of i enters, by its screened turn from `from`; the smallest turn.
  // With a record, far_slack: how far the nearest disk that does not compete is beyond reach.
  double screen_neighbours(std::size_t i, Vec2 from, double& far_slack);
  // The first of those, by the exact turns of every one the screen cannot rule out, ties broken by the
  // outline's side (above).
  Step choose(std::size_t i, double theta, double smallest, double& best_turn);
  // The bounds of this choice (skin/walk_certificate.hpp), kept in pending_ for the visit.
  void record_choice(std::size_t i, const Step& best, double best_turn, double far_slack);

  const Packing& disks_;
  const double skin_radius_, r_max_;
  const std::vector<std::size_t> candidates_;
  const CellGrid grid_;
  WalkRecord* record_;
  std::vector<Screened> screened_;
  WalkVisitBound pending_;  // the last choice's bounds, for the loop to keep with its visit
};

double OutlineWalk::screen_neighbours(std::size_t i, Vec2 from, double& far_slack) {
  const Disk& di = disks_[i];
  screened_.clear();
  double smallest = INFINITY;
  grid_.for_each_near(di.centre, [&](std::size_t k) {
    const std::size_t j = candidates_[k];
    if (j == i) return;
    const Disk& dj = disks_[j];
    const Vec2 v = dj.centre - di.centre;
    // Clearly apart without the square root (a relative margin of 1e-12, far above the squares'
    // rounding, leaves every near case to the exact test below).
    const double reach = di.radius + dj.radius + 2.0 * skin_radius_;
    const double squared = v.x * v.x + v.y * v.y;
    if (squared > reach * reach * (1.0 + 1e-12)) {
      // (A disk further than reach + the slack so far cannot lower it: no square root for it.)
      if (record_ && squared < (reach + far_slack) * (reach + far_slack))
        far_slack = std::min(far_slack, std::sqrt(squared) - reach);
      return;
    }
    const double d = norm(v);
    if (d >= reach) {  // inflated disks apart (or just touching)
      if (record_) far_slack = std::min(far_slack, d - reach);
      return;
    }
    if (d <= std::fabs(di.radius - dj.radius)) {  // one inflated disk inside the other
      if (record_) far_slack = std::min(far_slack, std::fabs(di.radius - dj.radius) - d);
      return;
    }
    const double turn = screened_turn(from, v, d, di.radius, dj.radius, skin_radius_);
    screened_.push_back({j, turn, NAN, d});
    smallest = std::min(smallest, turn);
  });
  return smallest;
}

OutlineWalk::Step OutlineWalk::choose(std::size_t i, double theta, double smallest, double& best_turn) {
  Step best{i, 0};
  best_turn = INFINITY;
  const Disk& di = disks_[i];
  auto point_on_i = [&](double angle) { return di.centre + (di.radius + skin_radius_) * unit_at_angle(angle); };
  for (Screened& c : screened_) {
    if (c.turn > smallest + screen_window && c.turn < 4.0 - screen_window) continue;  // cannot be first
    const std::size_t j = c.disk;
    const Disk& dj = disks_[j];
    const Vec2 v = dj.centre - di.centre;
    const double d = norm(v);
    const double entry = std::atan2(v.y, v.x) - skin_contact_angle(di.radius, dj.radius, d, skin_radius_).angle;
    const double turn = detail::wrap_positive(entry - theta);
    c.exact = turn;
    if (best.next != i && std::fabs(turn - best_turn) <= walk_tie_tolerance) {
      const Vec2 p = point_on_i(best.exit_angle);
      if (cross(p - dj.centre, p - disks_[best.next].centre) > 0) best_turn = turn, best = {j, entry};
    } else if (turn < best_turn) {
      best_turn = turn, best = {j, entry};
    }
  }
  return best;
}

void OutlineWalk::record_choice(std::size_t i, const Step& best, double best_turn, double far_slack) {
  const Disk& di = disks_[i];
  const double a = di.radius + skin_radius_;
  pending_ = {};
  // Disks beyond the 3 x 3 block are at least its clearance away, which may be a hair over reach
  // (the cells are reach wide): then the next ring of cells is measured too.
  const double reach_max = di.radius + r_max_ + 2.0 * skin_radius_;
  double clearance = grid_.unvisited_clearance(di.centre) - reach_max;
  if (clearance < 0.25 * grid_.cell_size()) {
    grid_.for_each_on_ring(di.centre, 2, [&](std::size_t k) {
      const Disk& dj = disks_[candidates_[k]];
      const Vec2 v = dj.centre - di.centre;
      const double reach = di.radius + dj.radius + 2.0 * skin_radius_, squared = v.x * v.x + v.y * v.y;
      if (squared < (reach + far_slack) * (reach + far_slack))
        far_slack = std::min(far_slack, std::sqrt(squared) - reach);
    });
    clearance = grid_.unvisited_clearance(di.centre, 2) - reach_max;
  }
  pending_.far_slack = std::min(far_slack, clearance);
  pending_.covered_low = best_turn - 1e-13 - walk_turn_rounding;  // the loop's empty-arc threshold, 1e-13 rad
  pending_.covered_high = two_pi - best_turn - 1e-13 - walk_turn_rounding;
  double winner_pseudo = 0;
  for (const Screened& c : screened_)
    if (c.disk == best.next) winner_pseudo = c.turn, pending_.winner = {c.d, a, disks_[c.disk].radius + skin_radius_};
  pending_.competitors_begin = static_cast<std::uint32_t>(record_->competitors.size());
  for (const Screened& c : screened_) {
    if (c.disk == best.next) continue;
    WalkCompetitor w;
    w.triangle = {c.d, a, disks_[c.disk].radius + skin_radius_};
    const bool exact = !std::isnan(c.exact);
    w.order_margin = (exact ? c.exact - best_turn : c.turn - winner_pseudo - 2.0 * walk_screen_error) -
                     walk_tie_tolerance - walk_turn_rounding;
    w.wrap_margin = exact ? two_pi - c.exact - walk_turn_rounding : 4.0 - c.turn - walk_screen_error;
    record_->competitors.push_back(w);
  }
  pending_.competitors_end = static_cast<std::uint32_t>(record_->competitors.size());
}

OutlineWalk::Step OutlineWalk::next_step(std::size_t i, double theta) {
  double far_slack = INFINITY;  // recorded only
  const double smallest = screen_neighbours(i, unit_at_angle(theta), far_slack);
  double best_turn;
  const Step best = choose(i, theta, smallest, best_turn);
  if (record_ && best.next != i) record_choice(i, best, best_turn, far_slack);
  return best;
}

SkinTopology OutlineWalk::close_from(std::size_t start, const Step& first) {
  SkinTopology topology;
  topology.particle.push_back(start);
  if (record_) record_->visits.emplace_back();  // the start's bounds: its choice from where the walk closes
  std::size_t current = first.next;
  std::size_t previous = start;
  // Bounds: an outline visits a disk at most 2 (N - 1) times in all (the boundary of a union of N disks
  // has at most 6 N - 12 arcs, and each visit here ends one), so 4 N + 16 visits, and as many again
  // skipped empty arcs, mean the walk is not closing.
  const std::size_t step_limit = 4 * disks_.size() + 16, turn_limit = 2 * step_limit;
  for (std::size_t turn = 0;; ++turn) {
    if (turn > turn_limit)
      throw InputError("the skin walk did not close after " + std::to_string(turn_limit) +
                       " turns (degenerate packing: several disks touch the probe at once?)");
    // Enter `current` where it leaves the inflated disk of `previous`: at phi_ji + beta_ji.
    const Disk& dc = disks_[current];
    const Vec2 back = disks_[previous].centre - dc.centre;
    const double enter = std::atan2(back.y, back.x) +
                         skin_contact_angle(dc.radius, disks_[previous].radius, norm(back), skin_radius_).angle;
    const Step s = next_step(current, enter);
    pending_.entered_from = {norm(back), dc.radius + skin_radius_, disks_[previous].radius + skin_radius_};
    if (current == start && s.next == first.next) {  // the first transition again: closed
      if (record_) record_->visits.front() = pending_;
      break;
    }
    // A probe that touches three disks at once (exact lattices at special R_s) may hand us a disk whose
    // covered arc is empty, or a rounding error below zero. Such a disk carries no skin: go on from the
    // disk before it. 1e-13 rad is ~100x the angles' rounding, and a genuine arc that small carries at
    // most 1e-13 (R_p + R_s) P_v.
    const double covered = detail::wrap_positive(s.exit_angle - enter);
    if ((covered < 1e-13 || covered > two_pi - 1e-13) && current != start && s.next != previous) {
      if (record_) record_->certifiable = false;
      current = s.next;
      continue;
    }
    topology.particle.push_back(current);
    if (record_) record_->visits.push_back(pending_);
    if (topology.particle.size() > step_limit)
      throw InputError("the skin walk did not close after " + std::to_string(step_limit) +
                       " visits (degenerate packing: several disks touch the probe at once?)");
    previous = current;
    current = s.next;
  }
  return topology;
}

}  // namespace

namespace detail {

double validate_packing(const Packing& disks, double skin_radius) { return validate(disks, skin_radius); }

bool inflated_disks_connected(const Packing& disks, double inflation) {
  double r_max = 0;
  for (const Disk& d : disks) r_max = std::max(r_max, d.radius);
  UnionFind uf = components_at(disks, inflation, r_max, 1.0);
  for (std::size_t i = 1; i < disks.size(); ++i)
    if (uf.find(i) != uf.find(0)) return false;
  return true;
}

double connectivity_slack(const Packing& disks, const ConnectivityCertificate& certificate, double inflation) {
  if (certificate.edges.size() + 1 != disks.size()) return 0.0;
  double slack = INFINITY;
  for (const auto& [i, j] : certificate.edges) {
    if (i >= disks.size() || j >= disks.size()) return 0.0;
    const double d = norm(disks[j].centre - disks[i].centre);
    slack = std::min({slack, disks[i].radius + disks[j].radius + 2.0 * inflation - d, d});
  }
  return std::max(slack, 0.0);
}

// The trace in its steps: the radii and the start, the connectivity proof, the walk's candidates, the
// walk.
SkinTopology trace_skin_unscaled(const Packing& disks, double skin_radius, double unit,
                                 ConnectivityCertificate* certificate, WalkRecord* record) {
  if (record) *record = {};
  const RadiiAndStart radii = radii_and_start(disks);
  const std::size_t start = radii.start;

  // Whether the inflated disks are one cluster, tested at s_check <= R_s first (connected there implies
  // connected at R_s); a certificate from an earlier trace of this packing spares the search.
  const double s_check = std::min(skin_radius, radii.r_max);
  double filter_inflation = s_check;
  if (certificate && tree_still_connects(disks, certificate->edges, s_check)) {
    ++certificate->reuses;
  } else {
    if (certificate) ++certificate->searches, certificate->edges.clear();
    trace_connectivity(disks, skin_radius, radii.r_max, s_check, start, unit, filter_inflation,
                       certificate ? &certificate->edges : nullptr);
  }

  if (disks.size() == 1) {
    SkinTopology topology;
    topology.particle = {0};
    return topology;
  }

  OutlineWalk walk(disks, skin_radius, radii.r_max,
                   walk_candidates(disks, skin_radius, radii, filter_inflation, record), record);
  const OutlineWalk::Step first = walk.next_step(start, 0.0);
  if (first.next == start) throw InputError("disk " + std::to_string(start) + " touches no other inflated disk");
  return walk.close_from(start, first);
}

}  // namespace detail
}  // namespace vac
