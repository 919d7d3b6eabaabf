#include "dem/scene_spec.hpp"

#include <cmath>

#include "core/input_error.hpp"

namespace vac::dem {

namespace {

void validate_spheres(const SceneSpec& spec) {
  const double rho = spec.material.density_t_per_mm3();
  for (std::size_t i = 0; i < spec.spheres.size(); ++i) {
    const Sphere& b = spec.spheres[i];
    const double m = Spatial::mass_of(rho, b.radius), inertia = Spatial::inertia_of(m, b.radius);
    if (!std::isfinite(b.centre.x) || !std::isfinite(b.centre.y) || !std::isfinite(b.centre.z))
      throw InputError("particle " + std::to_string(i) + ": centre (" + format_number(b.centre.x) + ", " +
                       format_number(b.centre.y) + ", " + format_number(b.centre.z) + ") mm is not finite");
    if (!std::isnormal(m) || !std::isnormal(inertia))
      throw InputError("particle " + std::to_string(i) + ": radius " + format_number(b.radius) + " mm with density " +
                       format_number(spec.material.density_kg_m3) + " kg/m^3 gives a mass of " + format_number(m) +
                       " t and an inertia of " + format_number(inertia) +
                       " t mm^2, outside the range of doubles the integrator divides by");
  }
}

}  // namespace

std::unique_ptr<Model3D> ModelSpec::create_3d(const SceneSpec&) const {
  throw InputError(std::string("Model type '") + type() + "' runs in 2D scenes only");
}

void validate_particles(const SceneSpec& spec) {
  if (spec.dimension == 3) return validate_spheres(spec);
  const double rho = spec.material.density_t_per_mm3();
  for (std::size_t i = 0; i < spec.particles.size(); ++i) {
    const Disk& d = spec.particles[i];
    const double m = rho * 3.14159265358979323846 * d.radius * d.radius, inertia = 0.5 * m * d.radius * d.radius;
    if (!std::isfinite(d.centre.x) || !std::isfinite(d.centre.y))
      throw InputError("particle " + std::to_string(i) + ": centre (" + format_number(d.centre.x) + ", " +
                       format_number(d.centre.y) + ") mm is not finite");
    if (!std::isnormal(m) || !std::isnormal(inertia))
      throw InputError("particle " + std::to_string(i) + ": radius " + format_number(d.radius) + " mm with density " +
                       format_number(spec.material.density_kg_m3) + " kg/m^3 gives a mass of " + format_number(m) +
                       " t/mm and an inertia of " + format_number(inertia) +
                       " t mm^2/mm, outside the range of doubles the integrator divides by");
  }
}

std::string SceneSpec::describe() const {
  SpecWriter out;
  out.section("particles");
  // A 2D scene's text is what it was before scenes had a dimension (its restart fingerprints stay).
  if (dimension == 3) out.value("dimension", 3);
  out.value("count", static_cast<std::uint64_t>(particle_count()));
  for (const Disk& d : particles) {
    out.value("x", d.centre.x);
    out.value("y", d.centre.y);
    out.value("r", d.radius);
  }
  for (const Sphere& b : spheres) {
    out.value("x", b.centre.x);
    out.value("y", b.centre.y);
    out.value("z", b.centre.z);
    out.value("r", b.radius);
  }
  for (const Vec3& v : initial_velocity_mm_s) out.value("vx", v.x), out.value("vy", v.y), out.value("vz", v.z);
  for (const Vec3& w : initial_angular_velocity_rad_s) out.value("wx", w.x), out.value("wy", w.y), out.value("wz", w.z);
  material.describe(out);
  for (const auto& m : models) {
    out.section(std::string("model ") + m->type());
    m->describe(out);
  }
  out.section("run");
  out.value("time_step_s", run.time_step_s);
  out.value("time_step_safety", run.time_step_safety);
  out.value("force_time_step", run.force_time_step);
  out.value("relaxation", static_cast<int>(run.relaxation));
  out.value("engine", engine);
  return out.text();
}

}  // namespace vac::dem
