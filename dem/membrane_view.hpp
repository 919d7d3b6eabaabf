#pragma once
// A bead chain's membrane as its Model reports it in a Snapshot (dem/models/bead_chain_model.hpp): the
// one reader of those figures, for the outputs, the drawing and the checks.
#include <cstddef>
#include <optional>
#include <vector>

#include "dem/figure_keys.hpp"
#include "dem/snapshot.hpp"

namespace vac::dem {

struct MembraneView {
  std::vector<Vec2> beads;                           // mm, counter-clockwise
  std::vector<double> tension, length, rest_length;  // per segment k (bead k to k+1): N/mm, mm, mm
  std::size_t first = 0;                             // the body index of bead 0
  double pressure = 0, bead_radius = 0;              // MPa, mm
  double total_length = 0;                           // mm
};

// nullopt: the Snapshot has no bead chain.
inline std::optional<MembraneView> membrane_view(const Snapshot& s) {
  const ModelFigures* f = s.model("bead_chain");
  if (!f) return std::nullopt;
  MembraneView m;
  for (const auto& [name, line] : f->polylines)
    if (name == figure::bead_chain_mm) m.beads = line;
  const auto* t = f->history(figure::segment_tension_N_per_mm);
  const auto* l = f->history(figure::segment_length_mm);
  const auto* l0 = f->history(figure::segment_rest_length_mm);
  if (!t || !l || !l0 || m.beads.size() < 3 || t->size() != m.beads.size() || l->size() != m.beads.size() ||
      l0->size() != m.beads.size())
    return std::nullopt;
  m.tension = *t, m.length = *l, m.rest_length = *l0;
  m.first = static_cast<std::size_t>(f->scalar(figure::first_bead).value_or(0));
  m.pressure = f->scalar(figure::pressure_MPa).value_or(0);
  m.bead_radius = f->scalar(figure::bead_radius_mm).value_or(0);
  m.total_length = f->scalar(figure::membrane_length_mm).value_or(0);
  return m;
}

}  // namespace vac::dem
