// The DEM's speed against its accuracy where a user waits (issue 16): the EI and the first opening load
// of the 4 x 40 bending beam, and the contact forces of a 1e4-disk packing under the APM. Each
// setting (contact stiffness, relaxation tolerance, APM update interval, time-step safety) runs
// `repeats` times; its cost is the median wall time with the steps and particle-steps beside it (the
// results are bit-identical from run to run, so only the time varies). Its error is against the
// tightest setting of the same study. Prints Markdown: every setting, the Pareto front (no other setting
// both cheaper and more accurate) and the cheapest setting for each target accuracy, 1e-2 to 1e-6, then
// the thread count on that setting.
//
//   speed_accuracy_study [--repeats 3] [--disks 10000] [--only beam|packing]
//
// A long study (minutes): ctest runs it only under the label `long` (make test-long), with fewer disks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/damping_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "protocols/bending_scene.hpp"

namespace {

using namespace vac;

struct Setting {
  double young_modulus_MPa, tolerance, time_step_safety;
  int update_interval, threads;
};

struct Outcome {
  Setting setting;
  double seconds = 0;         // median wall time
  std::uint64_t steps = 0;    // of one run
  double particle_steps = 0;  // steps x bodies
  double error = 0;           // against the reference setting
  std::string figures;        // what was measured, for the table
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string format(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// --- the 4 x 40 beam -------------------------------------------------------------------------------

struct BeamFigures {
  double ei = 0, first_opening = NAN;
  double seconds = 0;
  std::uint64_t steps = 0;
  std::size_t bodies = 0;
};

BeamFigures bend(const protocols::BendingScene& scene, const Setting& s) {
  protocols::BeamBendingSpec spec = scene.spec;
  // Up to the first opening (3 N/mm at the defaults) and one level past it; the peak is another study.
  spec.levels = {0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5};
  spec.snapshot_levels.clear();
  spec.material.young_modulus_MPa = s.young_modulus_MPa;
  spec.relax.tolerance = s.tolerance;
  spec.relax.time_step_safety = s.time_step_safety;
  spec.relax.threads = s.threads;
  spec.skin.update_interval = s.update_interval;
  const protocols::BeamBendingResult r = protocols::run_beam_bending(spec);
  BeamFigures f;
  f.ei = r.flexural_rigidity;
  f.first_opening = r.first_opening_load.value_or(NAN);
  f.seconds = r.seconds;
  for (std::uint64_t n : r.steps) f.steps += n;
  f.bodies = r.vacuum_state.size();
  return f;
}

// --- the packing -----------------------------------------------------------------------------------

// A hexagonal patch of disks of R = 50 mm, every neighbour pair touching. Not polydisperse, though the
// issue asked for it: with radii of different sizes on a lattice the pairs start overlapping by
// different amounts, and how many of them stay closed depends on the contact stiffness (at 1000
// disks, radii 50-50.1 mm, 2874 contacts at E = 3000 MPa and 2060 at 3e5), so the settings would
// not be compared on one network. A generator of polydisperse packings in contact without overlap
// is the missing piece.
Packing lattice_patch(std::size_t n) {
  const double R = 50;
  const std::size_t columns =
      static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n) * 2 / std::sqrt(3.0))));
  Packing p;
  for (std::size_t k = 0; k < n; ++k) {
    const double row = static_cast<double>(k / columns), col = static_cast<double>(k % columns);
    p.push_back({{2 * R * (col + 0.5 * static_cast<double>((k / columns) % 2)), 2 * R * std::sqrt(3.0) / 2 * row}, R});
  }
  return p;
}

// A polydisperse packing: radii uniform in [0.99 R, 1.01 R] on a hexagonal lattice of spacing 2.02 R, so
// no pair overlaps at the start and the APM must press the packing together before the pairs touch.
Packing polydisperse_gas(std::size_t n) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.99, 1.01);
  Packing p = lattice_patch(n);
  for (Disk& d : p) d.centre = 1.01 * d.centre, d.radius *= u(rng);
  return p;
}

struct PackingFigures {
  Packing final;                                                 // the relaxed packing
  std::map<std::pair<std::size_t, std::size_t>, double> forces;  // N/mm by (i, j)
  double seconds = 0;
  std::uint64_t steps = 0;
  bool converged = false;
};

PackingFigures press(const Packing& packing, const Setting& s, double pressure_MPa = 0.1) {
  dem::SceneSpec scene;
  scene.name = "speed_accuracy_packing";
  scene.particles = packing;
  scene.material.young_modulus_MPa = s.young_modulus_MPa;
  scene.material.restitution = 1;
  scene.models.push_back(std::make_shared<dem::ContactModelSpec>());
  auto skin = std::make_shared<dem::PressureModelSpec>();
  skin->skin.pressure_MPa = pressure_MPa;
  skin->skin.skin_radius_mm = 40;
  skin->skin.update_interval = s.update_interval;
  scene.models.push_back(skin);
  scene.run.tolerance = s.tolerance;
  scene.run.time_step_safety = s.time_step_safety;
  scene.run.threads = s.threads;
  scene.run.max_steps = 400000;
  auto engine = dem::make_engine(scene, "native");
  const dem::RunReport report = engine->run({});
  PackingFigures f;
  const dem::Snapshot state = engine->snapshot();
  for (const auto& c : state.contacts) f.forces[{c.i, c.j}] = c.normal_force;
  for (std::size_t i = 0; i < state.size(); ++i) f.final.push_back({state.position[i], state.radius[i]});
  f.seconds = report.wall_seconds;
  f.steps = report.steps;
  f.converged = report.converged;
  return f;
}

double force_error(const PackingFigures& f, const PackingFigures& reference) {
  double largest = 0, worst = 0;
  for (const auto& [key, F] : reference.forces) largest = std::max(largest, F);
  for (const auto& [key, F] : reference.forces) {
    const auto it = f.forces.find(key);
    worst = std::max(worst, std::fabs((it == f.forces.end() ? 0.0 : it->second) - F));
  }
  for (const auto& [key, F] : f.forces)
    if (!reference.forces.count(key)) worst = std::max(worst, F);
  return worst / largest;
}

// --- reporting -------------------------------------------------------------------------------------

void report(const std::string& title, const std::string& error_meaning, std::vector<Outcome> rows) {
  std::printf("\n## %s\n\nError: %s\n\n", title.c_str(), error_meaning.c_str());
  std::printf(
      "| E (MPa) | tolerance | APM every k steps | dt safety | steps | particle-steps | median wall (s) | error | "
      "figures |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::sort(rows.begin(), rows.end(), [](const Outcome& a, const Outcome& b) { return a.seconds < b.seconds; });
  for (const Outcome& o : rows)
    std::printf("| %s | %s | %d | %s | %llu | %s | %s | %s | %s |\n", format(o.setting.young_modulus_MPa).c_str(),
                format(o.setting.tolerance).c_str(), o.setting.update_interval,
                format(o.setting.time_step_safety).c_str(), static_cast<unsigned long long>(o.steps),
                format(o.particle_steps).c_str(), format(o.seconds).c_str(), format(o.error).c_str(),
                o.figures.c_str());
  // The Pareto front: in order of cost, each setting more accurate than every cheaper one.
  std::printf("\nPareto front (cost, error):");
  double best = INFINITY;
  for (const Outcome& o : rows)
    if (o.error < best) {
      best = o.error;
      std::printf(" (%s s, %s)", format(o.seconds).c_str(), format(o.error).c_str());
    }
  std::printf(
      "\n\n| target accuracy | cheapest setting that meets it | median wall (s) | error |\n|---|---|---|---|\n");
  for (double target : {1e-2, 1e-3, 1e-4, 1e-6}) {
    const Outcome* pick = nullptr;
    for (const Outcome& o : rows)
      if (o.error <= target && (!pick || o.seconds < pick->seconds)) pick = &o;
    if (pick)
      std::printf("| %s | E %s MPa, tolerance %s, APM every %d, dt safety %s | %s | %s |\n", format(target).c_str(),
                  format(pick->setting.young_modulus_MPa).c_str(), format(pick->setting.tolerance).c_str(),
                  pick->setting.update_interval, format(pick->setting.time_step_safety).c_str(),
                  format(pick->seconds).c_str(), format(pick->error).c_str());
    else
      std::printf("| %s | none of these settings (the reference's own accuracy bounds it) | | |\n",
                  format(target).c_str());
  }
}

template <class Run>
Outcome measure(const Setting& s, int repeats, Run&& run) {
  std::vector<double> times;
  Outcome o{s, 0, 0, 0, 0, {}};
  for (int k = 0; k < repeats; ++k) times.push_back(run(o));
  o.seconds = median(times);
  return o;
}

// A packing pressed by one setting, `repeats` times, against the reference's forces.
Outcome measure_pressing(const Packing& packing, const Setting& s, double pressure_MPa, const PackingFigures& reference,
                         int repeats) {
  return measure(s, repeats, [&](Outcome& o) {
    const PackingFigures f = press(packing, s, pressure_MPa);
    o.steps = f.steps;
    o.particle_steps = static_cast<double>(f.steps) * static_cast<double>(packing.size());
    o.error = f.converged ? force_error(f, reference) : INFINITY;
    o.figures = std::to_string(f.forces.size()) + " contacts" + (f.converged ? "" : ", not relaxed");
    return f.seconds;
  });
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  std::size_t disks = 10000;
  std::string only;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--repeats" && a + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--disks" && a + 1 < argc)
      disks = static_cast<std::size_t>(std::max(3, std::atoi(argv[++a])));
    else if (arg == "--only" && a + 1 < argc)
      only = argv[++a];
    else {
      std::fprintf(stderr, "usage: %s [--repeats 3] [--disks 10000] [--only beam|packing]\n", argv[0]);
      return 2;
    }
  }
  try {
    std::printf(
        "# Speed against accuracy (issue 16)\n\nMedians of %d runs each; 1 thread unless the thread table says "
        "otherwise.\n",
        repeats);
    if (only.empty() || only == "beam") {
      const protocols::BendingScene scene = protocols::read_bending_scene_text(
          "[scene]\nname = \"beam_bending_4x40\"\n[beam]\nrows = 4\ncolumns = 40\nradius_mm = 50.0\n[material]\n"
          "young_modulus_MPa = 3000.0\n[skin]\npressure_MPa = 0.1\nskin_radius_mm = 40.0\n[bending]\nloading = "
          "\"three_point\"\n"
          "control = \"load\"\nlevels = [0.5]\n[run]\ntolerance = 1e-6\nmax_steps_per_level = 200000\n",
          "beam_bending_4x40.toml");
      const Setting reference_setting{3000, 1e-9, 0.1, 1, 1};
      const BeamFigures reference = bend(scene, reference_setting);
      if (!std::isfinite(reference.ei) || std::isnan(reference.first_opening)) {
        std::fprintf(stderr, "speed_accuracy_study: the beam's reference setting measured no EI or no first opening\n");
        return 1;
      }
      std::printf(
          "\nBeam reference (E 3000 MPa, tolerance 1e-9, APM every step, dt safety 0.1): EI %s N mm^2/mm, first "
          "opening %s N/mm, %llu steps, %s s\n",
          format(reference.ei, 8).c_str(), format(reference.first_opening).c_str(),
          static_cast<unsigned long long>(reference.steps), format(reference.seconds).c_str());
      std::vector<Outcome> rows;
      for (double tolerance : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8})
        for (int interval : {1, 10, 100})
          for (double safety : {0.1, 0.3, 0.6}) {
            const Setting s{3000, tolerance, safety, interval, 1};
            rows.push_back(measure(s, repeats, [&](Outcome& o) {
              const BeamFigures f = bend(scene, s);
              o.steps = f.steps;
              o.particle_steps = static_cast<double>(f.steps) * static_cast<double>(f.bodies);
              const double opening =
                  f.first_opening == reference.first_opening ? 0.0
                  : std::isnan(f.first_opening)
                      ? INFINITY
                      : std::fabs(f.first_opening - reference.first_opening) / reference.first_opening;
              o.error = std::max(std::fabs(f.ei - reference.ei) / reference.ei, opening);
              o.figures = "EI " + format(f.ei, 6) + ", opens at " + format(f.first_opening);
              return f.seconds;
            }));
          }
      report(
          "The 4 x 40 beam, three-point bending to 3.5 N/mm",
          "the larger of |EI - EI_ref| / EI_ref and the first opening load's relative change (0 when it opens at the "
          "reference's level; the levels are 0.5 N/mm apart there, so a changed level is an error of at least 0.17)",
          rows);
    }
    if (only.empty() || only == "packing") {
      const Packing packing = lattice_patch(disks);
      const Setting reference_setting{30000, 1e-9, 0.1, 1, 1};
      const PackingFigures reference = press(packing, reference_setting);
      if (!reference.converged || reference.forces.empty()) {
        std::fprintf(stderr, "speed_accuracy_study: the packing's reference setting did not relax\n");
        return 1;
      }
      std::printf(
          "\nPacking reference (%zu disks, E 3e4 MPa, tolerance 1e-9, APM every step, dt safety 0.1): %zu contacts, "
          "%llu steps, %s s, %s\n",
          disks, reference.forces.size(), static_cast<unsigned long long>(reference.steps),
          format(reference.seconds).c_str(), reference.converged ? "relaxed" : "NOT relaxed");
      std::vector<Outcome> rows;
      for (double E : {3000.0, 30000.0})
        for (double tolerance : {1e-3, 1e-4, 1e-6, 1e-8})
          for (int interval : {1, 10})
            for (double safety : {0.1, 0.3}) {
              const Setting s{E, tolerance, safety, interval, 1};
              rows.push_back(measure_pressing(packing, s, 0.1, reference, repeats));
            }
      report(
          "A hexagonal patch under the APM (" + std::to_string(disks) + " disks of 50 mm, R_s 40 mm)",
          "the largest |F_n - F_n,ref| over the contacts, over the largest reference force; the reference has the "
          "stiffer contact (E 3e4 MPa), so at E 3000 MPa the error holds the compliance error as well as the solver's",
          rows);
      // A polydisperse packing, settled once under 0.1 MPa, then loaded to 0.12 MPa by every setting: the
      // settings start from one state and end near one equilibrium (on a packing that had to rearrange
      // to jam, their different paths would end in different jammed states).
      const PackingFigures settled = press(polydisperse_gas(disks), {30000, 1e-8, 0.1, 10, 1});
      if (!settled.converged) {
        std::fprintf(stderr, "speed_accuracy_study: the polydisperse packing did not settle\n");
        return 1;
      }
      // The APM every 10 steps even here: at 1e-9 the packing moves nothing in 10 steps, and every step
      // would cost 4 times as much over the ~1e5 steps this tolerance takes.
      const PackingFigures loaded = press(settled.final, {30000, 1e-9, 0.1, 10, 1}, 0.12);
      std::printf(
          "\nPolydisperse reference (%zu disks, radii 49.5-50.5 mm, settled under 0.1 MPa in %llu steps, %s s: %zu "
          "contacts; loaded to 0.12 MPa with E 3e4 MPa, tolerance 1e-9, APM every 10 steps: %zu contacts, %llu steps, "
          "%s s, %s)\n",
          disks, static_cast<unsigned long long>(settled.steps), format(settled.seconds).c_str(), settled.forces.size(),
          loaded.forces.size(), static_cast<unsigned long long>(loaded.steps), format(loaded.seconds).c_str(),
          loaded.converged ? "relaxed" : "NOT relaxed");
      std::vector<Outcome> loading;
      for (double tolerance : {1e-3, 1e-4, 1e-6, 1e-8})
        for (int interval : {1, 10})
          for (double safety : {0.1, 0.3}) {
            // Tolerance 1e-8 takes ~1e5 steps: once, with the cheaper interval and safety.
            if (tolerance < 1e-7 && (interval != 10 || safety != 0.3)) continue;
            const Setting s{30000, tolerance, safety, interval, 1};
            loading.push_back(measure_pressing(settled.final, s, 0.12, loaded, repeats));
          }
      report(
          "A polydisperse packing loaded from 0.1 to 0.12 MPa (" + std::to_string(disks) +
              " disks, R_s 40 mm, E 3e4 MPa)",
          "the largest |F_n - F_n,ref| over the contacts, over the largest reference force (the solver's error alone: "
          "every setting has the reference's stiffness)",
          loading);
      // Threads: the same result (bit-identical), another cost.
      std::printf(
          "\n| threads | median wall (s), E 30000 MPa, tolerance 1e-4, APM every 10, dt safety 0.3 |\n|---|---|\n");
      for (int threads : {1, 2}) {
        const Setting s{30000, 1e-4, 0.3, 10, threads};
        const Outcome o = measure(s, repeats, [&](Outcome&) { return press(packing, s).seconds; });
        std::printf("| %d | %s |\n", threads, format(o.seconds).c_str());
      }
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "speed_accuracy_study: %s\n", e.what());
    return 2;
  }
  return 0;
}
