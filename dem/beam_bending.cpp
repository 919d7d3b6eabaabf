#include "dem/beam_bending.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "analytic/input_error.hpp"
#include "dem/contact_model.hpp"
#include "dem/simple_models.hpp"

namespace vac::dem {
namespace {

// The particles of a row nearest to x, one or two (two when x falls midway between them).
std::vector<std::size_t> nearest_in_row(const Packing& p, std::size_t row, std::size_t columns, double x) {
  std::vector<std::size_t> best;
  double d_best = INFINITY;
  for (std::size_t c = 0; c < columns; ++c) {
    const std::size_t i = row * columns + c;
    const double d = std::fabs(p[i].centre.x - x);
    if (d < d_best - 1e-9) best = {i}, d_best = d;
    else if (std::fabs(d - d_best) <= 1e-9) best.push_back(i);
  }
  return best;
}

}  // namespace

BeamBendingResult run_beam_bending(const BeamBendingSpec& spec,
                                   const std::function<void(std::size_t, const Simulation&)>& on_level) {
  if (spec.rows < 2) throw InputError("beam rows = " + std::to_string(spec.rows) + ": a beam needs at least 2 rows");
  if (spec.columns < 3) throw InputError("beam columns = " + std::to_string(spec.columns) + ": a beam needs at least 3");
  if (spec.levels.empty()) throw InputError("bending levels: give at least one load or displacement level");
  for (std::size_t k = 0; k < spec.levels.size(); ++k)
    if (!(spec.levels[k] > (k ? spec.levels[k - 1] : 0.0)))
      throw InputError("bending levels must be positive and increasing (level " + std::to_string(k) + " = " +
                       format_number(spec.levels[k]) + ")");
  const auto start_time = std::chrono::steady_clock::now();
  const double R = spec.radius_mm;
  const Packing beam = beam_packing(spec.rows, spec.columns, R, spec.offset);
  const std::size_t n_beam = beam.size();
  const std::size_t left = 0, right = spec.columns - 1;  // bottom end particles
  World world;
  for (const Disk& d : beam) world.particles.add(d.centre, d.radius, spec.density_t_per_mm3);
  for (std::size_t end : {left, right}) {
    world.particles.add(beam[end].centre - Vec2{0, 2 * R}, R, spec.density_t_per_mm3);
    world.particles.constraint.back() = hold_all;
  }
  BeamBendingResult result;
  result.span_mm = beam[right].centre.x - beam[left].centre.x;
  result.height_mm = beam[n_beam - 1].centre.y + R - (beam[0].centre.y - R);
  const double x_mid = 0.5 * (beam[left].centre.x + beam[right].centre.x);
  const double y_mid = 0.5 * (beam[0].centre.y + beam[n_beam - 1].centre.y);
  const std::vector<std::size_t> bottom_mid = nearest_in_row(beam, 0, spec.columns, x_mid);
  std::vector<std::size_t> loaded;
  if (spec.loading == BeamLoading::three_point) {
    loaded = nearest_in_row(beam, spec.rows - 1, spec.columns, x_mid);
  } else {
    for (double x : {beam[left].centre.x + result.span_mm / 3, beam[left].centre.x + 2 * result.span_mm / 3})
      for (std::size_t i : nearest_in_row(beam, spec.rows - 1, spec.columns, x)) loaded.push_back(i);
  }

  // The rollers leave the beam free to slide along x: one particle at midspan is held in x, which only
  // removes that rigid mode (the loads are symmetric, so its reaction is zero up to the residual).
  world.particles.constraint[bottom_mid[0]] |= hold_x;
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(spec.contact));
  PressureModelParameters skin = spec.skin;
  skin.members.resize(n_beam);
  for (std::size_t i = 0; i < n_beam; ++i) skin.members[i] = i;
  auto pressure = std::make_unique<PressureModel>(skin);
  PressureModel* pressure_model = pressure.get();
  models.push_back(std::move(pressure));
  std::vector<PointLoad> loads;
  for (std::size_t i : loaded) loads.push_back({i, {0, -1.0 / static_cast<double>(loaded.size())}});  // unit total
  auto point_loads = std::make_unique<PointLoadModel>(loads, 0);
  PointLoadModel* load_model = point_loads.get();
  load_model->set_factor(0);
  models.push_back(std::move(point_loads));
  models.push_back(std::make_unique<SupportModel>());
  Simulation sim(std::move(world), std::move(models), spec.relax, &spec.contact);

  auto deflection = [&](const World& w) {
    const auto& x = w.particles.position;
    double y = 0;
    for (std::size_t i : bottom_mid) y += x[i].y / static_cast<double>(bottom_mid.size());
    return 0.5 * (x[left].y + x[right].y) - y;
  };
  // Under load control a level beyond the peak cannot come to rest: the run stops there and reports it.
  auto relax = [&](std::size_t level) {
    const RunReport r = sim.run();
    if (!r.converged && level > 0 && spec.control == BeamControl::load) {
      result.unstable_level = level;
      return false;
    }
    if (!r.converged)
      throw SimulationError("bending level " + std::to_string(level) + ": not relaxed to " + format_number(spec.relax.tolerance) +
                            " in " + std::to_string(spec.relax.max_steps) + " steps (residual " +
                            format_number(r.residual.max_relative) + ")");
    result.steps.push_back(r.steps);
    if (on_level) on_level(level, sim);
    return true;
  };
  // Level 0: vacuum alone.
  relax(0);
  const double deflection0 = deflection(sim.world());
  std::set<std::pair<std::uint32_t, std::uint32_t>> initial_contacts;
  for (const ContactPair& c : sim.world().contacts.pairs())
    if (c.i < n_beam && c.j < n_beam) initial_contacts.insert({c.i, c.j});
  result.load.push_back(0);
  result.deflection.push_back(0);
  auto keep_snapshot = [&](double level) {
    for (double s : spec.snapshot_levels)
      if (std::fabs(s - level) <= 1e-12 * std::max(1.0, std::fabs(level))) result.snapshots.push_back({level, sim.world()});
  };
  keep_snapshot(0);
  std::vector<Vec2> held_start(loaded.size());
  if (spec.control == BeamControl::displacement) {
    for (std::size_t k = 0; k < loaded.size(); ++k) {
      sim.world().particles.constraint[loaded[k]] |= hold_y;
      held_start[k] = sim.world().particles.position[loaded[k]];
    }
  }
  for (std::size_t level = 0; level < spec.levels.size(); ++level) {
    double total_load = 0;
    if (spec.control == BeamControl::load) {
      load_model->set_factor(spec.levels[level]);
      total_load = spec.levels[level];
      if (!relax(level + 1)) break;
    } else {
      for (std::size_t k = 0; k < loaded.size(); ++k)
        sim.world().particles.position[loaded[k]].y = held_start[k].y - spec.levels[level];
      relax(level + 1);
      for (std::size_t i : loaded) total_load += sim.world().reaction[i].y;  // the hold pushes down: reaction < 0
      total_load = -total_load;
    }
    result.load.push_back(total_load);
    result.deflection.push_back(deflection(sim.world()) - deflection0);
    keep_snapshot(spec.levels[level]);
    if (!result.first_opening_load) {
      std::set<std::pair<std::uint32_t, std::uint32_t>> now;
      for (const ContactPair& c : sim.world().contacts.pairs()) now.insert({c.i, c.j});
      for (const auto& [i, j] : initial_contacts) {
        if (now.count({i, j})) continue;
        const Vec2 mid = 0.5 * (sim.world().particles.position[i] + sim.world().particles.position[j]);
        result.first_openings.push_back({i, j, mid, mid.y < y_mid});
      }
      if (!result.first_openings.empty()) result.first_opening_load = total_load;
    }
  }
  // EI from the first two levels (the initial slope), by least squares through the origin.
  const double coefficient = spec.loading == BeamLoading::three_point ? 1.0 / 48.0 : 23.0 / 1296.0;
  double fd = 0, dd = 0;
  for (std::size_t k = 1; k <= std::min<std::size_t>(2, result.load.size() - 1); ++k)
    fd += result.load[k] * result.deflection[k], dd += result.deflection[k] * result.deflection[k];
  const double stiffness = fd / dd;  // N/mm per mm of deflection
  result.flexural_rigidity = coefficient * stiffness * std::pow(result.span_mm, 3);
  if (result.load.size() > 2)
    result.linearity = (result.deflection[2] / result.load[2]) / (result.deflection[1] / result.load[1]) - 1;
  result.skin_lengths = pressure_model->length_history();
  result.skin_radii = pressure_model->radius_history();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace vac::dem
