#include "analytic/contact_network.hpp"

#include <algorithm>

#include "analytic/cell_grid.hpp"

namespace vac {

std::vector<Contact> find_contacts(const Packing& disks, double tolerance) {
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
  std::sort(contacts.begin(), contacts.end(), [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return contacts;
}

}  // namespace vac
