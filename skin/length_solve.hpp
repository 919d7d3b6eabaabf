#pragma once
// Skin radii from the skin's length: an inextensible skin of given length L (HADES keeps L fixed), and
// an elastic skin of axial stiffness EA and rest length L0 (the loop the paper called too complex).
// Both are 1D root finds of the decreasing function L(R_s), by GSL's Brent solver on log R_s.
#include "core/disk.hpp"

namespace vac {

struct SkinRadiusSolution {
  double skin_radius = 0;  // mm
  double length = 0;       // mm, L at that radius
  int iterations = 0;
};

// The range of L over R_s: the tight wrap (smallest R_s that closes the packing, or 1e-9 r_min for a
// touching packing) and the convex-hull limit (R_s = 1e12 r_max).
struct SkinLengthRange {
  double smallest_radius = 0, largest_radius = 0;  // mm
  double tight_wrap_length = 0, hull_length = 0;   // mm
};
SkinLengthRange skin_length_range(const Packing& disks);

// L(R_s) = target_length, to 1e-12 relative in R_s (or in L where L is flat in R_s). Throws InputError,
// stating the range, when the target lies below the hull limit or above the tight wrap.
SkinRadiusSolution skin_radius_for_length(const Packing& disks, double target_length);

// T = EA (L(R_s) - L0) / L0 = R_s P_v. EA in N/mm per mm of depth (i.e. N/mm), L0 in mm. Throws
// InputError when the skin is slack at the tight wrap (L0 >= its length: no tension, no prestress).
SkinRadiusSolution skin_radius_for_elastic_skin(const Packing& disks, double axial_stiffness, double rest_length,
                                                double pressure);

// The same two solves started from a nearby radius (the DEM's previous update): the bracket grows from
// `guess` by factors of 2 until the sign changes, so no range search over all R_s is needed.
SkinRadiusSolution skin_radius_for_length_near(const Packing& disks, double target_length, double guess);
SkinRadiusSolution skin_radius_for_elastic_skin_near(const Packing& disks, double axial_stiffness, double rest_length,
                                                     double pressure, double guess);

}  // namespace vac
