#include "dem/scene_spec.hpp"

namespace vac::dem {

std::string SceneSpec::describe() const {
  SpecWriter out;
  out.section("particles");
  out.value("count", static_cast<std::uint64_t>(particles.size()));
  for (const Disk& d : particles) {
    out.value("x", d.centre.x);
    out.value("y", d.centre.y);
    out.value("r", d.radius);
  }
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
