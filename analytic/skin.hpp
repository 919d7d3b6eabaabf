#pragma once
// The skin of any disk packing: the paper's Atmospheric Pressure Model as a library function.
//
// Geometry (PHYSICS.md): inflate every disk by R_s; the outer boundary of the union of the inflated
// disks is the path of a rolling probe of radius R_s. Its vertices are the centres of the skin arcs,
// its arcs map back to the covered arcs of the edge particles. The boundary is traced counter-clockwise
// (packing on the left). Internal voids are never reached. A particle may be visited several times
// (several covered arcs) where the outline is concave.
//
// Two stages: trace_skin() finds the cyclic sequence of edge visits at a uniform R_s; evaluate_skin()
// turns a sequence and one radius per gap (uniform, or per-gap values) into arcs, forces, length, area.
//
// Accuracy: angles from skin_contact_angle() (within 1e-14 rad of a 50-digit reference); the forces on
// a closed skin sum to zero, and so do their moments, to about 1e-15 of sum |F| (tests demand 1e-10).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "analytic/disk.hpp"
#include "analytic/prestress_kernels.hpp"

namespace vac {

// The cyclic order of edge visits: visit k is particle `particle[k]`; a skin arc (a "gap") joins visit
// k to visit k+1 (mod n). One disk alone: one visit, no gap, fully covered.
struct SkinTopology {
  std::vector<std::size_t> particle;
  std::size_t gap_count() const { return particle.size() > 1 ? particle.size() : 0; }
};

struct CoveredArc {
  std::size_t particle = 0;
  double theta_start = 0;  // rad, counter-clockwise from here ...
  double alpha = 0;        // ... through the covered angle (rad)
  Vec2 start_point, end_point;  // inflection points (mm)
  ArcPrestress prestress;       // forces on the particle from this arc (N/mm, N mm/mm)
};

struct SkinArc {
  std::size_t from = 0, to = 0;  // particles: from the end of visit k's arc to the start of visit k+1's
  Vec2 centre;                   // mm: the vertex of the rolling-probe path
  double radius = 0;             // mm: R_s of this gap
  double angle = 0;              // rad subtended at the centre
  double tension = 0;            // N/mm, eq. 1
};

struct ParticlePrestress {
  std::size_t particle = 0;
  double alpha = 0;       // rad, summed over its covered arcs
  Vec2 direct;            // N/mm
  Vec2 skin;              // N/mm, both skin forces of every covered arc
  Vec2 total;             // N/mm
  double torque = 0;      // N mm/mm about its centre
};

struct Skin {
  SkinTopology topology;
  std::vector<CoveredArc> covered;    // one per visit, in order
  std::vector<SkinArc> arcs;          // arcs[k] joins covered[k] to covered[k+1]
  std::vector<ParticlePrestress> edge_particles;  // sorted by particle index
  double perimeter = 0;  // mm
  double area = 0;       // mm^2 enclosed by the skin
  double pressure = 0;   // MPa
};

// A proof, kept between traces of a packing that moves (the DEM's skin updates), that its inflated disks
// are one cluster: the N - 1 edges of a spanning tree of "inflated disks i and j overlap". A trace given
// one re-checks those edges at its own inflation, O(N) with no grid, and when all still overlap skips the
// component search (a third of a trace); otherwise it searches and keeps the new tree. It decides only
// whether the search runs, never what the walk does, so the topology (and every force) is the one a
// trace without it finds. One thing it does not re-check: two disks at one centre that are not joined by
// a tree edge (a fresh trace refuses them; in a DEM the contacts keep centres apart).
struct ConnectivityCertificate {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::size_t searches = 0, reuses = 0;  // how often the search ran and was spared
};
// A certificate to try, from pairs of disks the caller already knows to be near (a DEM's contact
// candidates, disk indices < n): a spanning forest of them. A trace trusts it only where every edge is an
// overlap at its own inflation and there are n - 1 of them, else it searches; so the first trace of a DEM
// packing in contact spares its search too (at 1e4 disks, 1 ms of a 1.9 ms first update).
ConnectivityCertificate connectivity_certificate_from_pairs(std::size_t n, const std::uint32_t* first, const std::uint32_t* second,
                                                            std::size_t pairs);

// What a DEM carries between skin updates of one packing that moves (dem/models/pressure_model.cpp): the
// connectivity certificate, and the last fresh walk with a displacement under which a bound proves that
// every one of its choices would be made again (analytic/skin_walk_certificate.hpp). While no disk is
// further than that from where that walk saw it, and the radii, R_s and the scale are the same, the
// topology is carried over, turned to begin where a fresh walk begins, and only evaluated: the skin of a
// fresh trace, to the last bit, without the walk.
struct CarriedSkin {
  ConnectivityCertificate connectivity;
  Packing seen;                        // the scaled disks of the last fresh walk (empty: nothing to carry)
  double factor = 0, skin_radius = 0;  // its scale (mm per length) and R_s in those lengths
  double holds_within = 0;             // the displacement, in those lengths
  SkinTopology topology;
  std::size_t fresh_walks = 0, carried_walks = 0;
  // A fresh walk that records its bounds costs about a quarter more. Where a recorded walk was never
  // carried (no bound, or the packing moves further than it between updates), the next 1, 2, 4 .. 32
  // fresh walks record none; one carried update ends that.
  std::size_t recorded_walks = 0, carried_since_record = 0, records_to_skip = 0, record_backoff = 0;
  bool last_walk_recorded = false;
  Packing scratch;  // the scaled copy's storage, kept between updates
  // The last evaluation, for its length on demand (skin_length_of_last): its topology, R_s and scale;
  // scratch holds its disks. False until an evaluation has finished.
  SkinTopology evaluated;
  double evaluated_radius = 0, evaluated_factor = 0;
  bool has_evaluated = false;
};

// Throws InputError for: no disks, a non-finite or non-positive value, two disks at the same centre,
// a non-positive or non-finite R_s, and inflated disks that are not one connected cluster (naming the
// narrowest gap that breaks it and the R_s that would close it).
SkinTopology trace_skin(const Packing& disks, double skin_radius, ConnectivityCertificate* certificate = nullptr);

// gap_radius[k] is R_s of the gap after visit k (empty: uniform `skin_radius`). Throws InputError when a
// gap is wider than twice its radius or a covered angle would not be positive.
Skin evaluate_skin(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                   const std::vector<double>& gap_radius = {});

// trace_skin + evaluate_skin at a uniform radius.
Skin compute_skin(const Packing& disks, double skin_radius, double pressure, ConnectivityCertificate* certificate = nullptr);
// The same skin, bit for bit, with the walk carried over from the last call while it provably holds.
Skin compute_skin(const Packing& disks, double skin_radius, double pressure, CarriedSkin& carried);

// What a DEM applies: the prestress on each edge particle and the skin's length, the same bits as
// compute_skin's, without the outline's points, skin arcs and area (their sines and their stores).
// SkinLength::on_demand leaves out the length and the covered angles (perimeter NaN, alpha 0): the
// arctangents they take were a quarter of a DEM's update, and a DEM applies only the forces.
// skin_length_of_last(carried) then gives the length, the same bits as the perimeter would have been.
enum class SkinLength { with_prestress, on_demand };
struct SkinPrestress {
  std::vector<ParticlePrestress> edge_particles;  // sorted by particle index
  double perimeter = 0;                           // mm (NaN for SkinLength::on_demand)
};
SkinPrestress compute_skin_prestress(const Packing& disks, double skin_radius, double pressure, CarriedSkin& carried,
                                     SkinLength length = SkinLength::with_prestress);
// The perimeter (mm) of the skin that the last compute_skin_prestress or compute_skin with `carried`
// evaluated, from the disks it kept; std::logic_error where none finished.
double skin_length_of_last(const CarriedSkin& carried);

// A DEM's particles as the skin's disks, read where they are: disk k is centre[i] with radius radius[i] +
// inflation, i = members[k] (or k where members is null). A carried update then passes over the
// particles once, with no copy of them first; the result is the Packing overload's on the same disks.
struct DiskView {
  const Vec2* centre = nullptr;          // mm
  const double* radius = nullptr;        // mm
  double inflation = 0;                  // mm, added to every radius
  const std::size_t* members = nullptr;  // disk k's index into centre and radius; null: k itself
  std::size_t count = 0;
  std::size_t size() const { return count; }
  Disk operator[](std::size_t k) const {
    const std::size_t i = members ? members[k] : k;
    return {centre[i], radius[i] + inflation};
  }
  Packing packing() const;  // every disk, copied
};
SkinPrestress compute_skin_prestress(const DiskView& disks, double skin_radius, double pressure, CarriedSkin& carried,
                                     SkinLength length = SkinLength::with_prestress);

// The skin's outline as circular arcs, in order from the first covered arc: each covered arc
// (counter-clockwise about its particle, positive sweep) followed by its skin arc (clockwise about the
// probe centre, negative sweep).
struct OutlineArc {
  Vec2 centre;
  double radius = 0, from = 0, sweep = 0;  // mm, rad, rad
  double length() const { return radius * std::fabs(sweep); }
  Vec2 at_length(double s) const { return centre + radius * unit_at_angle(from + std::copysign(s / radius, sweep)); }
};
std::vector<OutlineArc> skin_outline_arcs(const Skin& skin, const Packing& disks);
// The skin as a closed polyline (mm) for drawing: every covered arc and skin arc sampled at about one
// point per 3 degrees (at least 2 per arc); a skin arc of more than 1e6 times the mean particle radius
// is drawn as its chord.
std::vector<Vec2> skin_outline(const Skin& skin, const Packing& disks);

// Perimeter of the skin at a uniform R_s (mm), re-tracing the topology: L(R_s) is continuous and
// decreasing, from the tight wrap (R_s -> 0) to the convex hull (R_s -> infinity).
double skin_length(const Packing& disks, double skin_radius);

}  // namespace vac
