#pragma once
// The skin of any disk packing (the paper's Atmospheric Pressure Model): what a skin is. The functions
// that find it are skin/compute.hpp's; the outline for drawing, skin/outline.hpp's.
//
// Geometry (docs/physics.md): inflate every disk by R_s; the outer boundary of the union of the inflated
// disks is the path of a rolling probe of radius R_s. Its vertices are the centres of the skin arcs,
// its arcs map back to the covered arcs of the edge particles. The boundary is traced counter-clockwise
// (packing on the left). Internal voids are never reached. A particle may be visited several times
// (several covered arcs) where the outline is concave.
//
// Two stages: trace_skin() finds the cyclic sequence of edge visits at a uniform R_s; evaluate_skin()
// turns a sequence and one radius per gap (uniform, or per-gap values) into arcs, forces, length, area.
#include <cstddef>
#include <vector>

#include "analytic/prestress_kernels.hpp"
#include "core/disk.hpp"

namespace vac {

// The cyclic order of edge visits: visit k is particle `particle[k]`; a skin arc (a "gap") joins visit
// k to visit k+1 (mod n). One disk alone: one visit, no gap, fully covered.
struct SkinTopology {
  std::vector<std::size_t> particle;
  std::size_t gap_count() const { return particle.size() > 1 ? particle.size() : 0; }
};

struct CoveredArc {
  std::size_t particle = 0;
  double theta_start = 0;       // rad, counter-clockwise from here ...
  double alpha = 0;             // ... through the covered angle (rad)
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
  double alpha = 0;   // rad, summed over its covered arcs
  Vec2 direct;        // N/mm
  Vec2 skin;          // N/mm, both skin forces of every covered arc
  Vec2 total;         // N/mm
  double torque = 0;  // N mm/mm about its centre
};

struct Skin {
  SkinTopology topology;
  std::vector<CoveredArc> covered;                // one per visit, in order
  std::vector<SkinArc> arcs;                      // arcs[k] joins covered[k] to covered[k+1]
  std::vector<ParticlePrestress> edge_particles;  // sorted by particle index
  double perimeter = 0;                           // mm
  double area = 0;                                // mm^2 enclosed by the skin
  double pressure = 0;                            // MPa
};

}  // namespace vac
