#pragma once
// Finding the skin of a packing: the walk (trace_skin), its evaluation into arcs and forces
// (evaluate_skin), both at once (compute_skin), and what a DEM applies (compute_skin_prestress). Each
// brings the packing to unit scale first, so any finite size works (skin/compute.cpp).
//
// Accuracy: angles from skin_contact_angle() (within 1e-14 rad of a 50-digit reference); the forces on
// a closed skin sum to zero, and so do their moments, to about 1e-15 of sum |F| (tests demand 1e-10).
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/disk.hpp"
#include "skin/carried_skin.hpp"
#include "skin/connectivity.hpp"
#include "skin/skin.hpp"

namespace vac {

// Throws InputError for: no disks, a non-finite or non-positive value, two disks at the same centre,
// a non-positive or non-finite R_s, and inflated disks that are not one connected cluster (naming the
// narrowest gap that breaks it and the R_s that would close it).
SkinTopology trace_skin(const Packing& disks, double skin_radius, ConnectivityCertificate* certificate = nullptr);

// gap_radius[k] is R_s of the gap after visit k (empty: uniform `skin_radius`). Throws InputError when a
// gap is wider than twice its radius or a covered angle would not be positive.
Skin evaluate_skin(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                   const std::vector<double>& gap_radius = {});

// trace_skin + evaluate_skin at a uniform radius.
Skin compute_skin(const Packing& disks, double skin_radius, double pressure,
                  ConnectivityCertificate* certificate = nullptr);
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

// Perimeter of the skin at a uniform R_s (mm), re-tracing the topology: L(R_s) is continuous and
// decreasing, from the tight wrap (R_s -> 0) to the convex hull (R_s -> infinity).
double skin_length(const Packing& disks, double skin_radius);

}  // namespace vac
