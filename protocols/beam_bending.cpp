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

namespace {

// One bending test over an engine, in its steps: the vacuum state (level 0), the levels one after
// another with the peak and the first opening bisected where they fall, then EI from the initial slope.
class BendingRun {
public:
  BendingRun(const BeamBendingSpec& spec, const std::function<void(std::size_t, const dem::RunProgress&)>& on_progress,
             const std::function<bool()>& stop_requested)
      : spec_(spec),
        start_time_(std::chrono::steady_clock::now()),
        l_(beam_layout(spec)),
        engine_(dem::make_engine(bending_scene_spec(spec))),
        on_progress_(on_progress),
        stop_requested_(stop_requested) {
    result_.span_mm = l_.span_mm;
    result_.height_mm = l_.height_mm;
  }
  BeamBendingResult run();

private:
  double deflection(const dem::Snapshot& s) const {
    double y = 0;
    for (std::size_t i : l_.bottom_mid) y += s.position[i].y / static_cast<double>(l_.bottom_mid.size());
    return 0.5 * (s.position[l_.left].y + s.position[l_.right].y) - y;
  }
  bool relax(std::size_t level);
  bool vacuum_state();
  void locate_peak(std::string relaxed_at, double lo, double hi);
  void apply(double value);
  double carried_load(const dem::Snapshot& s, double value) const;
  std::vector<ContactOpening> openings_in(const dem::Snapshot& s) const;
  void locate_opening(const std::string& closed_at, double lo, double hi, double load_at_lo, double load_at_hi,
                      std::vector<ContactOpening> opened_at_hi);
  void keep_snapshot(double level) {
    for (double s : spec_.snapshot_levels)
      if (std::fabs(s - level) <= 1e-12 * std::max(1.0, std::fabs(level))) result_.snapshots.push_back({level, state_});
  }
  void levels();
  void flexural_rigidity();

  const BeamBendingSpec& spec_;
  const std::chrono::steady_clock::time_point start_time_;  // the run's seconds include its set-up
  const BeamLayout l_;
  const std::unique_ptr<dem::Engine> engine_;
  const std::function<void(std::size_t, const dem::RunProgress&)>& on_progress_;
  const std::function<bool()>& stop_requested_;
  BeamBendingResult result_;
  dem::Snapshot state_;
  double deflection0_ = 0, vacuum_mean_contact_force_ = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> initial_contacts_;
  std::vector<Vec2> held_start_;  // displacement control: the loaded particles where the vacuum left them
};

// Under load control a level beyond the peak cannot come to rest: the run stops there and reports it.
bool BendingRun::relax(std::size_t level) {
  dem::RunObserver observer;
  if (on_progress_) observer.on_progress = [&](const dem::RunProgress& p) { on_progress_(level, p); };
  observer.stop_requested = stop_requested_;
  const dem::RunReport r = engine_->run(observer);
  if (r.interrupted) {
    result_.interrupted = true;
    return false;
  }
  if (!r.converged && level > 0 && spec_.control == BeamControl::load) {
    result_.unstable_level = level;
    return false;
  }
  if (!r.converged)
    throw dem::SimulationError("bending level " + std::to_string(level) + ": not relaxed to " +
                               format_number(spec_.relax.tolerance) + " in " + std::to_string(spec_.relax.max_steps) +
                               " steps (residual " + format_number(r.residual.max_relative) + ")");
  result_.steps.push_back(r.steps);
  return true;
}

// Level 0, the vacuum alone: the state every deflection is measured from and every opening against.
// False when interrupted before the beam relaxed (nothing to keep).
bool BendingRun::vacuum_state() {
  if (!relax(0)) return false;
  state_ = engine_->snapshot();
  deflection0_ = deflection(state_);
  result_.vacuum_state = state_;
  vacuum_mean_contact_force_ = state_.residual.mean_contact_force;
  if (spec_.control == BeamControl::load &&
      spec_.levels.back() < 100 * spec_.relax.tolerance * vacuum_mean_contact_force_)
    throw InputError("bending.levels: the largest load, " + format_number(spec_.levels.back()) +
                     " N/mm, is below what the "
                     "relaxation resolves, 100 x run.tolerance x the mean contact force under vacuum = " +
                     format_number(100 * spec_.relax.tolerance * vacuum_mean_contact_force_) +
                     " N/mm: raise the levels or lower run.tolerance");
  const std::size_t n_beam = l_.beam.size();
  for (const dem::SnapshotContact& c : state_.contacts)
    if (c.i < n_beam && c.j < n_beam) initial_contacts_.insert({c.i, c.j});
  result_.load.push_back(0);
  result_.deflection.push_back(0);
  keep_snapshot(0);
  if (spec_.control == BeamControl::displacement) {
    for (std::size_t i : l_.loaded) held_start_.push_back(state_.position[i]);
    engine_->add_supports(l_.loaded, dem::hold_y);
  }
  return true;
}

// The peak between a load that relaxed (the state `relaxed_at` holds) and one that found no
// equilibrium: bisected, every try from the last state that relaxed, until the bracket is within
// peak_tolerance of the peak. Each try that fails costs a level's step budget.
void BendingRun::locate_peak(std::string relaxed_at, double lo, double hi) {
  dem::RunObserver observer;
  observer.stop_requested = stop_requested_;
  // Bound: the bracket [lo, hi] halves each try, so after ceil(log2(1 / peak_tolerance)) + 1 tries it
  // is narrower than peak_tolerance of the load the search began at (at most 21 tries: the tolerance
  // is at least 1e-6). Usually it is within peak_tolerance of the peak (hi) long before; when every try
  // fails and hi falls towards lo = 0 (nothing holds, e.g. a vanishing vacuum), it never would be, and
  // the bracket found is the answer: the peak lies below that resolution.
  const int max_tries = static_cast<int>(std::ceil(std::log2(1.0 / spec_.peak_tolerance))) + 1;
  for (int tries = 0; tries < max_tries && hi - lo > spec_.peak_tolerance * hi; ++tries) {
    const double mid = 0.5 * (lo + hi);
    engine_->restore(relaxed_at);
    engine_->set_control("load_factor", mid);
    const dem::RunReport r = engine_->run(observer);
    if (r.interrupted) break;
    if (r.converged)
      lo = mid, relaxed_at = engine_->checkpoint();
    else
      hi = mid;
  }
  result_.peak_lower = lo;
  result_.peak_upper = hi;
}

// A level value applied: a load factor, or the loaded particles moved down by it.
void BendingRun::apply(double value) {
  if (spec_.control == BeamControl::load) {
    engine_->set_control("load_factor", value);
    return;
  }
  std::vector<Vec2> placed = held_start_;
  for (Vec2& p : placed) p.y -= value;
  engine_->place(l_.loaded, placed);
}

// The total load a level carries once relaxed.
double BendingRun::carried_load(const dem::Snapshot& s, double value) const {
  if (spec_.control == BeamControl::load) return value;
  double total = 0;
  const std::vector<Vec2> reaction = s.reactions();
  for (std::size_t i : l_.loaded) total += reaction[i].y;  // the hold pushes down: reaction < 0
  return -total;
}

std::vector<ContactOpening> BendingRun::openings_in(const dem::Snapshot& s) const {
  std::set<std::pair<std::uint32_t, std::uint32_t>> now;
  for (const dem::SnapshotContact& c : s.contacts) now.insert({c.i, c.j});
  std::vector<ContactOpening> opened;
  for (const auto& [i, j] : initial_contacts_) {
    if (now.count({i, j})) continue;
    const Vec2 mid = 0.5 * (s.position[i] + s.position[j]);
    opened.push_back({i, j, mid, mid.y < l_.y_mid});
  }
  return opened;
}

// The first opening between level values lo (every contact closed; the engine's state `closed_at`) and
// hi (one open), bisected like the peak: ceil(log2(1 / opening_tolerance)) + 1 tries at most, each from
// the closed state. A try that finds no equilibrium counts as open (past the peak, past the opening).
// The engine is left where it was.
void BendingRun::locate_opening(const std::string& closed_at, double lo, double hi, double load_at_lo,
                                double load_at_hi, std::vector<ContactOpening> opened_at_hi) {
  const std::string resume = engine_->checkpoint();
  dem::RunObserver observer;
  observer.stop_requested = stop_requested_;
  double load_lo = load_at_lo, load_hi = load_at_hi;
  const int max_tries = static_cast<int>(std::ceil(std::log2(1.0 / spec_.opening_tolerance))) + 1;
  for (int tries = 0; tries < max_tries && hi - lo > spec_.opening_tolerance * hi; ++tries) {
    const double mid = 0.5 * (lo + hi);
    engine_->restore(closed_at);
    apply(mid);
    const dem::RunReport r = engine_->run(observer);
    if (r.interrupted) break;
    const dem::Snapshot s = engine_->snapshot();
    std::vector<ContactOpening> opened = r.converged ? openings_in(s) : std::vector<ContactOpening>{};
    if (r.converged && opened.empty()) {
      lo = mid, load_lo = carried_load(s, mid);
    } else if (r.converged) {
      hi = mid, load_hi = carried_load(s, mid), opened_at_hi = std::move(opened);
    } else {
      hi = mid, load_hi = spec_.control == BeamControl::load ? mid : load_hi;
    }
  }
  engine_->restore(resume);
  result_.first_opening_load = load_hi;
  result_.opening_lower = load_lo;
  result_.first_openings = std::move(opened_at_hi);
}

// The levels in order, each relaxed from the last; the peak bisected where a load level finds no rest,
// the first opening where a level opens a contact.
void BendingRun::levels() {
  // The last relaxed state with every initial contact closed (an engine that cannot return to a state,
  // LAMMPS, reports the levels' bracket unbisected).
  const bool bisect = engine_->restartable();
  std::string last_closed = bisect ? engine_->checkpoint() : std::string();
  double last_closed_value = 0, last_closed_load = 0;
  for (std::size_t level = 0; level < spec_.levels.size(); ++level) {
    double total_load = 0;
    if (spec_.control == BeamControl::load) {
      const std::string before = engine_->checkpoint();
      engine_->set_control("load_factor", spec_.levels[level]);
      total_load = spec_.levels[level];
      if (!relax(level + 1)) {
        if (result_.unstable_level)
          locate_peak(before, level == 0 ? 0.0 : spec_.levels[level - 1], spec_.levels[level]);
        break;
      }
      state_ = engine_->snapshot();
    } else {
      std::vector<Vec2> placed = held_start_;
      for (Vec2& p : placed) p.y -= spec_.levels[level];
      engine_->place(l_.loaded, placed);
      if (!relax(level + 1)) break;
      state_ = engine_->snapshot();
      const std::vector<Vec2> reaction = state_.reactions();
      for (std::size_t i : l_.loaded) total_load += reaction[i].y;  // the hold pushes down: reaction < 0
      total_load = -total_load;
    }
    result_.load.push_back(total_load);
    result_.deflection.push_back(deflection(state_) - deflection0_);
    keep_snapshot(spec_.levels[level]);
    if (!result_.first_opening_load) {
      std::vector<ContactOpening> opened = openings_in(state_);
      if (opened.empty()) {
        if (bisect) last_closed = engine_->checkpoint();
        last_closed_value = spec_.levels[level], last_closed_load = total_load;
      } else if (!bisect) {
        result_.first_opening_load = total_load, result_.opening_lower = last_closed_load,
        result_.first_openings = std::move(opened);
      } else {
        locate_opening(last_closed, last_closed_value, spec_.levels[level], last_closed_load, total_load,
                       std::move(opened));
        if (result_.interrupted) break;
      }
    }
  }
}

// EI from the initial slope: the first two levels whose load the relaxation resolves, by least squares
// through the origin. A relaxed state leaves each particle an unbalanced force of up to tolerance x the
// mean contact force, so a load below 100 times that is not measured to 1 %: under displacement control
// the first levels may only set the beam onto its supports (under vacuum alone it contracts off them),
// and a huge beam's loads may be smaller than its residual forces.
void BendingRun::flexural_rigidity() {
  result_.resolved_load = 100 * spec_.relax.tolerance * vacuum_mean_contact_force_;
  std::vector<std::size_t> slope;
  for (std::size_t k = 1; k < result_.load.size() && slope.size() < 2; ++k)
    if (std::fabs(result_.load[k]) >= result_.resolved_load) slope.push_back(k);
  const double coefficient = spec_.loading == BeamLoading::three_point ? 1.0 / 48.0 : 23.0 / 1296.0;
  if (slope.empty()) {
    result_.flexural_rigidity = NAN;
    result_.linearity = NAN;
    return;
  }
  double fd = 0, dd = 0;
  for (std::size_t k : slope)
    fd += result_.load[k] * result_.deflection[k], dd += result_.deflection[k] * result_.deflection[k];
  result_.flexural_rigidity = coefficient * fd / dd * std::pow(result_.span_mm, 3);  // fd / dd: N/mm per mm
  result_.linearity = slope.size() < 2 ? NAN
                                       : (result_.deflection[slope[1]] / result_.load[slope[1]]) /
                                                 (result_.deflection[slope[0]] / result_.load[slope[0]]) -
                                             1;
  result_.slope_levels = slope;
}

BeamBendingResult BendingRun::run() {
  if (!vacuum_state()) return result_;  // interrupted before the beam relaxed under vacuum: nothing to keep
  levels();
  flexural_rigidity();
  state_ = engine_->snapshot();
  if (const dem::ModelFigures* skin = state_.model("atmospheric_pressure")) {
    if (const auto* v = skin->history(dem::figure::skin_length_mm)) result_.skin_lengths = *v;
    if (const auto* v = skin->history(dem::figure::skin_radius_mm)) result_.skin_radii = *v;
  }
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
  return std::move(result_);
}

}  // namespace

BeamBendingResult run_beam_bending(const BeamBendingSpec& spec,
                                   const std::function<void(std::size_t, const dem::RunProgress&)>& on_progress,
                                   const std::function<bool()>& stop_requested) {
  return BendingRun(spec, on_progress, stop_requested).run();
}

}  // namespace vac::protocols
