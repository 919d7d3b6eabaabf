#pragma once
// A 3D scene's contact network as a figure a person can read without ParaView: every sphere, contact,
// point load and reaction projected on a plane of the user's choice ([output] projection = "xy", "xz"
// or "yz"), drawn by the 2D renderer (output/network_figure.hpp): spheres as their outlines, contacts
// between centres with width and colour by F_n on one scale (N), holds of the plane's two axes as in 2D.
// Spheres behind each other overlap in the drawing; the title names the plane.
#include <string>
#include <string_view>

#include "dem/snapshot.hpp"
#include "output/network_figure.hpp"

namespace vac::output {

// `plane`: two distinct letters of "xyz", the first the drawing's horizontal axis.
NetworkFigure projected_network_of(const dem::Snapshot& s, const std::string& title, std::string_view plane);

}  // namespace vac::output
