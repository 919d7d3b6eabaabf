#pragma once
// The skin's computation on a packing already brought to unit scale (analytic/skin_scale.cpp does that);
// skin.hpp's functions are the public entry points.
#include <vector>

#include "analytic/skin.hpp"
#include "analytic/skin_walk_certificate.hpp"

namespace vac::detail {

// 4^k, the even power of two at or below the largest radius, and the packing divided by it.
double scale_factor(const Packing& disks);
Packing scaled_packing(const Packing& disks, double factor);

void validate_packing(const Packing& disks, double skin_radius);  // finite, positive, non-empty
// `unit` (mm): what one length of `disks` stands for, for the numbers in error messages.
// `record`, when given, receives the bounds of the walk's choices (skin_walk_certificate.hpp).
SkinTopology trace_skin_unscaled(const Packing& disks, double skin_radius, double unit,
                                 ConnectivityCertificate* certificate = nullptr, WalkRecord* record = nullptr);
// Whether the certificate's tree still joins every disk at `inflation` (then they are one cluster there).
bool connectivity_holds(const Packing& disks, const ConnectivityCertificate& certificate, double inflation);
// The topology of a fresh trace_skin_unscaled(disks, skin_radius), from `carried` without a walk, when its
// bound holds (skin.hpp's CarriedSkin); false when a fresh walk is needed.
bool carry_walk(const Packing& disks, double factor, double skin_radius, double r_max, CarriedSkin& carried,
                SkinTopology& topology);
Skin evaluate_skin_unscaled(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                            const std::vector<double>& gap_radius, double unit);

}  // namespace vac::detail
