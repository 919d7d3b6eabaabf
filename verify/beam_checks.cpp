// Checks of beam bending: linearity at small loads, where contacts open first, the skin modes, and the
// sweeps of EI and the opening load against P_v, R_p and the skin's EA.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "protocols/bending_scene.hpp"
#include "skin/compute.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"

namespace vac::verify {
namespace {

protocols::BendingScene scene_of(const CheckContext& ctx, const char* key = "scene") {
  return protocols::read_bending_scene(ctx.scenario.relative(ctx.spec.string(key)));
}

}  // namespace

std::vector<CheckResult> beam_linear_small_loads(const CheckContext& ctx) {
  const protocols::BendingScene scene = scene_of(ctx);
  const auto& r = ctx.cache.bending(scene.spec);
  const double tol = ctx.spec.positive("tolerance_relative");
  CheckResult c = ctx.result("delta/F at the second level against the first, " + scene.name, 0, r.linearity, tol, "",
                             "for small loads the beam is linear: delta proportional to F to 1 % (the issue's figure)");
  c.seconds = r.seconds;
  std::ostringstream md;
  md << "### Beam bending: " << scene.name << "\n\nSpan " << significant(r.span_mm) << " mm, height "
     << significant(r.height_mm) << " mm; EI = " << significant(r.flexural_rigidity)
     << " N·mm²/mm (Euler–Bernoulli, δ = F L³/(48 EI) from the first two levels, no shear term); "
     << (r.first_opening_load ? "first contact opening between F = " + significant(r.opening_lower) + " and " +
                                    significant(*r.first_opening_load) + " N/mm (bisected to " +
                                    significant(100 * scene.spec.opening_tolerance) + " %)"
                              : "no contact opened")
     << (r.unstable_level ? "; no equilibrium at level " + std::to_string(r.unstable_level) + " (past the peak)" : "")
     << ".\n\n| F (N/mm) | δ (mm) | steps |\n|---|---|---|\n";
  for (std::size_t k = 0; k < r.load.size(); ++k)
    md << "| " << significant(r.load[k]) << " | " << significant(r.deflection[k], 6) << " | "
       << (k < r.steps.size() ? r.steps[k] : 0) << " |\n";
  ctx.extras.markdown.push_back(md.str());
  ctx.extras.figures.push_back({ctx.scenario.name + "_load_deflection",
                                scene.name + ": load against midspan deflection",
                                "deflection (mm)",
                                "load (N/mm)",
                                false,
                                false,
                                {{"DEM", r.deflection, r.load, true, true}}});
  return {c};
}

std::vector<CheckResult> beam_opening_tensile_midspan(const CheckContext& ctx) {
  const protocols::BendingScene scene = scene_of(ctx);
  const auto& r = ctx.cache.bending(scene.spec);
  const double x_mid = r.span_mm / 2;  // the beam's bottom row starts at x = 0, over the left support
  bool ok = r.first_opening_load.has_value();
  std::ostringstream where;
  for (const auto& o : r.first_openings) {
    ok = ok && o.tensile_side && std::fabs(o.midpoint.x - x_mid) <= r.span_mm / 6;
    where << ' ' << o.i << '-' << o.j << " at (" << significant(o.midpoint.x, 5) << ", " << significant(o.midpoint.y, 4)
          << ")";
  }
  return {ctx.result("first opened contacts on the tensile side within the middle third of the span, " + scene.name, 1,
                     ok ? 1 : 0, 0, "",
                     r.first_opening_load ? "opened between F = " + significant(r.opening_lower) + " and " +
                                                significant(*r.first_opening_load) + " N/mm:" + where.str()
                                          : "no contact opened within the load levels")};
}

std::vector<CheckResult> beam_skin_modes(const CheckContext& ctx) {
  std::vector<CheckResult> out;
  const double tol = ctx.spec.positive("tolerance_relative");
  const protocols::BendingScene inextensible = scene_of(ctx, "inextensible_scene");
  const protocols::BendingScene elastic = scene_of(ctx, "elastic_scene");
  // The two skins' runs are independent: side by side where the driver has a core spare.
  ctx.cache.in_parallel({[&] { ctx.cache.bending(inextensible.spec); }, [&] { ctx.cache.bending(elastic.spec); }});
  const auto& a = ctx.cache.bending(inextensible.spec);
  const auto& b = ctx.cache.bending(elastic.spec);
  double drift = 0;
  for (double L : a.skin_lengths)
    drift = std::max(drift, std::fabs(L - a.skin_lengths.front()) / a.skin_lengths.front());
  out.push_back(ctx.result(
      "constant-length skin: largest |L - L0| / L0 over " + std::to_string(a.skin_lengths.size()) + " updates", 0,
      drift, tol, "", "R_s is re-solved by Brent to 1e-13 in ln R_s at every update"));
  const auto& p = elastic.spec.skin;
  const double L0 =
      p.rest_length(beam_packing(elastic.spec.rows, elastic.spec.columns, elastic.spec.radius_mm, elastic.spec.offset));
  double law = 0;
  for (std::size_t k = 0; k < b.skin_lengths.size(); ++k) {
    const double T = p.axial_stiffness_N_per_mm * (b.skin_lengths[k] - L0) / L0;
    law = std::max(law, std::fabs(T - b.skin_radii[k] * p.pressure_MPa) / (b.skin_radii[k] * p.pressure_MPa));
  }
  out.push_back(ctx.result("elastic skin: largest |EA strain - R_s P_v| / (R_s P_v) over " +
                               std::to_string(b.skin_lengths.size()) + " updates",
                           0, law, tol, "", "T = EA (L - L0)/L0 = R_s P_v solved by Brent at every update"));
  CheckResult order = ctx.result("EI of the inextensible skin over EI of the elastic skin", 1,
                                 a.flexural_rigidity / b.flexural_rigidity, 0, "",
                                 "physics: an inextensible skin is stiffer than an elastic one (the paper's ref. [2])");
  order.above = true;
  out.push_back(order);
  std::ostringstream md;
  md << "### Skin modes\n\n| skin | EI (N·mm²/mm) | first opening (N/mm) |\n|---|---|---|\n| inextensible ("
     << inextensible.name << ") | " << significant(a.flexural_rigidity) << " | "
     << (a.first_opening_load ? significant(*a.first_opening_load) : "–")
     << " |\n| elastic, EA = " << significant(p.axial_stiffness_N_per_mm) << " N/mm (" << elastic.name << ") | "
     << significant(b.flexural_rigidity) << " | " << (b.first_opening_load ? significant(*b.first_opening_load) : "–")
     << " |\n";
  ctx.extras.markdown.push_back(md.str());
  return out;
}

std::vector<CheckResult> beam_sweep(const CheckContext& ctx) {
  const protocols::BendingScene base = scene_of(ctx);
  auto list = [&](const char* key) { return ctx.spec.numbers(key).value_or(std::vector<double>{}); };
  std::vector<double> pressures = list("pressure_MPa"), radii = list("radius_mm"),
                      stiffnesses = list("axial_stiffness_N_per_mm"), frictions = list("friction");
  const double L0_fraction = stiffnesses.empty() ? 0 : ctx.spec.number("rest_length_fraction");
  if (!stiffnesses.empty() && !(L0_fraction > 0 && L0_fraction < 1))
    ctx.spec.fail("rest_length_fraction", format_number(L0_fraction) + " must lie in (0, 1)");
  if (ctx.fast) {
    if (pressures.size() > 2) pressures.erase(pressures.begin() + 2, pressures.end());
    radii.clear();
    stiffnesses.clear();
    frictions.clear();
  }
  std::ostringstream md;
  md << "### Sweeps of " << base.name
     << "\n\n| parameter | value | EI (N·mm²/mm) | first opening (N/mm) |\n|---|---|---|---|\n";
  std::vector<CheckResult> out;
  // Two passes over the sweeps: the first only plans their tests, which then run side by side where cores
  // are spare; the second reads them from the cache and reports.
  bool planning = true;
  std::vector<std::function<void()>> planned;
  auto sweep = [&](const std::string& name, const std::vector<double>& values, auto apply) {
    if (planning) {
      for (double v : values) {
        protocols::BeamBendingSpec spec = base.spec;
        apply(spec, v);
        planned.push_back([&ctx, spec] { ctx.cache.bending(spec); });
      }
      return std::vector<double>{};
    }
    io::PlotSeries ei{"EI", {}, {}, true, true}, open{"first opening load", {}, {}, true, true, "", true};
    std::vector<double> eis;
    for (double v : values) {
      protocols::BeamBendingSpec spec = base.spec;
      apply(spec, v);
      const auto& r = ctx.cache.bending(spec);
      md << "| " << name << " | " << significant(v) << " | " << significant(r.flexural_rigidity) << " | "
         << (r.first_opening_load ? significant(*r.first_opening_load) : "–") << " |\n";
      ei.x.push_back(v), ei.y.push_back(r.flexural_rigidity);
      open.x.push_back(v),
          open.y.push_back(r.first_opening_load ? *r.first_opening_load : NAN);  // NaN: no opening, noted
      eis.push_back(r.flexural_rigidity);
    }
    // The axis's words for the swept key (the figure's file keeps the key).
    const std::string label = name == "pressure_MPa"               ? "vacuum pressure P_v (MPa)"
                              : name == "radius_mm"                ? "particle radius R_p (mm)"
                              : name == "axial_stiffness_N_per_mm" ? "skin stiffness EA (N/mm)"
                              : name == "friction"                 ? "particle friction coefficient μ"
                                                                   : name;
    io::PlotFigure figure{ctx.scenario.name + "_sweep_" + name,
                          base.name + ": EI and first opening load against " + label,
                          label,
                          "EI (N mm^2/mm)",
                          false,
                          false,
                          {ei, open}};
    figure.y2_label = "first opening load (N/mm)";
    ctx.extras.figures.push_back(figure);
    return eis;
  };
  auto all_sweeps = [&] {
    if (!pressures.empty()) {
      const auto eis =
          sweep("pressure_MPa", pressures, [](protocols::BeamBendingSpec& b, double v) { b.skin.pressure_MPa = v; });
      bool increasing = true;
      for (std::size_t k = 1; k < eis.size(); ++k) increasing = increasing && eis[k] > eis[k - 1];
      if (!planning)
        out.push_back(ctx.result("EI grows with P_v over " + std::to_string(eis.size()) + " pressures", 1,
                                 increasing ? 1 : 0, 0, "", "vacuum prestress stiffens the jammed beam"));
    }
    if (!radii.empty()) sweep("radius_mm", radii, [](protocols::BeamBendingSpec& b, double v) { b.radius_mm = v; });
    if (!stiffnesses.empty()) {
      sweep("axial_stiffness_N_per_mm", stiffnesses, [&](protocols::BeamBendingSpec& b, double v) {
        b.skin.mode = dem::SkinMode::elastic;
        b.skin.axial_stiffness_N_per_mm = v;
        b.skin.rest_length_mm.reset();
        b.skin.rest_length_fraction = L0_fraction;
      });
    }
    if (!frictions.empty()) {
      // Every level relaxed to run.tolerance in forces and torques (the protocol throws otherwise), so the
      // frictional states are static in rotation too.
      sweep("friction", frictions, [](protocols::BeamBendingSpec& b, double v) { b.material.friction = v; });
    }
  };
  all_sweeps();
  ctx.cache.in_parallel(planned);
  planning = false;
  all_sweeps();
  ctx.extras.markdown.push_back(md.str());
  return out;
}

}  // namespace vac::verify
