#pragma once
// The atmospheric pressure Model: the prestress of the skin (skin/skin.hpp) on the edge particles,
// recomputed every `update_interval` steps and held in between. The skin is dem/skin_spec.hpp's.
//
// Scene entry: type = "atmospheric_pressure" with the keys of read_skin. Figures: the prestress force and
// torque on every particle, the skin radius and length of the last update, and (record_history) the
// length and radius at every update.
#include <vector>

#include "dem/model.hpp"
#include "dem/skin_spec.hpp"
#include "io/toml_reader.hpp"
#include "skin/compute.hpp"

namespace vac::dem {

struct PressureModelSpec final : ModelSpec {
  SkinSpec skin;
  std::vector<std::size_t> members;  // the particles the skin encloses; empty: all
  const char* type() const override { return "atmospheric_pressure"; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override;
  std::optional<double> vacuum_pressure_MPa() const override { return skin.pressure_MPa; }
  ModelTraits traits() const override { return {.skin = true, .state_only = true}; }
};
std::shared_ptr<const ModelSpec> read_pressure_model(const io::TomlTable& entry, const SceneSpec& scene);

class PressureModel final : public Model {
public:
  // `rest_length_mm`: the elastic skin's L0, resolved against the initial packing (0 for other modes).
  PressureModel(SkinSpec skin, std::vector<std::size_t> members, double rest_length_mm);
  const char* name() const override { return "atmospheric_pressure"; }
  void add_forces(World& world) override;
  // F_v <= 2 P_v (R_p + R_s), the bound of eqs. 2 and 5 with sin(alpha/2) <= 1.
  double force_scale(const World& w) const override;
  void report(ModelFigures& figures, const World& world) const override;
  void save(StateWriter& out) const override;
  void restore(StateReader& in, const World& world) override;

  // How often the skin was recomputed and the wall time that took (s): what the APM costs a run, for
  // choosing its update interval (bench_dem's BeamSkinShare).
  struct UpdateStats {
    std::size_t updates = 0;
    double seconds = 0;
    std::size_t fresh_walks = 0, carried_walks = 0;  // of the updates at a fixed skin radius
    double fresh_seconds = 0;                        // of those that walked afresh (the first among them)
    std::size_t connectivity_searches = 0;           // of those fresh walks, the ones no certificate spared
  };
  const UpdateStats& update_stats() const { return update_stats_; }

private:
  void update(World& world);
  double length() const;  // mm, of the last update
  UpdateStats update_stats_;
  SkinSpec skin_;
  std::vector<std::size_t> members_;
  double rest_length_ = 0;
  double radius_ = 0, target_length_ = 0;  // mm, of the last update
  // The skin's length at the last update: a fixed skin without a history is evaluated without it (its
  // arctangents were a quarter of an update) and measures it from carried_ when it is asked for.
  mutable double length_ = 0;
  mutable bool length_known_ = true;
  bool updated_ = false;
  std::vector<Vec2> prestress_;  // N/mm, on every particle
  std::vector<double> torque_;   // N mm/mm
  // The particles the last update loaded (the edge particles), so that a step adds and an update clears
  // those only: the rest of the packing carries none (a tenth of the particles on a 1e4-disk beam).
  std::vector<std::size_t> loaded_;
  Packing disks_;                        // the enclosed disks, inflated: a buffer kept between updates
  std::vector<double> lengths_, radii_;  // every update, when recorded
  CarriedSkin carried_;                  // spares the walk (and the component search) while its certificate holds
};

}  // namespace vac::dem
