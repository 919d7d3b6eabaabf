#pragma once
// The skin's computation on a packing already brought to unit scale (skin/compute.cpp does that);
// skin.hpp's functions are the public entry points.
#include <cmath>
#include <limits>
#include <vector>

#include "skin/carried_skin.hpp"
#include "skin/compute.hpp"
#include "skin/walk_certificate.hpp"

namespace vac::detail {

inline constexpr double two_pi = 2.0 * 3.14159265358979323846;

// An angle (rad) into [0, 2 pi): the walk's turns and the covered arcs it tests.
inline double wrap_positive(double angle) {
  double a = std::fmod(angle, two_pi);
  if (a < 0) a += two_pi;
  return a >= two_pi ? 0.0 : a;
}

// 4^k, the even power of two at or below the largest radius, and the packing divided by it.
double scale_factor(const Packing& disks);
double scale_factor_for(double largest_radius);
Packing scaled_packing(const Packing& disks, double factor);
void scale_into(const Packing& disks, double factor, Packing& out);  // out: disks.size() already

// The smallest radius the skin resolves, as a fraction of the packing's extent E = max |x|, |y| of a
// centre + the largest radius. Coordinates carry a rounding of up to eps E / 2 (eps = 2^-52); the skin's
// floor for R_s is 1024 such ulps (skin/compute.cpp), and a disk below it is as unresolved: which disks
// its inflated circle meets, and where, is decided by noise. At the floor a covered angle holds to about
// eps E / r = 1e-3 rad, at r = 1e-6 E to 2e-10 rad.
constexpr double smallest_resolved_fraction = 1024 * std::numeric_limits<double>::epsilon();
// Finite, positive, non-empty, and every radius at least smallest_resolved_fraction of the extent;
// returns the largest radius.
double validate_packing(const Packing& disks, double skin_radius);
// Whether the disks inflated by `inflation` form one cluster (no error for a packing that is not one:
// the length solve asks this while it searches). Disks of one centre are refused (InputError).
bool inflated_disks_connected(const Packing& disks, double inflation);
// The smallest R_s the skin of `disks` resolves (mm): 1e-12 of the smallest radius, or
// smallest_resolved_fraction of the extent, whichever is larger (skin/compute.cpp refuses a smaller one).
double smallest_resolved_skin_radius(const Packing& disks);
// `unit` (mm): what one length of `disks` stands for, for the numbers in error messages.
// `record`, when given, receives the bounds of the walk's choices (skin/walk_certificate.hpp).
SkinTopology trace_skin_unscaled(const Packing& disks, double skin_radius, double unit,
                                 ConnectivityCertificate* certificate = nullptr, WalkRecord* record = nullptr);
// How far the certificate's tree is from breaking at `inflation`: the least, over its edges, of the
// overlap of the inflated disks and of the distance of their centres (0 for a tree of another packing).
// While no two centres move apart or together by more than that, the tree holds and refuses no disk.
double connectivity_slack(const Packing& disks, const ConnectivityCertificate& certificate, double inflation);
// A carried update's one pass over the packing (skin/compute.cpp): whether every disk is valid, the
// largest radius, the scaled packing's smallest radius and reach (max |centre|), the largest squared
// displacement from `seen` (scaled), whether the radii are seen's, and the fresh walk's start disk (the
// first of those reaching furthest in +x, at `furthest`). Particles read in place without a member list
// go four at a time where the processor has AVX2 and `four_wide` (the same results; tests compare).
struct CarriedPass {
  bool valid = true, same_radii = true;
  double largest = 0, smallest = INFINITY, reach = 0, moved_squared = 0, furthest = -INFINITY;
  std::size_t start = 0;
};
CarriedPass carried_pass(const Packing& disks, const Disk* seen, double inverse);
CarriedPass carried_pass(const DiskView& disks, const Disk* seen, double inverse, bool four_wide);
// How a packing moved from the one a carried walk saw (measured in skin/compute.cpp's scaling pass).
struct CarriedMotion {
  double moved = INFINITY;  // the largest displacement of a centre, in scaled lengths
  bool same_radii = false;
  std::size_t start = 0;  // the disk reaching furthest in +x (the first of equals): a fresh walk's start
};
// The topology of a fresh trace_skin_unscaled(disks, skin_radius), from `carried` without a walk, when its
// bound holds (skin/carried_skin.hpp); false when a fresh walk is needed.
bool carry_walk(const Packing& disks, double factor, double skin_radius, const CarriedMotion& motion,
                CarriedSkinAccess::State& carried, SkinTopology& topology);
// What an evaluation computes: everything; the prestress and the perimeter (the same bits, without the
// points, skin arcs and area); or the prestress alone (without the perimeter and the covered angles alpha:
// the arctangents only the length needs, three in every visit). Each throws where the others throw.
enum class SkinOutput { outline, prestress_and_length, prestress };
Skin evaluate_skin_unscaled(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                            const std::vector<double>& gap_radius, double unit,
                            SkinOutput output = SkinOutput::outline);

}  // namespace vac::detail
