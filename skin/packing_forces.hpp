#pragma once
// The contact forces of a packing under its skin's prestress at a uniform R_s, by the law a user picks:
// "rigid" (equal axial stiffness on the undeformed geometry), "linear" (springs k_n on it) or "hertz"
// (the static state on the deformed geometry, plus the network linearised at that state on the
// undeformed geometry, which equals the linear solve where the packing is statically determinate).
// `vacuumatics packing` and the Python module's truss() both call it.
#include <string_view>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/truss_solve.hpp"

namespace vac {

enum class NetworkLaw { rigid, linear, hertz };
// InputError naming `option` for anything but rigid, linear or hertz.
NetworkLaw parse_network_law(std::string_view name, std::string_view option);
const char* network_law_name(NetworkLaw law);

struct NetworkLawSpec {
  NetworkLaw law = NetworkLaw::rigid;
  double kn_MPa = 1e4;    // linear: N/mm per mm of overlap
  HertzContactLaw hertz;  // hertz
};

struct PackingForces {
  Packing geometry;  // undeformed, or the Hertz static state (mm)
  NetworkSolution network;
  std::vector<double> linearized;  // hertz only: F_n of the linearised network (N/mm), per contact
  int iterations = 0;              // hertz only: Newton steps
};

PackingForces solve_packing_forces(const Packing& disks, const std::vector<Contact>& contacts, double skin_radius,
                                   double pressure, const NetworkLawSpec& law);

}  // namespace vac
