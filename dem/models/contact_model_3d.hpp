#pragma once
// The contact Model of a 3D scene: Hertz (or linear) normal force with the 2D law's dashpot, and
// Mindlin's tangential spring with history and a Coulomb cap, between spheres. The pair law is
// dem/contact_force_3d.hpp, written once over a lane type; this Model runs it eight pairs at a time
// (AVX-512) or two (SSE2), a block's last pairs through the scalar path, bit-identical to the scalar
// path alone (dem/models/sphere_pair_loop.hpp).
//
// Each particle's sum runs in one order for any number of threads (dem/contact_list.hpp: interior
// pairs by blocks, then cross pairs), so results are bit-identical on 1 and 2 threads.
//
// Time step: the normal mode of a pair, omega^2 = k (1/m_i + 1/m_j) <= 2 k / m_min; the tangential one
// moves the slip, whose inverse mass is 1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j = 3.5 (1/m_i + 1/m_j) for
// solid spheres (I = 2/5 m r^2): omega^2 = 3.5 k_t (1/m_i + 1/m_j). With friction the faster sets the
// step; a dashpot lowers the limit by sqrt(1 + zeta^2) - zeta, as in 2D (dem/models/contact_model.hpp).
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/contact_force_3d.hpp"
#include "dem/model.hpp"
#include "dem/models/sphere_pair_loop.hpp"

namespace vac::dem {

class ContactModel3D final : public Model3D {
public:
  // `linear_stiffness_N_per_mm`: the linear law's k_n (law = linear); Hertz takes K from the material.
  ContactModel3D(ContactLawParameters parameters, double linear_stiffness_N_per_mm);
  const char* name() const override { return "contact"; }
  bool computes_contacts() const override { return true; }
  void initialise(World& world) override;
  void add_forces(World& world) override;
  double critical_time_step(const World& world, double load_scale) const override;
  double current_critical_time_step(const World& world) const override;
  void check_health(const World& world, const RunControls& controls) const override;
  void report(ModelFigures& figures, const World& world) const override;
  // The lane paths (on by default): eight pairs a time where the processor has AVX-512F, else two
  // (SSE2); off, every pair takes the scalar path. use_avx512(false): the two-lane path even there. Each
  // gives the scalar path's bits (tests/dem/engine_3d_test.cpp).
  void use_lanes(bool on) { use_lanes_ = on; }
  void use_avx512(bool on) {
    use_avx512_ = on && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  }

private:
  void refresh_coefficients(World& world);
  double critical_for_stiffness(double k) const {
    return damping_factor_ * 2.0 / std::sqrt(2.0 * mode_factor_ * k / min_mass_);
  }
  ContactLawParameters parameters_;
  double linear_stiffness_;  // N/mm
  SphereLawParameters law_;
  bool use_lanes_ = true;
  bool use_avx512_ = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  std::uint64_t generation_ = ~std::uint64_t{0};
  std::vector<sphere_pairs::Effect> cross_effects_;
  double stiffest_ = 0;  // N/mm, the largest normal tangent stiffness of the last evaluation
  double deepest_ = 0;   // the largest overlap over the smaller radius
  double min_mass_ = INFINITY;
  double mode_factor_, damping_factor_;
};

}  // namespace vac::dem
