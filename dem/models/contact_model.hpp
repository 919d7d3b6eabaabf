#pragma once
// The contact Model: finds the overlapping pairs and adds their normal and friction forces (the kernel
// is dem/contact_force.hpp). Pair forces are computed in parallel into the pair array, then summed per
// particle over its pairs in ascending order, so the result is bit-identical for any number of threads.
//
// Scene entry: type = "contact", law = "hertz" | "linear", normal_stiffness_MPa (linear law); the rest
// of the law comes from [material].
#include "dem/contact_force.hpp"
#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct ContactModelSpec final : ModelSpec {
  NormalLaw law = NormalLaw::hertz;
  double linear_stiffness_MPa = 1e4;
  const char* type() const override { return "contact"; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override;
};
std::shared_ptr<const ModelSpec> read_contact_model(const io::TomlTable& entry, const SceneSpec& scene);

// The law of a contact Model over a material.
struct MaterialSpec;
ContactLawParameters contact_law_of(const MaterialSpec& material, NormalLaw law, double linear_stiffness_MPa);

class ContactModel final : public Model {
public:
  explicit ContactModel(ContactLawParameters parameters) : parameters_(parameters) {}
  const char* name() const override { return "contact"; }
  void initialise(World& world) override;
  void add_forces(World& world) override;
  // The stiffest contact expected: the law's tangent stiffness at 10x the largest Model force
  // (contacts in a network carry several times the skin force); Verlet is stable for omega dt < 2,
  // omega = sqrt(2 k / m_min).
  double critical_time_step(const World& world, double load_scale) const override;
  double current_critical_time_step(const World& world) const override;
  void check_health(const World& world, const RunControls& controls) const override;
  void report(ModelFigures& figures, const World& world) const override;
  const ContactLawParameters& parameters() const { return parameters_; }

private:
  double critical_for_stiffness(double k) const { return 2.0 / std::sqrt(2.0 * k / min_mass_); }
  ContactLawParameters parameters_;
  double stiffest_ = 0;   // N/mm per mm, the largest normal tangent stiffness of the last evaluation
  double deepest_ = 0;    // the largest overlap over the smaller radius
  double min_mass_ = INFINITY;  // t per mm of depth, the lightest particle
};

}  // namespace vac::dem
