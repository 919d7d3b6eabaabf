#include "skin/packing_forces.hpp"

#include <string>

#include "core/concat.hpp"
#include "core/input_error.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"

namespace vac {

NetworkLaw parse_network_law(std::string_view name, std::string_view option) {
  if (name == "rigid") return NetworkLaw::rigid;
  if (name == "linear") return NetworkLaw::linear;
  if (name == "hertz") return NetworkLaw::hertz;
  throw InputError(concat(option, " = '", name, "': use rigid, linear or hertz"));
}

const char* network_law_name(NetworkLaw law) {
  switch (law) {
    case NetworkLaw::rigid:
      return "rigid";
    case NetworkLaw::linear:
      return "linear";
    case NetworkLaw::hertz:
      return "hertz";
  }
  return "?";
}

PackingForces solve_packing_forces(const Packing& disks, const std::vector<Contact>& contacts, double skin_radius,
                                   double pressure, const NetworkLawSpec& spec) {
  PackingForces out;
  out.geometry = disks;
  const std::vector<Vec2> loads = skin_prestress_loads(disks, skin_radius, pressure);
  switch (spec.law) {
    case NetworkLaw::rigid:
      out.network = solve_linear_network(disks, contacts, loads);
      break;
    case NetworkLaw::linear:
      require_positive_finite("kn", spec.kn_MPa, "MPa");
      out.network = solve_linear_network(disks, contacts, loads, std::vector<double>(contacts.size(), spec.kn_MPa));
      break;
    case NetworkLaw::hertz: {
      const HertzSolution h = solve_hertz_network(disks, contacts, skin_radius, pressure, spec.hertz);
      out.geometry = h.deformed;
      out.network = h.network;
      out.iterations = h.iterations;
      std::vector<double> tangent(contacts.size());
      for (std::size_t c = 0; c < contacts.size(); ++c) {
        const Disk& a = disks[contacts[c].i];
        const Disk& b = disks[contacts[c].j];
        const double overlap =
            a.radius + b.radius - norm(h.deformed[contacts[c].j].centre - h.deformed[contacts[c].i].centre);
        tangent[c] = hertz_tangent_stiffness(hertz_coefficient(spec.hertz, a.radius, b.radius), overlap);
      }
      for (const ContactForce& f : solve_linear_network(disks, contacts, loads, tangent).contacts)
        out.linearized.push_back(f.normal_force);
      break;
    }
  }
  return out;
}

}  // namespace vac
