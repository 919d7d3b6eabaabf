// Checks of beam bending: linearity at small loads, where contacts open first, the skin modes, and the
// sweeps of EI and opening load against P_v, R_p and the skin's EA.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "analytic/skin.hpp"
#include "dem/beam_scene.hpp"
#include "io/toml_reader.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"

namespace vac::verify {
namespace {

// One run per scene file and variant within a verify run: several checks read the same beam.
const dem::BeamBendingResult& bending_of(const dem::BeamScene& scene, const std::string& key) {
  static std::map<std::string, dem::BeamBendingResult> cache;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, dem::run_beam_bending(scene.spec)).first;
  return it->second;
}

dem::BeamScene scene_of(const Scenario& s, const toml::table& spec, const char* key = "scene") {
  const std::string file = s.string(spec, key, std::string("checks.") + key);
  try {
    return dem::load_beam_scene(s.file.parent_path() / file);
  } catch (const io::TomlError& e) {
    throw ScenarioError(e.what());
  }
}

std::string key_of(const Scenario& s, const toml::table& spec, const std::string& variant) {
  return (s.file.parent_path() / s.string(spec, "scene", "checks.scene")).string() + "#" + variant;
}

}  // namespace

std::vector<CheckResult> beam_linear_small_loads(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  const dem::BeamScene scene = scene_of(s, spec);
  const auto& r = bending_of(scene, key_of(s, spec, "base"));
  const double tol = s.number(spec, "tolerance_relative", "checks.tolerance_relative");
  CheckResult c = make_result(s.name, "beam_linear_small_loads",
                              "delta/F at the second level against the first, " + scene.name, 0, r.linearity, tol, "",
                              "for small loads the beam is linear: delta proportional to F to 1 % (the issue's figure)");
  c.seconds = r.seconds;
  std::ostringstream md;
  md << "### Beam bending: " << scene.name << "\n\nSpan " << fmt(r.span_mm) << " mm, height " << fmt(r.height_mm) << " mm; EI = "
     << fmt(r.flexural_rigidity) << " N·mm²/mm (Euler–Bernoulli, δ = F L³/(48 EI) from the first two levels, no shear term); "
     << (r.first_opening_load ? "first contact opening at F = " + fmt(*r.first_opening_load) + " N/mm" : "no contact opened")
     << (r.unstable_level ? "; no equilibrium at level " + std::to_string(r.unstable_level) + " (past the peak)" : "")
     << ".\n\n| F (N/mm) | δ (mm) | steps |\n|---|---|---|\n";
  for (std::size_t k = 0; k < r.load.size(); ++k)
    md << "| " << fmt(r.load[k]) << " | " << fmt(r.deflection[k], 6) << " | " << (k < r.steps.size() ? r.steps[k] : 0) << " |\n";
  extras.markdown.push_back(md.str());
  extras.figures.push_back({s.name + "_load_deflection", scene.name + ": load against midspan deflection", "deflection (mm)",
                            "load (N/mm)", false, false, {{"DEM", r.deflection, r.load, true, true}}});
  return {c};
}

std::vector<CheckResult> beam_opening_tensile_midspan(const Scenario& s, const toml::table& spec, ReportExtras&) {
  const dem::BeamScene scene = scene_of(s, spec);
  const auto& r = bending_of(scene, key_of(s, spec, "base"));
  CheckResult c = make_result(s.name, "beam_opening_tensile_midspan", "first opened contacts on the tensile side within the "
                              "middle third of the span, " + scene.name, 1, 0, 0, "", "");
  const double x_mid = r.span_mm / 2;  // the beam's bottom row starts at x = 0, over the left support
  bool ok = r.first_opening_load.has_value();
  std::ostringstream where;
  for (const auto& o : r.first_openings) {
    ok = ok && o.tensile_side && std::fabs(o.midpoint.x - x_mid) <= r.span_mm / 6;
    where << ' ' << o.i << '-' << o.j << " at (" << fmt(o.midpoint.x, 5) << ", " << fmt(o.midpoint.y, 4) << ")";
  }
  c.got = ok ? 1 : 0;
  c.outcome = ok ? Outcome::pass : Outcome::fail;
  c.note = r.first_opening_load ? "opened at F = " + fmt(*r.first_opening_load) + " N/mm:" + where.str()
                                : "no contact opened within the load levels";
  return {c};
}

std::vector<CheckResult> beam_skin_modes(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  std::vector<CheckResult> out;
  const double tol = s.number(spec, "tolerance_relative", "checks.tolerance_relative");
  const dem::BeamScene inextensible = scene_of(s, spec, "inextensible_scene");
  const dem::BeamScene elastic = scene_of(s, spec, "elastic_scene");
  const auto& a = bending_of(inextensible, (s.file.parent_path() / s.string(spec, "inextensible_scene", "")).string());
  const auto& b = bending_of(elastic, (s.file.parent_path() / s.string(spec, "elastic_scene", "")).string());
  double drift = 0;
  for (double L : a.skin_lengths) drift = std::max(drift, std::fabs(L - a.skin_lengths.front()) / a.skin_lengths.front());
  out.push_back(make_result(s.name, "beam_skin_modes", "constant-length skin: largest |L - L0| / L0 over " +
                            std::to_string(a.skin_lengths.size()) + " updates", 0, drift, tol, "",
                            "R_s is re-solved by Brent to 1e-13 in ln R_s at every update"));
  const auto& p = elastic.spec.skin;
  double law = 0;
  for (std::size_t k = 0; k < b.skin_lengths.size(); ++k) {
    const double T = p.axial_stiffness * (b.skin_lengths[k] - p.rest_length_mm) / p.rest_length_mm;
    law = std::max(law, std::fabs(T - b.skin_radii[k] * p.pressure_MPa) / (b.skin_radii[k] * p.pressure_MPa));
  }
  out.push_back(make_result(s.name, "beam_skin_modes", "elastic skin: largest |EA strain - R_s P_v| / (R_s P_v) over " +
                            std::to_string(b.skin_lengths.size()) + " updates", 0, law, tol, "",
                            "T = EA (L - L0)/L0 = R_s P_v solved by Brent at every update"));
  CheckResult order = make_result(s.name, "beam_skin_modes", "EI of the inextensible skin over EI of the elastic skin", 1,
                                  a.flexural_rigidity / b.flexural_rigidity, 0, "",
                                  "physics: an inextensible skin is stiffer than an elastic one (the paper's ref. [2])");
  order.outcome = a.flexural_rigidity > b.flexural_rigidity ? Outcome::pass : Outcome::fail;
  out.push_back(order);
  std::ostringstream md;
  md << "### Skin modes\n\n| skin | EI (N·mm²/mm) | first opening (N/mm) |\n|---|---|---|\n| inextensible (" << inextensible.name
     << ") | " << fmt(a.flexural_rigidity) << " | " << (a.first_opening_load ? fmt(*a.first_opening_load) : "–") << " |\n| elastic, EA = "
     << fmt(p.axial_stiffness) << " N/mm (" << elastic.name << ") | " << fmt(b.flexural_rigidity) << " | "
     << (b.first_opening_load ? fmt(*b.first_opening_load) : "–") << " |\n";
  extras.markdown.push_back(md.str());
  return out;
}

std::vector<CheckResult> beam_sweep(const Scenario& s, const toml::table& spec, ReportExtras& extras) {
  const dem::BeamScene base = scene_of(s, spec);
  auto list = [&](const char* key) {
    std::vector<double> v;
    if (const toml::array* a = spec[key].as_array())
      for (const toml::node& n : *a)
        if (auto x = n.value<double>()) v.push_back(*x);
    return v;
  };
  std::vector<double> pressures = list("pressure_MPa"), radii = list("radius_mm"), stiffnesses = list("axial_stiffness_N_per_mm");
  if (extras.fast) {
    if (pressures.size() > 2) pressures.erase(pressures.begin() + 2, pressures.end());
    radii.clear();
    stiffnesses.clear();
  }
  std::ostringstream md;
  md << "### Sweeps of " << base.name << "\n\n| parameter | value | EI (N·mm²/mm) | first opening (N/mm) |\n|---|---|---|---|\n";
  std::vector<CheckResult> out;
  auto sweep = [&](const std::string& name, const std::vector<double>& values, auto apply) {
    io::PlotSeries ei{"EI", {}, {}, true, true}, open{"first opening load x 1e8", {}, {}, true, true};
    std::vector<double> eis;
    for (double v : values) {
      dem::BeamScene sc = base;
      apply(sc.spec, v);
      const auto& r = bending_of(sc, key_of(s, spec, name + "=" + fmt(v, 10)));
      md << "| " << name << " | " << fmt(v) << " | " << fmt(r.flexural_rigidity) << " | "
         << (r.first_opening_load ? fmt(*r.first_opening_load) : "–") << " |\n";
      ei.x.push_back(v), ei.y.push_back(r.flexural_rigidity);
      if (r.first_opening_load) open.x.push_back(v), open.y.push_back(*r.first_opening_load * 1e8);
      eis.push_back(r.flexural_rigidity);
    }
    extras.figures.push_back({s.name + "_sweep_" + name, base.name + ": EI and first opening load against " + name, name,
                              "EI (N mm^2/mm); opening load (N/mm) x 1e8", false, false, {ei, open}});
    return eis;
  };
  if (!pressures.empty()) {
    const auto eis = sweep("pressure_MPa", pressures, [](dem::BeamBendingSpec& b, double v) { b.skin.pressure_MPa = v; });
    bool increasing = true;
    for (std::size_t k = 1; k < eis.size(); ++k) increasing = increasing && eis[k] > eis[k - 1];
    CheckResult c = make_result(s.name, "beam_sweep", "EI grows with P_v over " + std::to_string(eis.size()) + " pressures", 1,
                                increasing ? 1 : 0, 0, "", "vacuum prestress stiffens the jammed beam");
    out.push_back(c);
  }
  if (!radii.empty()) sweep("radius_mm", radii, [](dem::BeamBendingSpec& b, double v) { b.radius_mm = v; });
  if (!stiffnesses.empty()) {
    const double L0_fraction = s.number(spec, "rest_length_fraction", "checks.rest_length_fraction");
    sweep("axial_stiffness_N_per_mm", stiffnesses, [&](dem::BeamBendingSpec& b, double v) {
      b.skin.mode = dem::SkinMode::elastic;
      b.skin.axial_stiffness = v;
      b.skin.rest_length_mm = L0_fraction * skin_length(beam_packing(b.rows, b.columns, b.radius_mm, b.offset), b.skin.skin_radius_mm);
    });
  }
  extras.markdown.push_back(md.str());
  return out;
}

}  // namespace vac::verify
