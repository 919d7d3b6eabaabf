#pragma once
// One renderer for the figures of a packing in the paper's style (Figs. 4-7), shared by `skin`,
// `packing`, `simulate` and the bending snapshots, so the three look alike:
//   - particles as grey circles, held ones (supports) hatched darker;
//   - contact lines between centres, width and colour by F_n on one scale, with a colour bar in N/mm;
//     a contact that would have to pull (a truss's tension) dashed red, an opened one (contact lost
//     since the reference state) marked by a dotted line and a cross;
//   - the skin outline in black; a bead chain as its segments in orange, width by tension;
//   - prestress as arrows: direct forces (eq. 2) red, through the centre; skin forces (eq. 1) blue, at
//     the inflection points; one scale for both, with a scale arrow;
//   - point loads and support reactions as arrows (dark green, purple), on a scale of their own.
// Displacements can be magnified against a reference state (bending snapshots).
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "analytic/disk.hpp"
#include "analytic/skin.hpp"
#include "dem/snapshot.hpp"

namespace vac::output {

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
  std::vector<bool> held;
  bool numbers = false;  // label every particle with its index (the generators' numbering)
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
