#include "protocols/beam_bending.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/input_error.hpp"
#include "dem/figure_keys.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/point_load_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/models/support_model.hpp"
#include "dem/simulation_error.hpp"

namespace vac::protocols {
namespace {

// The particles of a row nearest to x, one or two (two when x falls midway between them).
std::vector<std::size_t> nearest_in_row(const Packing& p, std::size_t row, std::size_t columns, double x) {
  std::vector<std::size_t> best;
  double d_best = INFINITY;
  for (std::size_t c = 0; c < columns; ++c) {
    const std::size_t i = row * columns + c;
    const double d = std::fabs(p[i].centre.x - x);
    if (d < d_best - 1e-9)
      best = {i}, d_best = d;
    else if (std::fabs(d - d_best) <= 1e-9)
      best.push_back(i);
  }
  return best;
}

void check_spec(const BeamBendingSpec& spec) {
  if (spec.rows < 2) throw InputError("beam rows = " + std::to_string(spec.rows) + ": a beam needs at least 2 rows");
  if (spec.columns < 3)
    throw InputError("beam columns = " + std::to_string(spec.columns) + ": a beam needs at least 3");
  if (spec.levels.empty()) throw InputError("bending levels: give at least one load or displacement level");
  for (std::size_t k = 0; k < spec.levels.size(); ++k)
    if (!(spec.levels[k] > (k ? spec.levels[k - 1] : 0.0)))
      throw InputError("bending levels must be positive and increasing (level " + std::to_string(k) + " = " +
                       format_number(spec.levels[k]) + ")");
}

}  // namespace

BeamLayout beam_layout(const BeamBendingSpec& spec) {
  check_spec(spec);
  BeamLayout l;
  l.beam = beam_packing(spec.rows, spec.columns, spec.radius_mm, spec.offset);
  const double R = spec.radius_mm;
  const std::size_t n = l.beam.size();
  l.left = 0;
  l.right = spec.columns - 1;
  l.span_mm = l.beam[l.right].centre.x - l.beam[l.left].centre.x;
  l.height_mm = l.beam[n - 1].centre.y + R - (l.beam[0].centre.y - R);
  l.x_mid = 0.5 * (l.beam[l.left].centre.x + l.beam[l.right].centre.x);
  l.y_mid = 0.5 * (l.beam[0].centre.y + l.beam[n - 1].centre.y);
  l.bottom_mid = nearest_in_row(l.beam, 0, spec.columns, l.x_mid);
  if (spec.loading == BeamLoading::three_point) {
    l.loaded = nearest_in_row(l.beam, spec.rows - 1, spec.columns, l.x_mid);
  } else {
    for (double x : {l.beam[l.left].centre.x + l.span_mm / 3, l.beam[l.left].centre.x + 2 * l.span_mm / 3})
      for (std::size_t i : nearest_in_row(l.beam, spec.rows - 1, spec.columns, x)) l.loaded.push_back(i);
  }
  return l;
}

dem::SceneSpec bending_scene_spec(const BeamBendingSpec& spec, const std::string& name) {
  const BeamLayout l = beam_layout(spec);
  dem::SceneSpec scene;
  scene.name = name;
  scene.particles = l.beam;
  const std::size_t n_beam = l.beam.size();
  const double membrane =
      spec.bead_chain ? 2 * spec.bead_chain->bead_radius_mm : 0.0;  // between the beam and a support
  for (std::size_t end : {l.left, l.right})
    scene.particles.push_back({l.beam[end].centre - Vec2{0, 2 * spec.radius_mm + membrane}, spec.radius_mm});
  scene.material = spec.material;
  scene.run = spec.relax;
  scene.engine = spec.engine;
  auto contact = std::make_shared<dem::ContactModelSpec>();
  scene.models.push_back(contact);
  if (spec.bead_chain) {
    auto chain = std::make_shared<dem::BeadChainSpec>(*spec.bead_chain);
    chain->members.resize(n_beam);
    for (std::size_t i = 0; i < n_beam; ++i) chain->members[i] = i;
    scene.models.push_back(chain);
  } else {
    auto skin = std::make_shared<dem::PressureModelSpec>();
    skin->skin = spec.skin;
    skin->skin.record_history = true;  // the skin-mode checks read L and R_s of every update
    skin->members.resize(n_beam);
    for (std::size_t i = 0; i < n_beam; ++i) skin->members[i] = i;
    scene.models.push_back(skin);
  }
  auto loads = std::make_shared<dem::PointLoadModelSpec>();
  for (std::size_t i : l.loaded)
    loads->loads.push_back({i, {0, -1.0 / static_cast<double>(l.loaded.size())}});  // unit total
  loads->initial_factor = 0;
  scene.models.push_back(loads);
  auto supports = std::make_shared<dem::SupportModelSpec>();
  supports->particles = {n_beam, n_beam + 1};
  supports->hold = dem::hold_all;
  scene.models.push_back(supports);
  // The rollers leave the beam free to slide along x: one particle at midspan is held in x, which only
  // removes that rigid mode (the loads are symmetric, so its reaction is zero up to the residual).
  auto midspan = std::make_shared<dem::SupportModelSpec>();
  midspan->particles = {l.bottom_mid[0]};
  midspan->hold = dem::hold_x;
  scene.models.push_back(midspan);
  return scene;
}

BeamBendingResult run_beam_bending(const BeamBendingSpec& spec,
                                   const std::function<void(std::size_t, const dem::RunProgress&)>& on_progress,
                                   const std::function<bool()>& stop_requested) {
  const auto start_time = std::chrono::steady_clock::now();
  const BeamLayout l = beam_layout(spec);
  const std::size_t n_beam = l.beam.size();
  const std::unique_ptr<dem::Engine> engine = dem::make_engine(bending_scene_spec(spec));
  BeamBendingResult result;
  result.span_mm = l.span_mm;
  result.height_mm = l.height_mm;

  auto deflection = [&](const dem::Snapshot& s) {
    double y = 0;
    for (std::size_t i : l.bottom_mid) y += s.position[i].y / static_cast<double>(l.bottom_mid.size());
    return 0.5 * (s.position[l.left].y + s.position[l.right].y) - y;
  };
  // The peak between a load that relaxed (the state `relaxed_at` holds) and one that found no
  // equilibrium: bisected, every try from the last state that relaxed, until the bracket is within
  // peak_tolerance of the peak. Each try that fails costs a level's step budget.
  auto locate_peak = [&](dem::Engine& e, std::string relaxed_at, double lo, double hi) {
    dem::RunObserver observer;
    observer.stop_requested = stop_requested;
    // Bound: the bracket [lo, hi] halves each try, so after ceil(log2(1 / peak_tolerance)) + 1 tries it
    // is narrower than peak_tolerance of the load the search began at (at most 21 tries: the tolerance
    // is at least 1e-6). Usually it is within peak_tolerance of the peak (hi) long before; when every try
    // fails and hi falls towards lo = 0 (nothing holds, e.g. a vanishing vacuum), it never would be, and
    // the bracket found is the answer: the peak lies below that resolution.
    const int max_tries = static_cast<int>(std::ceil(std::log2(1.0 / spec.peak_tolerance))) + 1;
    for (int tries = 0; tries < max_tries && hi - lo > spec.peak_tolerance * hi; ++tries) {
      const double mid = 0.5 * (lo + hi);
      e.restore(relaxed_at);
      e.set_control("load_factor", mid);
      const dem::RunReport r = e.run(observer);
      if (r.interrupted) break;
      if (r.converged)
        lo = mid, relaxed_at = e.checkpoint();
      else
        hi = mid;
    }
    result.peak_lower = lo;
    result.peak_upper = hi;
  };
  // Under load control a level beyond the peak cannot come to rest: the run stops there and reports it.
  auto relax = [&](std::size_t level) {
    dem::RunObserver observer;
    if (on_progress) observer.on_progress = [&](const dem::RunProgress& p) { on_progress(level, p); };
    observer.stop_requested = stop_requested;
    const dem::RunReport r = engine->run(observer);
    if (r.interrupted) {
      result.interrupted = true;
      return false;
    }
    if (!r.converged && level > 0 && spec.control == BeamControl::load) {
      result.unstable_level = level;
      return false;
    }
    if (!r.converged)
      throw dem::SimulationError("bending level " + std::to_string(level) + ": not relaxed to " +
                                 format_number(spec.relax.tolerance) + " in " + std::to_string(spec.relax.max_steps) +
                                 " steps (residual " + format_number(r.residual.max_relative) + ")");
    result.steps.push_back(r.steps);
    return true;
  };
  // Level 0: vacuum alone.
  if (!relax(0)) return result;  // interrupted before the beam relaxed under vacuum: nothing to keep
  dem::Snapshot state = engine->snapshot();
  const double deflection0 = deflection(state);
  result.vacuum_state = state;
  const double vacuum_mean_contact_force = state.residual.mean_contact_force;
  if (spec.control == BeamControl::load && spec.levels.back() < 100 * spec.relax.tolerance * vacuum_mean_contact_force)
    throw InputError("bending.levels: the largest load, " + format_number(spec.levels.back()) +
                     " N/mm, is below what the "
                     "relaxation resolves, 100 x run.tolerance x the mean contact force under vacuum = " +
                     format_number(100 * spec.relax.tolerance * vacuum_mean_contact_force) +
                     " N/mm: raise the levels or lower run.tolerance");
  std::set<std::pair<std::uint32_t, std::uint32_t>> initial_contacts;
  for (const dem::SnapshotContact& c : state.contacts)
    if (c.i < n_beam && c.j < n_beam) initial_contacts.insert({c.i, c.j});
  result.load.push_back(0);
  result.deflection.push_back(0);
  auto keep_snapshot = [&](double level) {
    for (double s : spec.snapshot_levels)
      if (std::fabs(s - level) <= 1e-12 * std::max(1.0, std::fabs(level))) result.snapshots.push_back({level, state});
  };
  keep_snapshot(0);
  std::vector<Vec2> held_start;
  if (spec.control == BeamControl::displacement) {
    for (std::size_t i : l.loaded) held_start.push_back(state.position[i]);
    engine->add_supports(l.loaded, dem::hold_y);
  }
  // A level value applied (a load factor, or the loaded particles moved down by it), and the total load
  // it carries once relaxed.
  auto apply = [&](double value) {
    if (spec.control == BeamControl::load) {
      engine->set_control("load_factor", value);
      return;
    }
    std::vector<Vec2> placed = held_start;
    for (Vec2& p : placed) p.y -= value;
    engine->place(l.loaded, placed);
  };
  auto carried_load = [&](const dem::Snapshot& s, double value) {
    if (spec.control == BeamControl::load) return value;
    double total = 0;
    const std::vector<Vec2> reaction = s.reactions();
    for (std::size_t i : l.loaded) total += reaction[i].y;  // the hold pushes down: reaction < 0
    return -total;
  };
  auto openings_in = [&](const dem::Snapshot& s) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> now;
    for (const dem::SnapshotContact& c : s.contacts) now.insert({c.i, c.j});
    std::vector<ContactOpening> opened;
    for (const auto& [i, j] : initial_contacts) {
      if (now.count({i, j})) continue;
      const Vec2 mid = 0.5 * (s.position[i] + s.position[j]);
      opened.push_back({i, j, mid, mid.y < l.y_mid});
    }
    return opened;
  };
  // The first opening between level values lo (every contact closed; the engine's state `closed_at`) and
  // hi (one open), bisected like the peak: ceil(log2(1 / opening_tolerance)) + 1 tries at most, each from
  // the closed state. A try that finds no equilibrium counts as open (past the peak, past the opening).
  // The engine is left where it was.
  auto locate_opening = [&](const std::string& closed_at, double lo, double hi, double load_at_lo, double load_at_hi,
                            std::vector<ContactOpening> opened_at_hi) {
    const std::string resume = engine->checkpoint();
    dem::RunObserver observer;
    observer.stop_requested = stop_requested;
    double load_lo = load_at_lo, load_hi = load_at_hi;
    const int max_tries = static_cast<int>(std::ceil(std::log2(1.0 / spec.opening_tolerance))) + 1;
    for (int tries = 0; tries < max_tries && hi - lo > spec.opening_tolerance * hi; ++tries) {
      const double mid = 0.5 * (lo + hi);
      engine->restore(closed_at);
      apply(mid);
      const dem::RunReport r = engine->run(observer);
      if (r.interrupted) break;
      const dem::Snapshot s = engine->snapshot();
      std::vector<ContactOpening> opened = r.converged ? openings_in(s) : std::vector<ContactOpening>{};
      if (r.converged && opened.empty()) {
        lo = mid, load_lo = carried_load(s, mid);
      } else if (r.converged) {
        hi = mid, load_hi = carried_load(s, mid), opened_at_hi = std::move(opened);
      } else {
        hi = mid, load_hi = spec.control == BeamControl::load ? mid : load_hi;
      }
    }
    engine->restore(resume);
    result.first_opening_load = load_hi;
    result.opening_lower = load_lo;
    result.first_openings = std::move(opened_at_hi);
  };
  // The last relaxed state with every initial contact closed (an engine that cannot return to a state,
  // LAMMPS, reports the levels' bracket unbisected).
  const bool bisect = engine->restartable();
  std::string last_closed = bisect ? engine->checkpoint() : std::string();
  double last_closed_value = 0, last_closed_load = 0;
  for (std::size_t level = 0; level < spec.levels.size(); ++level) {
    double total_load = 0;
    if (spec.control == BeamControl::load) {
      const std::string before = engine->checkpoint();
      engine->set_control("load_factor", spec.levels[level]);
      total_load = spec.levels[level];
      if (!relax(level + 1)) {
        if (result.unstable_level)
          locate_peak(*engine, before, level == 0 ? 0.0 : spec.levels[level - 1], spec.levels[level]);
        break;
      }
      state = engine->snapshot();
    } else {
      std::vector<Vec2> placed = held_start;
      for (Vec2& p : placed) p.y -= spec.levels[level];
      engine->place(l.loaded, placed);
      if (!relax(level + 1)) break;
      state = engine->snapshot();
      const std::vector<Vec2> reaction = state.reactions();
      for (std::size_t i : l.loaded) total_load += reaction[i].y;  // the hold pushes down: reaction < 0
      total_load = -total_load;
    }
    result.load.push_back(total_load);
    result.deflection.push_back(deflection(state) - deflection0);
    keep_snapshot(spec.levels[level]);
    if (!result.first_opening_load) {
      std::vector<ContactOpening> opened = openings_in(state);
      if (opened.empty()) {
        if (bisect) last_closed = engine->checkpoint();
        last_closed_value = spec.levels[level], last_closed_load = total_load;
      } else if (!bisect) {
        result.first_opening_load = total_load, result.opening_lower = last_closed_load,
        result.first_openings = std::move(opened);
      } else {
        locate_opening(last_closed, last_closed_value, spec.levels[level], last_closed_load, total_load,
                       std::move(opened));
        if (result.interrupted) break;
      }
    }
  }
  // EI from the initial slope: the first two levels whose load the relaxation resolves, by least
  // squares through the origin. A relaxed state leaves each particle an unbalanced force of up to
  // tolerance x the mean contact force, so a load below 100 times that is not measured to 1 %: under
  // displacement control the first levels may only set the beam onto its supports (under vacuum alone
  // it contracts off them), and a huge beam's loads may be smaller than its residual forces.
  result.resolved_load = 100 * spec.relax.tolerance * vacuum_mean_contact_force;
  std::vector<std::size_t> slope;
  for (std::size_t k = 1; k < result.load.size() && slope.size() < 2; ++k)
    if (std::fabs(result.load[k]) >= result.resolved_load) slope.push_back(k);
  const double coefficient = spec.loading == BeamLoading::three_point ? 1.0 / 48.0 : 23.0 / 1296.0;
  if (slope.empty()) {
    result.flexural_rigidity = NAN;
    result.linearity = NAN;
  } else {
    double fd = 0, dd = 0;
    for (std::size_t k : slope)
      fd += result.load[k] * result.deflection[k], dd += result.deflection[k] * result.deflection[k];
    result.flexural_rigidity =
        coefficient * fd / dd * std::pow(result.span_mm, 3);  // fd / dd: N/mm per mm of deflection
    result.linearity = slope.size() < 2 ? NAN
                                        : (result.deflection[slope[1]] / result.load[slope[1]]) /
                                                  (result.deflection[slope[0]] / result.load[slope[0]]) -
                                              1;
    result.slope_levels = slope;
  }
  state = engine->snapshot();
  if (const dem::ModelFigures* skin = state.model("atmospheric_pressure")) {
    if (const auto* v = skin->history(dem::figure::skin_length_mm)) result.skin_lengths = *v;
    if (const auto* v = skin->history(dem::figure::skin_radius_mm)) result.skin_radii = *v;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace vac::protocols
