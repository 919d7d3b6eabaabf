#pragma once
// One renderer for the figures of a packing in the paper's style (Figs. 4-7), shared by `skin`,
// `packing`, `simulate` and the bending snapshots, so the three look alike:
//   - particles as grey circles; a support (x and y held) darker, on a ground triangle; a roller (one
//     direction held) with a guide on the held side; a rotation lock as a square at the centre; a bead
//     chain's beads in the membrane's colour (they are held in rotation only to keep them from spinning);
//   - contact lines between centres, width and colour by F_n on one scale, with a colour bar in N/mm whose
//     ends read the smallest and largest force; forces within uniform_force_width of the largest are one
//     colour and width, and the legend says they are equal;
//     a contact that would have to pull (a truss's tension) dashed red, an opened one (contact lost
//     since the reference state) marked by a dotted line and a cross;
//   - the skin outline in black; a bead chain as its segments in orange, width by tension;
//   - prestress as arrows: direct forces (eq. 2) red, through the centre; skin forces (eq. 1) blue, at
//     the inflection points; one scale for both, with a scale arrow;
//   - point loads and support reactions as arrows (dark green, purple), on a scale of their own.
//   - a length scale bar; each arrow kind's key carries its scale arrow.
// Displacements can be magnified against a reference state (bending snapshots). Whatever is not finite
// (a run that blew up) is left out and counted in the legend: any figure renders.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/disk.hpp"
#include "dem/snapshot.hpp"
#include "skin/compute.hpp"

namespace vac::output {

// Contact forces whose spread is within this fraction of the largest are drawn alike: a colour bar
// cannot show less (8 stops over 260 px), and differences of round-off would read as real ones.
constexpr double uniform_force_width = 1e-3;
// Above this many particles the network is drawn as pixels (output/network_raster.hpp), the legend as
// vectors, and the figure says so: a vector drawing grows 134 bytes a particle (134 MB for 1e6).
constexpr std::size_t max_vector_particles = 20000;

struct NetworkArrow {
  Vec2 at;     // mm
  Vec2 force;  // N/mm
};

struct NetworkContact {
  std::size_t i = 0, j = 0;
  double force = 0;  // N/mm, compression positive
  bool tension = false;
};

struct NetworkFigure {
  std::string title;
  Packing particles;
  std::vector<NetworkContact> contacts;
  std::vector<std::pair<std::size_t, std::size_t>> opened;
  std::vector<std::vector<Vec2>> outline;  // polylines (mm)
  std::vector<Vec2> membrane;              // a bead chain's bead centres (mm), closed ...
  std::vector<double> membrane_tension;    // ... and the tension of each segment k -> k+1 (N/mm)
  std::vector<NetworkArrow> direct, skin, loads, reactions;
  std::vector<std::uint8_t> held;              // per particle: dem::Constraint flags (1 x, 2 y, 4 rotation)
  std::size_t bead_first = 0, bead_count = 0;  // a bead chain's beads among the particles
  bool numbers = false;                        // label every particle with its index (the generators' numbering)
  std::string force_unit = "N/mm";             // of the contact forces and arrows: "N" for a 3D scene's
};

void render_network_svg(const NetworkFigure& figure, std::ostream& out);
void write_network_svg(const std::filesystem::path& file, const NetworkFigure& figure);

// The skin of `disks` as the figure draws it: the outline (covered and skin arcs, sampled) and the
// direct and skin forces of every covered arc.
void add_skin(NetworkFigure& figure, const Skin& skin, const Packing& disks);

// A Snapshot as a figure: its contacts, and every Model's figures that have a drawing: the skin
// (recomputed on the snapshot from the reported skin radius and pressure, on the particles the skin
// encloses), point loads, reactions and held particles. With `reference`, displacements from it are
// multiplied by `magnification`, and contacts of the reference that are gone are marked opened.
NetworkFigure network_of(const dem::Snapshot& s, const std::string& title, const dem::Snapshot* reference = nullptr,
                         double magnification = 1.0);

}  // namespace vac::output
