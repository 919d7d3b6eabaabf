#pragma once
// Bending of a vacuumatic beam, an experiment run over an engine: a simply supported, hex-packed beam
// under vacuum, loaded at midspan (three-point) or at the thirds (four-point), quasi-statically: every
// load level is relaxed to equilibrium before the next. Load control gives the curve up to the peak;
// displacement control (the loaded particles held and moved) follows it past the peak.
//
// The protocol builds a scene spec (bending_scene_spec) and drives it through the Engine interface:
// "load_factor" for load control, held and placed particles for displacement control. It reads only
// Snapshots, so it runs on any engine.
//
// Supports: two fixed disks of the particle radius under the bottom end particles. Their contacts are
// frictionless unless the material has friction, so they act as rollers; the skin encloses the beam
// only, not the supports. Particles: the beam (row by row, beam_packing's numbering), then the left and
// the right support disk.
//
// Deflection: the drop of the bottom particle at midspan relative to the chord through the two bottom
// end particles (above the supports), from the state under vacuum alone. Rigid motion of the beam
// onto its supports therefore does not count.
//
// Effective flexural rigidity, Euler-Bernoulli, no Timoshenko shear term (so shear compliance is
// lumped into it): three-point delta = F L^3 / (48 EI); four-point (loads F/2 at L/3 and 2L/3)
// delta = 23 F L^3 / (1296 EI). EI from the slope through the origin of the first two levels whose load
// the relaxation resolves (at least 100 x tolerance x the mean contact force under vacuum).
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analytic/packing_generators.hpp"
#include "dem/engine.hpp"
#include "dem/material.hpp"
#include "dem/models/bead_chain_model.hpp"
#include "dem/skin_spec.hpp"

namespace vac::protocols {

enum class BeamLoading { three_point, four_point };
enum class BeamControl { load, displacement };

struct BeamBendingSpec {
  std::size_t rows = 4, columns = 40;
  double radius_mm = 50;
  RowOffset offset = RowOffset::shift_odd_rows;
  dem::MaterialSpec material;
  dem::SkinSpec skin;
  // skin_mode = "bead_chain": the membrane instead of the APM's skin (its members become the beam, and
  // the supports sit 2 r_b lower, the membrane between them and the beam).
  std::shared_ptr<const dem::BeadChainSpec> bead_chain;
  BeamLoading loading = BeamLoading::three_point;
  BeamControl control = BeamControl::load;
  std::vector<double> levels;           // total load F (N/mm) or midspan displacement (mm), increasing
  std::vector<double> snapshot_levels;  // levels at which the network is kept for figures
  dem::RunControls relax;               // relaxation controls of every level
  double snapshot_magnification = 1;    // displacements from the vacuum state, drawn this many times larger
  double peak_tolerance = 0.01;         // load control: the peak's bracket is bisected to this fraction of it
  // The first opening is bisected likewise, between the last level with every initial contact closed and
  // the first with one open, to this fraction of the opening load (of the level value: load or displacement).
  double opening_tolerance = 0.01;
  std::string engine = "native";

  // R_s of the skin in use (mm): the bead chain's layout radius, or the APM skin's.
  double skin_radius_mm() const { return bead_chain ? bead_chain->skin_radius_mm : skin.skin_radius_mm; }
};

struct ContactOpening {
  std::size_t i = 0, j = 0;
  Vec2 midpoint;              // mm
  bool tensile_side = false;  // below mid-height (bottom fibres are in tension under a downward load)
};

struct BeamSnapshot {
  double level = 0;
  dem::Snapshot state;
};

struct BeamBendingResult {
  double span_mm = 0, height_mm = 0;
  std::vector<double> load, deflection;   // N/mm, mm; first entry: vacuum only
  std::vector<std::uint64_t> steps;       // relaxation steps of each level
  double flexural_rigidity = 0;           // EI, N mm^2 per mm of depth; NaN when no level's load is resolved
  double linearity = 0;                   // (delta_2 / F_2) / (delta_1 / F_1) - 1 over the slope levels
  double resolved_load = 0;               // N/mm, the smallest load the relaxation measures to 1 %
  std::vector<std::size_t> slope_levels;  // the levels (indices into load) EI and linearity come from
  // The first opening: the smallest load found with an initial contact of the beam open, bisected to
  // opening_tolerance; every load below opening_lower kept every contact closed. With it, the contacts
  // open at first_opening_load (where, and on which side).
  std::optional<double> first_opening_load;    // N/mm (the bracket's upper end)
  double opening_lower = NAN;                  // N/mm, the bracket's lower end
  std::vector<ContactOpening> first_openings;  // the contacts open at first_opening_load
  std::vector<BeamSnapshot> snapshots;
  dem::Snapshot vacuum_state;  // under vacuum alone (level 0): the reference of displacements and openings
  std::vector<double> skin_lengths, skin_radii;  // at every prestress update (mm)
  double seconds = 0;
  // Load control: the first level that found no equilibrium (past the peak load), 0 if none, and the
  // peak load bisected between the last level that relaxed and that one, to peak_tolerance of the peak.
  std::size_t unstable_level = 0;
  double peak_lower = NAN, peak_upper = NAN;  // N/mm: relaxed at peak_lower, no equilibrium at peak_upper
  bool interrupted = false;                   // stopped on request: the levels done are kept
};

// Where the protocol loads and measures its beam, from the spec alone.
struct BeamLayout {
  Packing beam;                         // the beam's particles
  std::size_t left = 0, right = 0;      // bottom end particles, over the supports
  std::vector<std::size_t> bottom_mid;  // the bottom particle(s) at midspan (deflection; one is held in x)
  std::vector<std::size_t> loaded;      // the top particles that carry the load
  double span_mm = 0, height_mm = 0, x_mid = 0, y_mid = 0;
};
BeamLayout beam_layout(const BeamBendingSpec& spec);

// The scene the protocol runs: the beam and two support disks, the contact Model of the material, the
// skin around the beam, unit point loads (total 1 N/mm, factor 0) and the supports. Throws InputError
// for a beam it cannot build (fewer than 2 rows or 3 columns, no levels, levels not increasing).
dem::SceneSpec bending_scene_spec(const BeamBendingSpec& spec, const std::string& name = "beam_bending");

// `stop_requested` (may be empty) is asked after every step; when it answers true the run stops there,
// keeps the levels done and marks the result interrupted.
BeamBendingResult run_beam_bending(
    const BeamBendingSpec& spec,
    const std::function<void(std::size_t level, const dem::RunProgress&)>& on_progress = {},
    const std::function<bool()>& stop_requested = {});

}  // namespace vac::protocols
