#include "dem/material.hpp"

namespace vac::dem {

void MaterialSpec::describe(SpecWriter& out) const {
  out.section("material");
  out.value("density_kg_m3", density_kg_m3);
  out.value("young_modulus_MPa", young_modulus_MPa);
  out.value("poisson_ratio", poisson_ratio);
  out.value("depth_mm", depth_mm);
  out.value("restitution", restitution);
  out.value("friction", friction);
  out.value("tangential_stiffness_ratio", tangential_stiffness_ratio);
}

MaterialSpec read_material(const std::optional<io::TomlTable>& table, const MaterialSpec& defaults) {
  MaterialSpec m = defaults;
  if (!table) return m;
  const io::TomlTable& t = *table;
  t.only_keys({"density_kg_m3", "young_modulus_MPa", "poisson_ratio", "depth_mm", "restitution", "friction",
               "tangential_stiffness_ratio"});
  m.density_kg_m3 = t.positive("density_kg_m3", m.density_kg_m3);
  m.young_modulus_MPa = t.positive("young_modulus_MPa", m.young_modulus_MPa);
  m.poisson_ratio = t.number("poisson_ratio", m.poisson_ratio);
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    t.fail("poisson_ratio", format_number(m.poisson_ratio) + " must lie in (-1, 0.5)");
  m.depth_mm = t.number("depth_mm", m.depth_mm);
  if (!(m.depth_mm >= 0) || !std::isfinite(m.depth_mm))
    t.fail("depth_mm", format_number(m.depth_mm) + " mm must be positive (or 0: the pair's mean diameter)");
  m.restitution = t.number("restitution", m.restitution);
  if (!(m.restitution > 0 && m.restitution <= 1))
    t.fail("restitution", format_number(m.restitution) + " must lie in (0, 1]");
  m.friction = t.number("friction", m.friction);
  if (!(m.friction >= 0) || !std::isfinite(m.friction))
    t.fail("friction", format_number(m.friction) + " must not be negative");
  m.tangential_stiffness_ratio = t.positive("tangential_stiffness_ratio", m.tangential_stiffness_ratio);
  return m;
}

}  // namespace vac::dem
