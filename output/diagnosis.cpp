#include "output/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/number_format.hpp"
#include "io/text_wrap.hpp"

namespace vac::output {
namespace {

bool has_contact_model(const dem::SceneSpec& spec) {
  return std::any_of(spec.models.begin(), spec.models.end(),
                     [&](const auto& m) { return m->contact_law(spec).has_value(); });
}

// Gravity (a body force) with nothing that holds the packing: it falls and cannot come to rest.
bool falls_freely(const dem::SceneSpec& spec) {
  auto any = [&](bool dem::ModelTraits::*trait) {
    return std::any_of(spec.models.begin(), spec.models.end(), [&](const auto& m) { return m->traits().*trait; });
  };
  return any(&dem::ModelTraits::body_force) && !any(&dem::ModelTraits::holds);
}

}  // namespace

std::string run_summary(const std::string& scene_name, const dem::SceneSpec& spec, const dem::Snapshot& s,
                        const dem::RunReport& report, const std::string& out_dir) {
  const std::string how = report.converged                               ? "relaxed in"
                          : spec.run.relaxation == dem::Relaxation::none ? "ran"
                                                                         : "NOT relaxed in";
  std::string text = io::wrapped(scene_name + ": " + how + " " + count_of(report.steps, "step", "steps") +
                                 " (to step " + std::to_string(s.step) + "), " + significant(report.wall_seconds, 3) +
                                 " s; " + count_of(s.size(), "particle", "particles") + ", " +
                                 count_of(s.contacts.size(), "contact", "contacts"));
  text += io::wrapped("residual, of the mean contact force " + significant(report.residual.mean_contact_force) +
                      (s.dimension == 3 ? " N" : " N/mm") + ": force " + significant(report.residual.max_relative, 3) +
                      " max, " + significant(report.residual.mean_relative, 3) + " mean; torque/r " +
                      significant(report.residual.max_torque_relative, 3) + " max, " +
                      significant(report.residual.mean_torque_relative, 3) + " mean (tolerance " +
                      significant(spec.run.tolerance, 3) + ")");
  for (const dem::ModelFigures& m : s.models) {
    if (m.scalars.empty()) continue;
    std::string line = m.model + ":";
    for (std::size_t k = 0; k < m.scalars.size(); ++k)
      line += (k ? ", " : " ") + m.scalars[k].first + " " + significant(m.scalars[k].second);
    text += io::wrapped(line);
  }
  text += io::wrapped("outputs in " + out_dir);
  return text;
}

std::string diagnose_unrelaxed(const dem::SceneSpec& spec, const dem::Snapshot& s, const std::vector<double>& history) {
  const double F = s.residual.mean_contact_force > 0 ? s.residual.mean_contact_force : 1.0;
  std::size_t worst = 0;
  double worst_force = -1;
  const bool three_d = s.dimension == 3;
  const std::uint8_t translation = three_d ? dem::hold_translation<dem::Spatial> : dem::hold_translation<dem::Planar>;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((s.held[i] & translation) == translation) continue;
    const double f = three_d ? norm(s.spatial.force[i]) : norm(s.force[i]);
    if (f > worst_force) worst_force = f, worst = i;
  }
  std::size_t contacts_of_worst = 0;
  for (const dem::SnapshotContact& c : s.contacts) contacts_of_worst += c.i == worst || c.j == worst;
  std::string trend = "";
  if (history.size() >= 4) {
    const std::size_t half = history.size() / 2;
    const double mid = *std::min_element(history.begin(), history.begin() + static_cast<long>(half));
    const double end = history.back();
    trend = end > mid ? "; the residual grew over the second half of the run" : "; the residual was still falling";
  }
  const std::string where = three_d ? significant(s.spatial.position[worst].x) + ", " +
                                          significant(s.spatial.position[worst].y) + ", " +
                                          significant(s.spatial.position[worst].z)
                                    : significant(s.position[worst].x) + ", " + significant(s.position[worst].y);
  std::string text =
      io::wrapped("the largest unbalanced force is on particle " + std::to_string(worst) + " at (" + where +
                  ") mm: " + significant(worst_force / F, 3) + " of the mean contact force, with " +
                  count_of(contacts_of_worst, "contact", "contacts") + trend);
  std::string hint;
  if (!has_contact_model(spec))
    hint = "the scene has no contact Model: nothing keeps the particles apart";
  else if (falls_freely(spec))
    hint = "the scene has gravity and no supports: the packing falls; hold some particles with a supports Model";
  else if (contacts_of_worst == 0)
    hint = "particle " + std::to_string(worst) + " touches nothing and is still loaded" +
           (falls_freely(spec) ? ": under gravity with no supports it keeps falling" : "");
  else if (trend.find("grew") != std::string::npos)
    hint =
        "a residual that grows means a mechanism (a particle or a group free to move: add supports or more contacts) "
        "or "
        "an unstable state";
  else
    hint = "the relaxation is slow rather than stuck: raise run.max_steps or run.tolerance";
  return text + io::wrapped("hint: " + hint);
}

std::vector<std::string> scene_warnings(const dem::SceneSpec& spec) {
  std::vector<std::string> w;
  if (!has_contact_model(spec))
    w.push_back(
        "the scene has no contact Model: the particles will pass through each other (did you mean to add "
        "[[models]] type = \"contact\"?)");
  if (falls_freely(spec))
    w.push_back("the scene has gravity but no supports: nothing holds the packing up, so it falls and cannot relax");
  return w;
}

}  // namespace vac::output
