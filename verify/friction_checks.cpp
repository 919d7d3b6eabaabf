// Checks of frictional DEM states: a free cluster relaxes under the atmospheric pressure with no net
// force or moment, and every particle's forces and torques, rebuilt from its contacts (normal and
// tangential parts, lever arms r - delta/2) and its prestress (force and eq. 7 torque), balance.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/figure_keys.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"

namespace vac::verify {

std::vector<CheckResult> dem_free_cluster_balances(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  const io::TomlTable c = ctx.scenario.case_table();
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### Free frictional clusters: " << ctx.scenario.name
     << "\n\n| scene | particles | contacts | sliding | steps | wall (s) | "
        "residual (force, torque) | net force | net moment |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : c.strings("scenes")) {
    const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
    for (const auto& m : run.spec.models)
      if (std::string_view(m->type()) != "contact" && std::string_view(m->type()) != "atmospheric_pressure")
        throw InputError(ctx.scenario.relative(name).string() +
                         ": dem_free_cluster_balances needs a free cluster: contact and "
                         "atmospheric_pressure Models only, not '" +
                         m->type() + "'");
    const dem::Snapshot& s = run.final;
    const double F = s.residual.mean_contact_force;
    const std::vector<Vec2> prestress = s.prestress();
    const dem::ModelFigures* skin = s.model("atmospheric_pressure");
    const std::vector<double>* skin_torque =
        skin ? skin->particle_scalar(dem::figure::prestress_torque_N_mm_per_mm) : nullptr;
    // Each particle's net force and torque, from its contacts and its prestress alone.
    std::vector<Vec2> force = prestress;
    std::vector<double> torque = skin_torque ? *skin_torque : std::vector<double>(s.size());
    std::size_t sliding = 0;
    for (const dem::SnapshotContact& k : s.contacts) {
      const Vec2 n = (1.0 / norm(s.position[k.j] - s.position[k.i])) * (s.position[k.j] - s.position[k.i]);
      const Vec2 ft = k.force_on_j - dot(k.force_on_j, n) * n;
      sliding += norm(ft) >= 0.999 * run.spec.material.friction * k.normal_force;
      force[k.j] += k.force_on_j;
      force[k.i] -= k.force_on_j;
      torque[k.i] += cross((s.radius[k.i] - 0.5 * k.overlap) * n, -1.0 * ft);
      torque[k.j] += cross(-(s.radius[k.j] - 0.5 * k.overlap) * n, ft);
    }
    Vec2 net, centre;
    double moment = 0, size = 0, worst_force = 0, worst_torque = 0;
    for (std::size_t i = 0; i < s.size(); ++i) centre += (1.0 / static_cast<double>(s.size())) * s.position[i];
    for (std::size_t i = 0; i < s.size(); ++i) {
      net += force[i];
      moment += cross(s.position[i] - centre, force[i]) + torque[i];
      size = std::max(size, norm(s.position[i] - centre) + s.radius[i]);
      worst_force = std::max(worst_force, norm(force[i]) / F);
      worst_torque = std::max(worst_torque, std::fabs(torque[i]) / s.radius[i] / F);
    }
    const double relax_tol = run.spec.run.tolerance;
    CheckResult relaxed =
        ctx.result("relaxed to run.tolerance, forces and torques: the largest of the four residuals, " + name, 0,
                   std::max({s.residual.max_relative, s.residual.mean_relative, s.residual.max_torque_relative,
                             s.residual.mean_torque_relative}),
                   relax_tol, "of the mean contact force", "the scene's own tolerance");
    relaxed.seconds = run.report.wall_seconds;
    if (!run.report.converged)
      relaxed.failed_precondition = "not relaxed in " + std::to_string(run.report.steps) + " steps";
    results.push_back(relaxed);
    results.push_back(ctx.result("net force of the free cluster, " + name, 0, norm(net) / F, tol,
                                 "of the mean contact force", reason));
    results.push_back(ctx.result("net moment of the free cluster about its centroid, " + name, 0,
                                 std::fabs(moment) / (F * size), tol, "of the mean contact force x the cluster's size",
                                 reason));
    // The rebuild is the engine's own sum in another order: the relaxation tolerance holds for it to
    // rounding, and a missing or wrong torque term (the skin torque, a lever arm) would be of the order
    // of the tangential forces.
    results.push_back(ctx.result("largest per-particle force and torque/r rebuilt from contacts and prestress, " + name,
                                 0, std::max(worst_force, worst_torque), 2 * relax_tol, "of the mean contact force",
                                 "twice the relaxation tolerance: the engine's residual plus the rebuild's rounding"));
    md << "| " << name << " | " << s.size() << " | " << s.contacts.size() << " | " << sliding << " | "
       << run.report.steps << " | " << significant(run.report.wall_seconds, 3) << " | "
       << significant(s.residual.max_relative, 3) << ", " << significant(s.residual.max_torque_relative, 3) << " | "
       << significant(norm(net) / F, 3) << " | " << significant(std::fabs(moment) / (F * size), 3) << " |\n";
    ctx.extras.figures.push_back({ctx.scenario.name + "_convergence",
                                  name + ": relaxation of a free frictional cluster",
                                  "step",
                                  "largest unbalanced force / mean contact force",
                                  false,
                                  true,
                                  {{name, run.history_step, run.history_residual, true, false}}});
  }
  ctx.extras.markdown.push_back(md.str());
  return results;
}

}  // namespace vac::verify
