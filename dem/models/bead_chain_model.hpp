#pragma once
// The bead-chain membrane: a physical skin, the remedy the paper names for the APM's imaginary one. A
// closed chain of beads (disks of radius r_b, held in rotation) joined by springs, with the vacuum acting
// on the polygon of bead centres; the beads touch the particles through the scene's contact law with
// their own friction (skin_friction).
//
// Per segment k, bead k to bead k+1 (counter-clockwise, the packing on the left), d = x_k+1 - x_k:
//  - axial spring, tension only (a membrane wrinkles rather than carry compression):
//    T_k = EA (|d| / l0_k - 1) where positive, l0_k = rest_length_fraction x the layout's |d|;
//  - pressure, the 2D form of p A n / 3 on a triangle's vertices: P_v |d| n on the segment, n the inward
//    normal (d turned by +90 degrees), half on each end bead. A closed chain's pressure forces sum to
//    P_v rot90(sum d) = 0;
//  - bending (optional), per bead: the energy B / (2 l) theta^2 of the turn theta between its two
//    segments (rest: straight), l the mean rest length of the two; forces -dE/dx, which sum to zero.
//
// Time step: a free chain's fastest mode moves neighbouring beads in opposition: omega^2 = 4 k_a / m for
// the springs (k_a = EA / l0) and 16 (B / l) / (m l^2) for bending (the turn at each bead is 4 u / l for
// an alternating displacement u); both are linear, so the bound before the run holds throughout.
//
// Leakage: a particle whose centre leaves the polygon of bead centres has escaped; the run stops naming
// the step, the particle and the nearest segment. Checked after every step (O(beads + particles)).
//
// Scene entry: type = "bead_chain" (docs/scenes.md lists the keys with units and defaults).
#include <optional>
#include <string>
#include <vector>

#include "dem/model.hpp"
#include "dem/models/bead_chain_layout.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

enum class BeadMass { physical, quasi_static };

struct BeadChainSpec final : ModelSpec {
  double pressure_MPa = 0.1;
  double bead_radius_mm = 0;
  std::optional<double> bead_spacing_mm;  // generated layout: the largest spacing; default 2 r_b (touching)
  double skin_radius_mm = 50;             // generated layout: the skin radius of the bead line
  std::vector<Vec2> explicit_beads;       // beads_csv (mm); empty: generated
  std::string beads_source;               // the CSV, for messages
  double axial_stiffness_N_per_mm = 0;    // EA per mm of depth
  double rest_length_fraction = 1;
  double bending_stiffness_N_mm2_per_mm = 0;
  double skin_friction = 0;
  double areal_density_kg_per_m2 = 1.0;
  BeadMass mass = BeadMass::physical;
  std::vector<std::size_t> members;  // the enclosed particles; empty: all

  const char* type() const override { return "bead_chain"; }
  std::optional<double> vacuum_pressure_MPa() const override { return pressure_MPa; }
  ModelTraits traits() const override { return {.skin = true}; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override;
  double spacing() const { return bead_spacing_mm.value_or(2 * bead_radius_mm); }
};

// The keys of a bead chain in a scene's [[models]] entry or a bending scene's [skin] table.
inline constexpr std::string_view bead_chain_keys[] = {"pressure_MPa",
                                                       "bead_radius_mm",
                                                       "bead_spacing_mm",
                                                       "skin_radius_mm",
                                                       "skin_radius_fraction",
                                                       "beads_csv",
                                                       "axial_stiffness_N_per_mm",
                                                       "rest_length_fraction",
                                                       "bending_stiffness_N_mm2_per_mm",
                                                       "skin_friction",
                                                       "areal_density_kg_per_m2",
                                                       "bead_mass"};
// Reads those keys (the caller checks which keys the table may hold).
// `mean_particle_radius_mm` and `default_radius_fraction`: the layout's skin radius, as read_skin_radius.
std::shared_ptr<BeadChainSpec> read_bead_chain(const io::TomlTable& table, double mean_particle_radius_mm,
                                               double default_radius_fraction = 1.0);
std::shared_ptr<const ModelSpec> read_bead_chain_model(const io::TomlTable& entry, const SceneSpec& scene);

// The chain as create() lays it out, before the run: bead centres and rest lengths.
struct BeadChainLayout {
  std::vector<std::size_t> members;              // the enclosed particles (the spec's, or all the scene's)
  std::vector<Vec2> beads;                       // mm, counter-clockwise
  std::vector<double> rest_length;               // mm, segment k joins bead k to bead k+1 (mod n)
  double bead_mass = 0, physical_bead_mass = 0;  // t per mm of depth
  std::size_t joined_neighbours = 1;
};
// InputError naming the key for a chain whose spacing breaks the rule (bead_chain_layout.hpp), a chain
// that does not enclose a member particle, or a packing the bead line cannot close around.
BeadChainLayout lay_out_bead_chain(const BeadChainSpec& spec, const SceneSpec& scene);

class BeadChainModel final : public Model {
public:
  BeadChainModel(const BeadChainSpec& spec, BeadChainLayout layout);
  const char* name() const override { return "bead_chain"; }
  void add_bodies(World& world) override;
  void add_forces(World& world) override;
  double force_scale(const World& world) const override;
  double critical_time_step(const World& world, double load_scale) const override;
  double current_critical_time_step(const World& world) const override;
  void check_health(const World& world, const RunControls& controls) const override;
  void report(ModelFigures& figures, const World& world) const override;
  void save(StateWriter& out) const override;
  void restore(StateReader& in, const World& world) override;

private:
  std::vector<Vec2> bead_positions(const World& w) const;
  double pressure_, bead_radius_, axial_stiffness_, bending_stiffness_, friction_, skin_radius_;
  BeadChainLayout layout_;
  std::size_t first_ = 0;
  std::vector<double> tension_;   // N/mm per segment, of the last evaluation
  mutable PolygonStrips inside_;  // the leakage check's strips, rebuilt after every step
};

}  // namespace vac::dem
