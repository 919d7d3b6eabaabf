#include "dem/skin_spec.hpp"

#include <cmath>

#include "skin/compute.hpp"

namespace vac::dem {

double SkinSpec::rest_length(const Packing& enclosed) const {
  if (rest_length_mm) return *rest_length_mm;
  if (rest_length_fraction) return *rest_length_fraction * skin_length(inflated(enclosed), skin_radius_mm);
  throw InputError("an elastic skin needs rest_length_mm or rest_length_fraction");
}

Packing SkinSpec::inflated(Packing disks) const {
  for (Disk& d : disks) d.radius += inflation_mm;
  return disks;
}

void SkinSpec::describe(SpecWriter& out) const {
  out.value("pressure_MPa", pressure_MPa);
  out.value("skin_radius_mm", skin_radius_mm);
  out.value("skin_mode", mode == SkinMode::fixed_radius      ? "fixed"
                         : mode == SkinMode::constant_length ? "constant_length"
                                                             : "elastic");
  out.value("axial_stiffness_N_per_mm", axial_stiffness_N_per_mm);
  if (rest_length_mm) out.value("rest_length_mm", *rest_length_mm);
  if (rest_length_fraction) out.value("rest_length_fraction", *rest_length_fraction);
  if (inflation_mm != 0)
    out.value("inflation_mm", inflation_mm);  // absent when 0: older restarts keep their fingerprint
  out.value("update_interval", update_interval);
  out.value("record_history", record_history);
}

double read_skin_radius(const io::TomlTable& t, double mean_particle_radius_mm, double default_fraction) {
  if (t.has("skin_radius_mm") && t.has("skin_radius_fraction"))
    t.fail("skin_radius_fraction",
           "give one of skin_radius_mm (mm) and skin_radius_fraction (of the mean particle radius)");
  if (t.has("skin_radius_mm")) return t.positive("skin_radius_mm");
  const double fraction = t.positive("skin_radius_fraction", default_fraction);
  const double r = fraction * mean_particle_radius_mm;
  if (!(r > 0) || !std::isfinite(r))
    t.fail("skin_radius_fraction", format_number(fraction) + " of the mean particle radius " +
                                       format_number(mean_particle_radius_mm) +
                                       " mm is not a positive, finite skin radius");
  return r;
}

SkinSpec read_skin(const io::TomlTable& t, double mean_particle_radius_mm, const SkinSpec& defaults,
                   double default_radius_fraction) {
  SkinSpec s = defaults;
  s.pressure_MPa = t.positive("pressure_MPa", s.pressure_MPa);
  s.skin_radius_mm = read_skin_radius(t, mean_particle_radius_mm, default_radius_fraction);
  if (t.has("skin_mode") && t.string("skin_mode") == "bead_chain")
    t.fail("skin_mode",
           "\"bead_chain\" is a Model of its own: [[models]] type = \"bead_chain\" (in a bending scene's [skin]: "
           "skin_mode = \"bead_chain\")");
  const std::string mode = t.choice("skin_mode", "fixed", {"fixed", "constant_length", "elastic"});
  s.mode = mode == "fixed"             ? SkinMode::fixed_radius
           : mode == "constant_length" ? SkinMode::constant_length
                                       : SkinMode::elastic;
  const bool any_elastic_key =
      t.has("axial_stiffness_N_per_mm") || t.has("rest_length_mm") || t.has("rest_length_fraction");
  if (s.mode == SkinMode::elastic) {
    s.axial_stiffness_N_per_mm = t.positive("axial_stiffness_N_per_mm");
    if (t.has("rest_length_mm") == t.has("rest_length_fraction"))
      t.fail_here("an elastic skin needs exactly one of rest_length_mm and rest_length_fraction");
    if (t.has("rest_length_mm")) s.rest_length_mm = t.positive("rest_length_mm");
    if (t.has("rest_length_fraction")) {
      const double f = t.number("rest_length_fraction");
      if (!(f > 0 && f < 1)) t.fail("rest_length_fraction", format_number(f) + " must lie in (0, 1)");
      s.rest_length_fraction = f;
    }
  } else if (any_elastic_key) {
    t.fail_here(
        "axial_stiffness_N_per_mm, rest_length_mm and rest_length_fraction belong to skin_mode = \"elastic\", "
        "not \"" +
        mode + "\"");
  }
  s.inflation_mm = t.number("inflation_mm", s.inflation_mm);
  if (!(s.inflation_mm >= 0) || !std::isfinite(s.inflation_mm))
    t.fail("inflation_mm", format_number(s.inflation_mm) + " must be finite and not negative");
  s.update_interval = static_cast<int>(t.integer_in("update_interval", s.update_interval, 1, 1000000000));
  s.record_history = t.boolean("record_history", s.record_history);
  return s;
}

}  // namespace vac::dem
