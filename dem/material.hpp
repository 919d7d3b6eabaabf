#pragma once
// The particles' material, as a scene or a bending scene gives it ([material]): one parser for both, so
// both get the same keys and the same validation.
#include "analytic/contact_laws.hpp"
#include "dem/spec_writer.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct MaterialSpec {
  double density_kg_m3 = 1000;
  double young_modulus_MPa = 3000;
  double poisson_ratio = 0.35;
  double depth_mm = 0;  // Hertz layer depth; 0: the pair's mean diameter
  double restitution = 0.5;
  double friction = 0;
  double tangential_stiffness_ratio = 0.79;  // k_t / k_n; Mindlin's 2(1 - nu)/(2 - nu) for nu = 0.35

  double density_t_per_mm3() const { return density_kg_m3 * 1e-12; }
  HertzContactLaw hertz_law() const { return {young_modulus_MPa, poisson_ratio, depth_mm}; }
  void describe(SpecWriter& out) const;
};

// `table` may be absent (every default). `defaults` differ by scene kind (a bending scene has no
// contact dashpot by default).
MaterialSpec read_material(const std::optional<io::TomlTable>& table, const MaterialSpec& defaults = {});

}  // namespace vac::dem
