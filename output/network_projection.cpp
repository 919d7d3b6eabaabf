#include "output/network_projection.hpp"

#include "core/input_error.hpp"
#include "dem/figure_keys.hpp"
#include "dem/particle_state.hpp"

namespace vac::output {
namespace {

double component(Vec3 v, char axis) { return axis == 'x' ? v.x : axis == 'y' ? v.y : v.z; }
std::uint8_t hold_of(char axis) { return axis == 'x' ? dem::hold_x : axis == 'y' ? dem::hold_y : dem::hold_z; }

}  // namespace

NetworkFigure projected_network_of(const dem::Snapshot& s, const std::string& title, std::string_view plane) {
  if (s.dimension != 3) throw InputError("projected_network_of: the snapshot is of a 2D scene");
  if (plane.size() != 2 || plane[0] == plane[1] || std::string_view("xyz").find(plane[0]) == std::string_view::npos ||
      std::string_view("xyz").find(plane[1]) == std::string_view::npos)
    throw InputError("projection \"" + std::string(plane) + "\" is not a plane of two axes (xy, xz or yz)");
  const char a = plane[0], b = plane[1];
  const auto on_plane = [&](Vec3 v) { return Vec2{component(v, a), component(v, b)}; };
  NetworkFigure f;
  // Appended piece by piece (GCC 12's -Wrestrict false positive on a chain of string concatenations).
  f.title = title;
  f.title += " (projected on the ";
  f.title += a;
  f.title += '-';
  f.title += b;
  f.title += " plane)";
  f.force_unit.assign(1, 'N');  // (not = "N": GCC 12 warns of a false overlap in the inlined copy)
  for (std::size_t i = 0; i < s.size(); ++i) f.particles.push_back({on_plane(s.spatial.position[i]), s.radius[i]});
  for (const dem::SnapshotContact& c : s.contacts) f.contacts.push_back({c.i, c.j, c.normal_force, false});
  // The renderer's flags are those of a 2D body: 1 its horizontal axis held, 2 its vertical, 4 rotation.
  for (std::size_t i = 0; i < s.held.size(); ++i) {
    const std::uint8_t h = s.held[i];
    f.held.push_back(static_cast<std::uint8_t>((h & hold_of(a) ? dem::hold_x : 0) | (h & hold_of(b) ? dem::hold_y : 0) |
                                               (h & dem::hold_rotation)));
  }
  const std::vector<Vec3> loads = s.particle_vector_sum_3d(dem::figure::point_load_N),
                          reactions = s.particle_vector_sum_3d(dem::figure::reaction_N);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2 at = on_plane(s.spatial.position[i]);
    if (norm(on_plane(loads[i])) > 0) f.loads.push_back({at, on_plane(loads[i])});
    if (norm(on_plane(reactions[i])) > 0) f.reactions.push_back({at, on_plane(reactions[i])});
  }
  return f;
}

}  // namespace vac::output
