// Checks of the bead-chain membrane (dem/models/bead_chain_model.hpp): Young–Laplace on its free spans,
// the line load on its wrapped arcs, one disk wrapped alone against the closed form, the convergence of
// the chain to the APM's elastic skin as the beads shrink, and beam bending with a real membrane.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "analytic/contact_laws.hpp"
#include "dem/figure_keys.hpp"
#include "dem/models/bead_chain_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/scene_reader.hpp"
#include "protocols/bending_scene.hpp"
#include "verify/check_functions.hpp"
#include "verify/check_helpers.hpp"
#include "verify/membrane_measures.hpp"

namespace vac::verify {
namespace {

MembraneView membrane_of(const SceneRun& run, const std::string& name) {
  const auto m = membrane_view(run.final);
  if (!m) throw InputError(name + ": the scene has no bead_chain Model");
  return *m;
}

// A precondition every figure of a run shares: it relaxed.
void require_relaxed(CheckResult& r, const SceneRun& run) {
  if (!run.report.converged)
    r.failed_precondition = "the run did not relax to run.tolerance in " + std::to_string(run.report.steps) + " steps";
  r.seconds = run.report.wall_seconds;
}

// Least-squares slope of log y against log x.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The particle-particle contacts (both below `particles`), by (i, j).
std::map<std::pair<std::uint32_t, std::uint32_t>, double> packing_contacts(const dem::Snapshot& s,
                                                                           std::size_t particles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> out;
  for (const dem::SnapshotContact& c : s.contacts)
    if (c.j < particles) out[{c.i, c.j}] = c.normal_force;
  return out;
}

// max |F_a - F_b| over the contacts of either, relative to the largest force of b (a contact missing on
// one side counts with its full force).
double contact_deviation(const dem::Snapshot& a, const dem::Snapshot& b, std::size_t particles) {
  const auto fa = packing_contacts(a, particles), fb = packing_contacts(b, particles);
  double worst = 0, largest = 0;
  for (const auto& [k, f] : fb) {
    largest = std::max(largest, f);
    const auto it = fa.find(k);
    worst = std::max(worst, std::fabs((it == fa.end() ? 0.0 : it->second) - f));
  }
  for (const auto& [k, f] : fa)
    if (!fb.count(k)) worst = std::max(worst, f);
  return largest > 0 ? worst / largest : INFINITY;
}

}  // namespace

std::vector<CheckResult> bead_chain_young_laplace(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### Young–Laplace on the bead chain's free spans: " << ctx.scenario.name
     << "\n\nρ fitted to the bead centres of each free span, against the discrete law ρ = (T/P_v)·√(1 + (P_v l/2T)²) "
        "and the "
        "continuum law ρ = T/P_v (eq. 1 read backwards), whose error 1/√(1 − (l/2ρ)²) − 1 ≈ (l/ρ)²/8 falls with the "
        "square of the "
        "spacing l. On wrapped arcs: the line load F/l against P_v cos(Δθ/2) + T/a (continuum: P_v + T/a).\n\n"
        "| scene | r_b (mm) | span | beads | T (N/mm) | ρ fit (mm) | ρ discrete | ρ = T/P_v | l/ρ | continuum error | "
        "fit rms (mm) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> spacing_ratio, continuum_error;
  for (const std::string& name : ctx.scenario.case_table().strings("scenes")) {
    const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
    const MembraneView m = membrane_of(run, name);
    const std::vector<FreeSpan> spans = free_spans(run.final, m);
    if (spans.empty()) throw InputError(name + ": the chain has no free span of 5 beads or more: nothing to fit");
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const FreeSpan& f = spans[k];
      CheckResult r = ctx.result("fitted ρ / discrete Young–Laplace ρ, " + run.spec.name + " span " + std::to_string(k),
                                 1, f.fit.radius / f.discrete_radius(), tol, "", reason);
      require_relaxed(r, run);
      results.push_back(r);
      md << "| " << run.spec.name << " | " << significant(m.bead_radius) << " | " << k << " | " << f.beads.size()
         << " | " << significant(f.tension) << " | " << significant(f.fit.radius, 9) << " | "
         << significant(f.discrete_radius(), 9) << " | " << significant(f.continuum_radius(), 9) << " | "
         << significant(f.segment / f.fit.radius, 3) << " | " << significant(f.continuum_error(), 3) << " | "
         << significant(f.fit.rms, 3) << " |\n";
      spacing_ratio.push_back(f.segment / f.fit.radius);
      continuum_error.push_back(f.continuum_error());
    }
    const std::vector<WrappedBead> wrapped = wrapped_beads(run.final, m);
    std::size_t touching = 0;
    for (const dem::SnapshotContact& k : run.final.contacts) touching += (k.j >= m.first) != (k.i >= m.first);
    if (!wrapped.empty()) {
      double worst = 0, continuum = 0;
      for (const WrappedBead& w : wrapped) {
        worst = std::max(worst, std::fabs(w.contact_force / w.predicted_force(m.pressure) - 1));
        continuum = std::max(continuum, std::fabs(w.line_load() / w.continuum_line_load(m.pressure) - 1));
      }
      CheckResult r =
          ctx.result("wrapped arcs: bead contact force against the radial balance, worst of " +
                         std::to_string(wrapped.size()) + " beads on their particle's circle, " + run.spec.name,
                     0, worst, tol, "",
                     reason + " The line load F/l against the continuum P_v + T/a: worst " + significant(continuum, 3) +
                         " (the polygon's error, O((l/a)^2)); " + std::to_string(touching - wrapped.size()) +
                         " bead contacts lie where the chain steps off a particle, outside the law.");
      require_relaxed(r, run);
      results.push_back(r);
    }
  }
  md << "\nThe continuum error against l/ρ: slope " << significant(log_log_slope(spacing_ratio, continuum_error), 3)
     << " on a log-log scale (2 expected).\n";
  ctx.extras.markdown.push_back(md.str());
  std::vector<double> bound;
  for (double x : spacing_ratio) bound.push_back(1 / std::sqrt(1 - 0.25 * x * x) - 1);
  ctx.extras.figures.push_back({ctx.scenario.name + "_continuum_error",
                                "Young–Laplace: the continuum law's error on the free spans",
                                "segment length / span radius, l/ρ",
                                "ρ_fit / (T/P_v) − 1",
                                true,
                                true,
                                {{"free spans (DEM)", spacing_ratio, continuum_error, false, true},
                                 {"1/√(1 − (l/2ρ)²) − 1 (derived)", spacing_ratio, bound, false, true}}});
  return results;
}

std::vector<CheckResult> bead_chain_wrapped_disk(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const std::string reason = ctx.spec.string("reason");
  const std::string name = ctx.spec.string("scene");
  const SceneRun& run = ctx.cache.scene(ctx.scenario.relative(name));
  const MembraneView m = membrane_of(run, name);
  const dem::Snapshot& s = run.final;
  if (m.first != 1)
    throw InputError(name + ": bead_chain_wrapped_disk needs a scene of one particle wrapped by the chain");
  const dem::ModelFigures* chain = s.model("bead_chain");
  const double L0 = chain->scalar(dem::figure::membrane_rest_length_mm).value_or(0);
  double EA = 0;
  for (const auto& spec : run.spec.models)
    if (const auto* c = dynamic_cast<const dem::BeadChainSpec*>(spec.get())) EA = c->axial_stiffness_N_per_mm;
  const double R = s.radius[0], rb = m.bead_radius, P = m.pressure;
  const double n = static_cast<double>(m.beads.size()), half_turn = 3.14159265358979323846 / n;
  // The closed form: beads on a circle of radius a about the disk, each pressed by
  // F = 2 T sin(pi/n) + P_v l cos(pi/n), l = 2 a sin(pi/n), T = EA (n l / L0 - 1), against its Hertz
  // contact F = K delta^(3/2), delta = R + r_b - a: one equation in a, solved by bisection.
  const double K = hertz_coefficient(run.spec.material.hertz_law(), R, rb);
  auto residual = [&](double a) {
    const double l = 2 * a * std::sin(half_turn), T = std::max(0.0, EA * (n * l / L0 - 1));
    return hertz_force(K, R + rb - a) - (2 * T * std::sin(half_turn) + P * l * std::cos(half_turn));
  };
  double lo = R + rb - 0.5 * rb, hi = R + rb;  // residual(lo) > 0 (deep overlap), residual(hi) < 0 (no contact)
  for (int it = 0; it < 200; ++it) (residual(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double a = 0.5 * (lo + hi), l = 2 * a * std::sin(half_turn), T = std::max(0.0, EA * (n * l / L0 - 1));
  const double F = 2 * T * std::sin(half_turn) + P * l * std::cos(half_turn);
  double a_dem = 0, t_dem = 0, f_dem = 0, length = 0;
  for (std::size_t k = 0; k < m.beads.size(); ++k) {
    a_dem += norm(m.beads[k] - s.position[0]) / n;
    t_dem += m.tension[k] / n;
    length += m.length[k];
  }
  std::size_t touching = 0;
  for (const dem::SnapshotContact& c : s.contacts)
    if (c.i == 0) f_dem += c.normal_force / n, ++touching;
  const std::vector<Vec2> on_disk = s.particle_vector_sum(dem::figure::membrane_force_N_per_mm);
  std::vector<CheckResult> results;
  auto add = [&](const std::string& item, double expected, double got, const std::string& unit,
                 const std::string& note) {
    CheckResult r = ctx.result(item, expected, got, tol * std::fabs(expected), unit, note);
    require_relaxed(r, run);
    if (touching != m.beads.size())
      r.failed_precondition =
          std::to_string(touching) + " of " + std::to_string(m.beads.size()) + " beads touch the disk";
    results.push_back(r);
  };
  add("bead-line radius a, one disk wrapped (R = " + significant(R) + " mm, r_b = " + significant(rb) + " mm)", a,
      a_dem, "mm", reason);
  add("tension T against the closed form, one disk wrapped", T, t_dem, "N/mm", reason);
  add("tension T against EA (L/L0 − 1) of the wrap's length", EA * (length / L0 - 1), t_dem, "N/mm",
      "the spring law on the measured length L = " + significant(length, 9) + " mm, L0 = " + significant(L0, 9) +
          " mm; " + reason);
  add("contact force per bead against the closed form", F, f_dem, "N/mm", reason);
  CheckResult net = ctx.result(
      "net force of the membrane on the disk, over the force per bead", 0, norm(on_disk[0]) / F,
      ctx.spec.positive("net_force_tolerance"), "",
      "zero by symmetry; what is left is the relaxation's residual (run.tolerance of the mean contact force)");
  require_relaxed(net, run);
  results.push_back(net);
  std::ostringstream md;
  md << "### One disk wrapped by the bead chain: " << run.spec.name << "\n\n"
     << m.beads.size() << " beads of r_b = " << significant(rb) << " mm around a disk of R = " << significant(R)
     << " mm, EA = " << significant(EA) << " N/mm, L0 = " << significant(L0, 9)
     << " mm. Closed form: a = " << significant(a, 12) << " mm, T = " << significant(T, 9)
     << " N/mm, F = " << significant(F, 9) << " N/mm per bead; the line load F/l = " << significant(F / l, 9)
     << " N/mm² against the continuum P_v + T/a = " << significant(P + T / a, 9) << ".\n";
  ctx.extras.markdown.push_back(md.str());
  return results;
}

// The elastic APM of a scene of the bead-chain study, and its index among the scene's Models.
std::pair<std::shared_ptr<const dem::PressureModelSpec>, std::size_t> elastic_apm_of(const dem::SceneSpec& base,
                                                                                     const std::string& name) {
  for (std::size_t k = 0; k < base.models.size(); ++k)
    if (auto p = std::dynamic_pointer_cast<const dem::PressureModelSpec>(base.models[k]))
      if (p->skin.mode == dem::SkinMode::elastic && p->skin.rest_length_fraction) return {p, k};
  throw InputError(
      name + ": bead_chain_converges_to_apm needs an elastic atmospheric_pressure skin with rest_length_fraction");
}

// One bead size of the study: the APM on the packing inflated by r_b = fraction R_p, and the chain of the
// same EA and rest-length fraction laid on it.
std::pair<dem::SceneSpec, dem::SceneSpec> bead_chain_case(const dem::SceneSpec& base, const dem::PressureModelSpec& apm,
                                                          std::size_t at, double fraction,
                                                          double mean_particle_radius) {
  const double rb = fraction * mean_particle_radius;
  dem::SceneSpec inflated = base;
  auto skin = std::make_shared<dem::PressureModelSpec>(apm);
  skin->skin.inflation_mm = rb;
  inflated.models[at] = skin;
  dem::SceneSpec chained = base;
  auto chain = std::make_shared<dem::BeadChainSpec>();
  chain->pressure_MPa = apm.skin.pressure_MPa;
  chain->bead_radius_mm = rb;
  chain->skin_radius_mm = apm.skin.skin_radius_mm;
  chain->axial_stiffness_N_per_mm = apm.skin.axial_stiffness_N_per_mm;
  chain->rest_length_fraction = *apm.skin.rest_length_fraction;
  chain->mass = dem::BeadMass::quasi_static;
  chained.models[at] = chain;
  chained.name = base.name + "_bead_chain_" + significant(fraction, 3);
  return {inflated, chained};
}

std::vector<CheckResult> bead_chain_converges_to_apm(const CheckContext& ctx) {
  const double tol = ctx.spec.positive("tolerance_relative");
  const double order_min = ctx.spec.positive("order_min");
  const std::string reason = ctx.spec.string("reason");
  const io::TomlTable c = ctx.scenario.case_table();
  const auto fractions = c.numbers("bead_fractions");
  if (!fractions || fractions->size() < 2)
    c.fail("bead_fractions", "needs at least two bead radii (fractions of the mean particle radius)");
  std::vector<double> bead_fractions = *fractions;
  if (ctx.fast) bead_fractions.resize(2);
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### The bead chain converges to the APM's elastic skin: " << ctx.scenario.name
     << "\n\nEach scene's elastic APM skin (EA, L0 as a fraction of the initial length) against a bead chain of the "
        "same EA and "
        "rest-length fraction, laid on the APM skin of the packing inflated by r_b at the same R_s. Two references: "
        "the APM on "
        "the inflated packing (the same skin: the bead centres' line), and the plain APM (the limit r_b → 0). "
        "Deviations: the "
        "largest |ΔF_n| over the particle contacts, of the largest F_n; R_s of the chain = its mean tension / P_v. The "
        "APM's skin is "
        "rigid where it lies on a particle; the chain's beads press into it by their Hertz overlap δ, which shortens "
        "the chain by "
        "about 2π δ and, through T = EA (L/L0 − 1), moves the tension by EA 2π δ / L0. δ falls only as r_b^(1/3) (a "
        "bead's "
        "load is the line load times its spacing, and Hertz gives δ ∝ (F/√r_b)^(2/3)), so the deviation from the "
        "inflated APM "
        "stops falling once that compliance outweighs the polygon's error: the table shows δ beside it.\n";
  std::vector<io::PlotSeries> series;
  auto must_relax = [&](const SceneRun& r) {
    if (r.report.converged) return;
    CheckResult f = ctx.result(r.spec.name + " relaxed", 1, 0, 0, "", "every run of the study must relax");
    require_relaxed(f, r);
    results.push_back(f);
  };
  // Every run of the study side by side where cores are spare, the costliest (the finest chains) first;
  // the loop below reads them from the cache.
  std::vector<std::function<void()>> runs;
  for (auto fraction = bead_fractions.rbegin(); fraction != bead_fractions.rend(); ++fraction)
    for (const std::string& name : c.strings("scenes"))
      for (int chained : {1, 0})
        runs.push_back([&, name, chained, f = *fraction] {
          const dem::SceneSpec base = dem::read_scene(ctx.scenario.relative(name));
          const auto [apm, at] = elastic_apm_of(base, name);
          const auto both = bead_chain_case(base, *apm, at, f, mean_radius_of(base.particles));
          ctx.cache.scene(chained ? both.second : both.first);
        });
  for (const std::string& name : c.strings("scenes"))
    runs.push_back([&, name] { ctx.cache.scene(ctx.scenario.relative(name)); });
  ctx.cache.in_parallel(runs);
  for (const std::string& name : c.strings("scenes")) {
    const dem::SceneSpec base = dem::read_scene(ctx.scenario.relative(name));
    const auto [apm, at] = elastic_apm_of(base, name);
    const double Rp = mean_radius_of(base.particles);
    md << "\n| scene | r_b/R_p | beads | steps | bead overlap δ (mm) | ΔF_n vs inflated APM | ΔF_n vs APM | R_s chain "
          "(mm) | R_s APM (mm) | "
          "ΔR_s/R_s vs APM |\n|---|---|---|---|---|---|---|---|---|---|\n";
    const SceneRun& plain = ctx.cache.scene(base);
    const double Rs_apm = plain.final.scalar("atmospheric_pressure", dem::figure::skin_radius_mm).value_or(NAN);
    std::vector<double> x, e_same, e_limit, e_radius;
    for (double fraction : bead_fractions) {
      const auto [inflated, chained] = bead_chain_case(base, *apm, at, fraction, Rp);
      const SceneRun& same = ctx.cache.scene(inflated);
      const SceneRun& run = ctx.cache.scene(chained);
      const MembraneView m = membrane_of(run, chained.name);
      double mean_tension = 0;
      for (double t : m.tension) mean_tension += t / static_cast<double>(m.tension.size());
      const double Rs_chain = mean_tension / m.pressure;
      const std::size_t n = base.particles.size();
      x.push_back(fraction);
      e_same.push_back(contact_deviation(run.final, same.final, n));
      e_limit.push_back(contact_deviation(run.final, plain.final, n));
      e_radius.push_back(std::fabs(Rs_chain - Rs_apm) / Rs_apm);
      double overlap = 0;
      std::size_t touching = 0;
      for (const dem::SnapshotContact& k : run.final.contacts)
        if (k.i < n && k.j >= n) overlap += k.overlap, ++touching;
      md << "| " << base.name << " | " << significant(fraction, 3) << " | " << m.beads.size() << " | "
         << run.report.steps << " | " << significant(touching ? overlap / static_cast<double>(touching) : 0.0, 3)
         << " | " << significant(e_same.back(), 3) << " | " << significant(e_limit.back(), 3) << " | "
         << significant(Rs_chain, 7) << " | " << significant(Rs_apm, 7) << " | " << significant(e_radius.back(), 3)
         << " |\n";
      must_relax(run);
      must_relax(same);
    }
    must_relax(plain);
    // --fast stops at the two coarsest beads, where the chain is still far from the APM: only the order is judged.
    if (!ctx.fast)
      results.push_back(ctx.result(
          "ΔF_n against the APM on the inflated packing at r_b/R_p = " + significant(x.back(), 3) + ", " + base.name, 0,
          e_same.back(), tol, "", reason));
    CheckResult order = ctx.result(
        "order of convergence of F_n to the APM in r_b/R_p, " + base.name, order_min, log_log_slope(x, e_limit), 0, "",
        "the bead line lies r_b outside the skin, so the chain's forces differ from the APM's by O(r_b): "
        "first order, measured as the log-log slope over the bead sizes; at least " +
            significant(order_min) + " holds it to first order with room for the bead contacts' compliance");
    order.above = true;
    results.push_back(order);
    const double order_same = log_log_slope(x, e_same), order_radius = log_log_slope(x, e_radius);
    md << "\nOrders (log-log slopes) for " << base.name << ": ΔF_n vs APM " << significant(log_log_slope(x, e_limit), 3)
       << ", vs the inflated APM " << significant(order_same, 3) << ", ΔR_s " << significant(order_radius, 3) << ".\n";
    series.push_back({base.name + ": vs APM", x, e_limit, true, true, base.name});
    series.push_back({base.name + ": vs inflated APM", x, e_same, true, false, base.name});
  }
  ctx.extras.markdown.push_back(md.str());
  ctx.extras.figures.push_back({ctx.scenario.name + "_convergence", "Bead chain against the APM's elastic skin",
                                "bead radius / particle radius", "max |ΔF_n| / max F_n", true, true, series});
  return results;
}

std::vector<CheckResult> bead_chain_beam_bending(const CheckContext& ctx) {
  const io::TomlTable c = ctx.scenario.case_table();
  const protocols::BendingScene chain_scene =
      protocols::read_bending_scene(ctx.scenario.relative(c.string("bead_chain_scene")));
  if (!chain_scene.spec.bead_chain)
    c.fail("bead_chain_scene", "must be a bending scene with skin_mode = \"bead_chain\"");
  std::vector<CheckResult> results;
  std::ostringstream md;
  md << "### Beam bending with a bead-chain membrane: " << ctx.scenario.name
     << "\n\nEI from the first two load levels (Euler–Bernoulli, δ = F L³/(48 EI)), and the load at which a contact "
        "first opens.\n\n"
        "| beam | skin | EA (N/mm) | skin friction | EI (N·mm²/mm) | first opening (N/mm) | opened at | wall (s) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  std::vector<io::PlotSeries> curves;
  auto row = [&](const std::string& beam, const std::string& skin, const std::string& ea, const std::string& mu,
                 const protocols::BeamBendingResult& r) {
    std::ostringstream where;
    for (const auto& o : r.first_openings)
      where << o.i << '-' << o.j << (o.tensile_side ? " (tensile) " : " (compressed) ");
    md << "| " << beam << " | " << skin << " | " << ea << " | " << mu << " | " << significant(r.flexural_rigidity)
       << " | " << (r.first_opening_load ? significant(*r.first_opening_load) : "none") << " | " << where.str() << " | "
       << significant(r.seconds, 3) << " |\n";
    curves.push_back({beam + ", " + skin + (ea.empty() ? "" : " EA " + ea) + (mu.empty() ? "" : " μ_s " + mu),
                      r.deflection, r.load, true, true});
  };
  // --fast: no APM scenes and no friction sweep, and the first two EA values only (enough for the one
  // judged claim).
  const std::vector<std::string> apm_scenes = ctx.fast ? std::vector<std::string>{} : c.strings("apm_scenes");
  const std::vector<double> frictions =
      ctx.fast ? std::vector<double>{} : c.numbers("skin_friction").value_or(std::vector<double>{});
  auto stiffnesses = c.numbers("axial_stiffness_N_per_mm").value_or(std::vector<double>{});
  if (ctx.fast && stiffnesses.size() > 2) stiffnesses.resize(2);
  const dem::BeadChainSpec& base = *chain_scene.spec.bead_chain;
  // The sweeps: skin friction, then EA, each a change of the bead-chain scene's membrane.
  auto chain_spec = [&](double mu, double ea) {
    protocols::BeamBendingSpec spec = chain_scene.spec;
    auto chain = std::make_shared<dem::BeadChainSpec>(*spec.bead_chain);
    chain->skin_friction = mu;
    chain->axial_stiffness_N_per_mm = ea;
    spec.bead_chain = chain;
    return spec;
  };
  // Every test side by side where cores are spare, the stiffest membranes (the longest) first; read below.
  std::vector<std::function<void()>> tests;
  for (auto ea = stiffnesses.rbegin(); ea != stiffnesses.rend(); ++ea)
    tests.push_back([&, ea = *ea] { ctx.cache.bending(chain_spec(base.skin_friction, ea)); });
  for (double mu : frictions)
    tests.push_back([&, mu] { ctx.cache.bending(chain_spec(mu, base.axial_stiffness_N_per_mm)); });
  for (const std::string& file : apm_scenes)
    tests.push_back([&, file] { ctx.cache.bending(protocols::read_bending_scene(ctx.scenario.relative(file)).spec); });
  ctx.cache.in_parallel(tests);
  for (const std::string& file : apm_scenes) {
    const protocols::BendingScene s = protocols::read_bending_scene(ctx.scenario.relative(file));
    const auto& r = ctx.cache.bending(s.spec);
    const char* mode = s.spec.skin.mode == dem::SkinMode::fixed_radius      ? "APM fixed R_s"
                       : s.spec.skin.mode == dem::SkinMode::constant_length ? "APM constant length"
                                                                            : "APM elastic";
    row(s.name, mode,
        s.spec.skin.mode == dem::SkinMode::elastic ? significant(s.spec.skin.axial_stiffness_N_per_mm) : "", "", r);
  }
  auto bend_with = [&](double mu, double ea) -> const protocols::BeamBendingResult& {
    const auto& r = ctx.cache.bending(chain_spec(mu, ea));
    row(chain_scene.name, "bead chain", significant(ea), significant(mu), r);
    return r;
  };
  for (double mu : frictions) bend_with(mu, base.axial_stiffness_N_per_mm);
  std::vector<double> ei;
  for (double ea : stiffnesses) ei.push_back(bend_with(base.skin_friction, ea).flexural_rigidity);
  bool increasing = ei.size() >= 2;
  for (std::size_t k = 1; k < ei.size(); ++k) increasing = increasing && ei[k] > ei[k - 1];
  auto listed = [](const std::vector<double>& v) {
    std::string text;
    for (double x : v) text += (text.empty() ? "" : ", ") + significant(x);
    return text;
  };
  results.push_back(ctx.result("EI grows with the membrane's EA (" + listed(ei) + " N·mm²/mm for EA " +
                                   listed(stiffnesses) + " N/mm), " + chain_scene.name,
                               1, increasing ? 1 : 0, 0, "",
                               "the paper's experiments: a stiffer, less extensible skin makes a stiffer beam"));
  ctx.extras.markdown.push_back(md.str());
  ctx.extras.figures.push_back({ctx.scenario.name + "_load_deflection",
                                chain_scene.name + " and the APM skins: load against midspan deflection",
                                "deflection (mm)", "load (N/mm)", false, false, curves});
  return results;
}

}  // namespace vac::verify
