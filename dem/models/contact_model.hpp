#pragma once
// The contact Model: finds the overlapping pairs and adds their normal and friction forces (the kernel
// is dem/contact_force.hpp). Each particle's sum runs in one order for any number of threads
// (dem/contact_list.hpp: interior pairs by blocks, then cross pairs), so the result is bit-identical.
//
// A bead chain's contacts (dem/models/bead_chain_model.hpp) use the same law with the chain's friction
// (skin_friction); beads joined by the chain's springs do not touch.
//
// Scene entry: type = "contact", law = "hertz" | "linear", normal_stiffness_MPa (linear law; in 3D
// normal_stiffness_N_per_mm); the rest of the law comes from [material]. A 3D scene's contact Model is
// dem/models/contact_model_3d.hpp.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct ContactModelSpec final : ModelSpec {
  NormalLaw law = NormalLaw::hertz;
  double linear_stiffness_MPa = 1e4;     // 2D: N/mm per mm of overlap
  double linear_stiffness_N_per_mm = 0;  // 3D (normal_stiffness_N_per_mm); 0 in 2D scenes
  const char* type() const override { return "contact"; }
  std::optional<ContactLawParameters> contact_law(const SceneSpec& scene) const override;
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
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
  bool computes_contacts() const override { return true; }
  void initialise(World& world) override;
  void add_forces(World& world) override;
  // The stiffest contact expected: the law's tangent stiffness at 10x the largest Model force
  // (contacts in a network carry several times the skin force); Verlet is stable for omega dt < 2.
  // A contact of two disks has two modes. The normal one, omega^2 = k (1/m_i + 1/m_j), is
  // 2 k / m_min at most. The tangential one moves the slip (v_j - v_i).t - (w_i r_i + w_j r_j), whose
  // inverse mass is 1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j = 3 (1/m_i + 1/m_j) for disks (I = m r^2/2):
  // omega^2 = 3 k_t (1/m_i + 1/m_j), 2.37 times the normal one for k_t/k = 0.79. With friction the
  // faster of the two sets the step.
  double critical_time_step(const World& world, double load_scale) const override;
  double current_critical_time_step(const World& world) const override;
  void check_health(const World& world, const RunControls& controls) const override;
  void report(ModelFigures& figures, const World& world) const override;
  const ContactLawParameters& parameters() const { return parameters_; }
  // The pair loop's four-wide AVX2 path, where the processor has it, built for AVX-512's 32 registers
  // where it has those too (each bit-identical to the scalar one; either can be turned off for the test
  // that says so).
  void use_avx2(bool on) { use_avx2_ = on && __builtin_cpu_supports("avx2"); }
  void use_avx512(bool on) {
    use_avx512_ = on && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  }

private:
  void refresh_coefficients(World& world);
  template <bool Hertz, bool Damped, bool Friction>
  void sum_pairs(World& world);
  double critical_for_stiffness(double k) const {
    return damping_factor_ * 2.0 / std::sqrt(2.0 * mode_factor_ * k / min_mass_);
  }
  ContactLawParameters parameters_;
  bool use_avx2_ = __builtin_cpu_supports("avx2");
  bool use_avx512_ = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  std::vector<double> inverse_radius_;  // 1/mm, per body (the deepest overlap without a division a pair)
  // Each candidate's Hertz K (analytic/contact_laws.hpp) is the list's pair_cache().
  std::uint64_t generation_ = ~std::uint64_t{0};  // of the candidates whose coefficients were filled in
  // One pair's effect on its two particles.
  struct PairEffect {
    Vec2 on_j;                  // N/mm; i gets the opposite
    double torque_i, torque_j;  // N mm/mm
  };
  std::vector<PairEffect> cross_effects_;  // scratch: the cross pairs' effects of this evaluation
  double stiffest_ = 0;                    // N/mm per mm, the largest normal tangent stiffness of the last evaluation
  double deepest_ = 0;                     // the largest overlap over the smaller radius
  double min_mass_ = INFINITY;             // t per mm of depth, the lightest particle
  // omega^2 of the fastest mode over that of the normal one: 1 without friction, max(1, 3 k_t/k) with.
  double mode_factor_ = parameters_.friction > 0 ? std::max(1.0, 3.0 * parameters_.tangential_stiffness_ratio) : 1.0;
  // A dashpot lowers the explicit limit from omega dt < 2 to omega dt < 2 (sqrt(1 + zeta^2) - zeta), the
  // central-difference bound for a damped oscillator: 0.81 of it for e = 0.5. Without it FIRE's growing
  // step crossed the damped limit and a 4 x 40 beam with e = 0.5 stalled at a residual of 2e-2.
  double damping_factor_ =
      std::sqrt(1.0 + parameters_.damping_ratio * parameters_.damping_ratio) - parameters_.damping_ratio;
};

}  // namespace vac::dem
