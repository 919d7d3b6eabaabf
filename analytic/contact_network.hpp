#pragma once
// The contact network of a packing: pairs of disks that touch or overlap, within a stated tolerance.
#include <cstddef>
#include <vector>

#include "core/disk.hpp"

namespace vac {

struct Contact {
  std::size_t i = 0, j = 0;  // i < j
};

// Disks i, j are in contact when d_ij <= (r_i + r_j)(1 + relative_gap_tolerance). The default 1e-9
// accepts the rounding of generated lattice coordinates (about 1e-16 relative) with a wide margin,
// while a real gap of a micrometre in a 50 mm packing (2e-8) still counts as no contact.
std::vector<Contact> find_contacts(const Packing& disks, double relative_gap_tolerance = 1e-9);

// The network solves (contacts, truss, Hertz, supported) work in mm with plain sums of squares: radii
// and coordinates from 1e-100 to 1e100 mm keep every square in range. Throws InputError outside it,
// naming the disk. (The skin, skin/skin.hpp, is scale-free and takes any finite size.)
void require_network_range(const Packing& disks);

}  // namespace vac
