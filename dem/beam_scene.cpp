#include "dem/beam_scene.hpp"

#include <cmath>
#include <cstdio>

#include "analytic/input_error.hpp"
#include "analytic/skin.hpp"
#include "dem/run_output.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/svg_plot.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {
namespace {

std::vector<double> numbers(const io::TomlReader& r, const toml::table& t, const char* key, const std::string& path, bool required) {
  std::vector<double> v;
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) r.fail(t, path, "missing (an array of numbers is required)");
    return v;
  }
  const toml::array* a = n->as_array();
  if (!a) r.fail(*n, path, "must be an array of numbers");
  for (const toml::node& e : *a) {
    const auto x = e.value<double>();
    if (!x || !std::isfinite(*x)) r.fail(e, path, "must hold finite numbers");
    v.push_back(*x);
  }
  return v;
}

}  // namespace

bool is_bending_scene(const std::filesystem::path& file) {
  try {
    return io::TomlReader(file).root().get("bending") != nullptr;
  } catch (const io::TomlError&) {
    return false;  // the scene loader reports the parse error with its line
  }
}

BeamScene load_beam_scene(const std::filesystem::path& file) {
  const io::TomlReader r(file);
  const toml::table& root = r.root();
  r.only_keys(root, "", {"scene", "beam", "material", "skin", "bending", "run"});
  BeamScene scene;
  scene.name = file.stem().string();
  const toml::table empty;
  if (const toml::table* s = r.table(root, "scene", "scene", false)) {
    r.only_keys(*s, "scene", {"name", "title"});
    scene.name = r.string(*s, "name", "scene.name", scene.name);
  }
  BeamBendingSpec& b = scene.spec;
  const toml::table& beam = *r.table(root, "beam", "beam", true);
  r.only_keys(beam, "beam", {"rows", "columns", "radius_mm", "row_offset"});
  const long long rows = r.integer(beam, "rows", "beam.rows", 4), cols = r.integer(beam, "columns", "beam.columns", 20);
  if (rows < 2) r.fail(beam, "beam.rows", "must be at least 2");
  if (cols < 3) r.fail(beam, "beam.columns", "must be at least 3");
  b.rows = static_cast<std::size_t>(rows);
  b.columns = static_cast<std::size_t>(cols);
  b.radius_mm = r.number(beam, "radius_mm", "beam.radius_mm", 50);
  if (!(b.radius_mm > 0)) r.fail(beam, "beam.radius_mm", "must be positive");
  b.offset = r.choice(beam, "row_offset", "beam.row_offset", "odd", {"odd", "even"}) == "odd" ? RowOffset::shift_odd_rows
                                                                                             : RowOffset::shift_even_rows;
  const toml::table* mt = r.table(root, "material", "material", false);
  const toml::table& m = mt ? *mt : empty;
  r.only_keys(m, "material", {"density_kg_m3", "young_modulus_MPa", "poisson_ratio", "restitution", "friction"});
  b.density_t_per_mm3 = r.number(m, "density_kg_m3", "material.density_kg_m3", 1000) * 1e-12;
  b.contact.hertz.young_modulus_MPa = r.number(m, "young_modulus_MPa", "material.young_modulus_MPa", 3000);
  b.contact.hertz.poisson_ratio = r.number(m, "poisson_ratio", "material.poisson_ratio", 0.35);
  // Default e = 1: no contact dashpot. FIRE does the dissipating, and a dashpot on top of FIRE was seen to
  // stall the relaxation of a 4 x 40 beam at a residual of 1e-3.
  b.contact.damping_ratio = damping_ratio_from_restitution(r.number(m, "restitution", "material.restitution", 1.0));
  b.contact.friction = r.number(m, "friction", "material.friction", 0);
  if (!(b.contact.hertz.young_modulus_MPa > 0)) r.fail(m, "material.young_modulus_MPa", "must be positive");
  const toml::table& sk = *r.table(root, "skin", "skin", true);
  r.only_keys(sk, "skin", {"pressure_MPa", "skin_radius_mm", "skin_mode", "axial_stiffness_N_per_mm", "rest_length_mm",
                           "rest_length_fraction", "update_interval"});
  b.skin.pressure_MPa = r.number(sk, "pressure_MPa", "skin.pressure_MPa", 0.1);
  b.skin.skin_radius_mm = r.number(sk, "skin_radius_mm", "skin.skin_radius_mm", 40);
  if (!(b.skin.pressure_MPa > 0)) r.fail(sk, "skin.pressure_MPa", "must be positive");
  if (!(b.skin.skin_radius_mm > 0)) r.fail(sk, "skin.skin_radius_mm", "must be positive");
  const std::string mode = r.choice(sk, "skin_mode", "skin.skin_mode", "fixed", {"fixed", "constant_length", "elastic"});
  b.skin.mode = mode == "fixed" ? SkinMode::fixed_radius : mode == "constant_length" ? SkinMode::constant_length : SkinMode::elastic;
  if (b.skin.mode == SkinMode::elastic) {
    b.skin.axial_stiffness = r.number(sk, "axial_stiffness_N_per_mm", "skin.axial_stiffness_N_per_mm");
    if (!(b.skin.axial_stiffness > 0)) r.fail(sk, "skin.axial_stiffness_N_per_mm", "must be positive");
    // The rest length, directly or as a fraction of the skin length at skin_radius_mm on the undeformed beam.
    if (sk.get("rest_length_mm")) {
      b.skin.rest_length_mm = r.number(sk, "rest_length_mm", "skin.rest_length_mm");
    } else {
      const double fraction = r.number(sk, "rest_length_fraction", "skin.rest_length_fraction");
      if (!(fraction > 0 && fraction < 1)) r.fail(sk, "skin.rest_length_fraction", "must lie in (0, 1)");
      b.skin.rest_length_mm = -fraction;  // resolved against the beam's skin length below
    }
  }
  const long long k = r.integer(sk, "update_interval", "skin.update_interval", 1);
  if (k < 1) r.fail(sk, "skin.update_interval", "must be at least 1");
  b.skin.update_interval = static_cast<int>(k);
  const toml::table& bt = *r.table(root, "bending", "bending", true);
  r.only_keys(bt, "bending", {"loading", "control", "levels", "snapshot_levels"});
  b.loading = r.choice(bt, "loading", "bending.loading", "three_point", {"three_point", "four_point"}) == "three_point"
                  ? BeamLoading::three_point : BeamLoading::four_point;
  b.control = r.choice(bt, "control", "bending.control", "load", {"load", "displacement"}) == "load" ? BeamControl::load
                                                                                                  : BeamControl::displacement;
  b.levels = numbers(r, bt, "levels", "bending.levels", true);
  b.snapshot_levels = numbers(r, bt, "snapshot_levels", "bending.snapshot_levels", false);
  for (std::size_t i = 0; i < b.levels.size(); ++i)
    if (!(b.levels[i] > (i ? b.levels[i - 1] : 0.0))) r.fail(*bt.get("levels"), "bending.levels", "must be positive and increasing");
  const toml::table* rt = r.table(root, "run", "run", false);
  const toml::table& run = rt ? *rt : empty;
  r.only_keys(run, "run", {"tolerance", "max_steps_per_level", "threads", "time_step_safety"});
  b.relax.relaxation = Relaxation::fire;
  b.relax.tolerance = r.number(run, "tolerance", "run.tolerance", 1e-6);
  b.relax.max_steps = static_cast<std::uint64_t>(std::max(1LL, r.integer(run, "max_steps_per_level", "run.max_steps_per_level", 20000)));
  b.relax.threads = static_cast<int>(std::max(0LL, r.integer(run, "threads", "run.threads", 0)));
  b.relax.time_step_safety = r.number(run, "time_step_safety", "run.time_step_safety", 0.1);
  if (b.skin.mode == SkinMode::elastic && b.skin.rest_length_mm < 0) {
    const Packing beam_disks = beam_packing(b.rows, b.columns, b.radius_mm, b.offset);
    b.skin.rest_length_mm *= -skin_length(beam_disks, b.skin.skin_radius_mm);
  }
  return scene;
}

void write_bending_outputs(const std::filesystem::path& dir, const BeamScene& scene, const BeamBendingResult& res) {
  std::filesystem::create_directories(dir);
  io::write_file_atomically(dir / "load_deflection.csv", [&](std::ostream& out) {
    out << "# " << scene.name << ": midspan deflection (relative to the chord over the supports) against total load\n"
        << "load_N_per_mm,deflection_mm,relaxation_steps\n";
    char line[96];
    for (std::size_t k = 0; k < res.load.size(); ++k) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%llu\n", res.load[k], res.deflection[k],
                    static_cast<unsigned long long>(k < res.steps.size() ? res.steps[k] : 0));
      out << line;
    }
  });
  io::PlotFigure curve{"load_deflection", scene.name + ": load against midspan deflection", "deflection (mm)", "load (N/mm)",
                       false, false, {{"DEM", res.deflection, res.load, true, true}}};
  // The line of the initial stiffness, for reading EI off the plot.
  if (res.load.size() > 1 && res.deflection[1] > 0) {
    const double slope = res.load[1] / res.deflection[1];
    curve.series.push_back({"initial slope (EI)", {0, res.deflection.back()}, {0, slope * res.deflection.back()}, true, false});
  }
  io::write_file_atomically(dir / "load_deflection.svg", [&](std::ostream& out) { io::render_svg_plot(curve, out); });
  for (const BeamSnapshot& s : res.snapshots) {
    char name[64];
    std::snprintf(name, sizeof name, "network_F%.6g.svg", s.level);
    write_network_svg(dir / name, s.world);
  }
  io::write_file_atomically(dir / "bending.json", [&](std::ostream& out) {
    io::JsonWriter w(out);
    w.begin_object().field("scene", scene.name).field("span_mm", res.span_mm).field("height_mm", res.height_mm)
        .field("flexural_rigidity_N_mm2_per_mm", res.flexural_rigidity).field("linearity", res.linearity)
        .field("first_opening_load_N_per_mm", res.first_opening_load ? *res.first_opening_load : NAN)
        .field("unstable_level", res.unstable_level).field("wall_seconds", res.seconds);
    w.key("first_openings").begin_array();
    for (const ContactOpening& o : res.first_openings)
      w.begin_object().field("i", o.i).field("j", o.j).field("x", o.midpoint.x).field("y", o.midpoint.y)
          .field("tensile_side", o.tensile_side).end_object();
    w.end_array().key("load").begin_array();
    for (double v : res.load) w.value(v);
    w.end_array().key("deflection").begin_array();
    for (double v : res.deflection) w.value(v);
    w.end_array().end_object();
    out << '\n';
  });
}

}  // namespace vac::dem
