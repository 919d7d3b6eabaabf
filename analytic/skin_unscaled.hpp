#pragma once
// The skin's computation on a packing already brought to unit scale (analytic/skin_scale.cpp does that);
// skin.hpp's functions are the public entry points.
#include <vector>

#include "analytic/skin.hpp"

namespace vac::detail {

// 4^k, the even power of two at or below the largest radius, and the packing divided by it.
double scale_factor(const Packing& disks);
Packing scaled_packing(const Packing& disks, double factor);

void validate_packing(const Packing& disks, double skin_radius);  // finite, positive, non-empty
// `unit` (mm): what one length of `disks` stands for, for the numbers in error messages.
SkinTopology trace_skin_unscaled(const Packing& disks, double skin_radius, double unit,
                                 ConnectivityCertificate* certificate = nullptr);
Skin evaluate_skin_unscaled(const Packing& disks, const SkinTopology& topology, double skin_radius, double pressure,
                            const std::vector<double>& gap_radius, double unit);

}  // namespace vac::detail
