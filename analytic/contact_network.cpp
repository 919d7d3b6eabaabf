#include "analytic/contact_network.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/cell_grid.hpp"
#include "core/input_error.hpp"

namespace vac {

void require_network_range(const Packing& disks) {
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    const double size = std::max({d.radius, std::fabs(d.centre.x), std::fabs(d.centre.y)});
    if (!(d.radius >= 1e-100) || !(size <= 1e100))
      throw InputError(
          "disk " + std::to_string(i) + " (radius " + format_number(d.radius) + " mm, centre (" +
          format_number(d.centre.x) + ", " + format_number(d.centre.y) +
          ") mm) is outside the range of the network solves: radii and coordinates from 1e-100 to 1e100 mm");
  }
}

std::vector<Contact> find_contacts(const Packing& disks, double tolerance) {
  require_network_range(disks);
  double r_max = 0;
  std::vector<Vec2> centres(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) r_max = std::max(r_max, disks[i].radius), centres[i] = disks[i].centre;
  std::vector<Contact> contacts;
  if (disks.empty()) return contacts;
  const CellGrid grid(centres, 2 * r_max * (1 + tolerance));
  for (std::size_t i = 0; i < disks.size(); ++i)
    grid.for_each_near(disks[i].centre, [&](std::size_t j) {
      if (j <= i) return;
      if (norm(disks[j].centre - disks[i].centre) <= (disks[i].radius + disks[j].radius) * (1 + tolerance))
        contacts.push_back({i, j});
    });
  std::sort(contacts.begin(), contacts.end(),
            [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return contacts;
}

}  // namespace vac
