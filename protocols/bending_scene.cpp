#include "protocols/bending_scene.hpp"

#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/svg_plot.hpp"
#include "io/toml_reader.hpp"
#include "output/network_figure.hpp"

namespace vac::protocols {
namespace {

// A bending scene's skin radius when it gives none: 0.8 R_p (40 mm for the paper's 50 mm disks, as
// before the default followed the particles' size).
constexpr double default_skin_radius_fraction = 0.8;

}  // namespace

bool is_bending_scene(const std::filesystem::path& file) {
  try {
    const io::TomlReader reader(file);
    return reader.root().has("bending");
  } catch (const io::TomlError&) {
    return false;  // the scene reader reports the parse error with its line
  }
}

namespace {
BendingScene read_bending(const io::TomlReader& reader, const std::filesystem::path& file) {
  const io::TomlTable root = reader.root();
  root.only_keys({"scene", "beam", "material", "skin", "bending", "run"});
  BendingScene scene;
  scene.name = file.stem().string();
  if (const auto s = root.table("scene")) {
    s->only_keys({"name", "title"});
    scene.name = s->string("name", scene.name);
    s->string("title", "");
  }
  BeamBendingSpec& b = scene.spec;
  const io::TomlTable beam = root.required_table("beam");
  beam.only_keys({"rows", "columns", "radius_mm", "row_offset"});
  b.rows = static_cast<std::size_t>(beam.integer_in("rows", 4, 2, 100000));
  b.columns = static_cast<std::size_t>(beam.integer_in("columns", 20, 3, 1000000));
  if (b.rows * b.columns > max_packing_particles)
    beam.fail_here("rows x columns = " + std::to_string(b.rows * b.columns) + " is more than " +
                   std::to_string(max_packing_particles) + " particles");
  b.radius_mm = beam.positive("radius_mm", 50);
  b.offset = beam.choice("row_offset", "odd", {"odd", "even"}) == "odd" ? RowOffset::shift_odd_rows
                                                                        : RowOffset::shift_even_rows;
  // No contact dashpot by default: FIRE does the dissipating, and a dashpot only slows it (it also
  // lowers velocity Verlet's stability limit, which the contact Model's time-step bound includes:
  // dem/models/contact_model.hpp).
  dem::MaterialSpec material_defaults;
  material_defaults.restitution = 1.0;
  b.material = dem::read_material(root.table("material"), material_defaults);
  const io::TomlTable skin = root.required_table("skin");
  if (skin.has("skin_mode") && skin.string("skin_mode") == "bead_chain") {
    std::vector<std::string_view> keys(std::begin(dem::bead_chain_keys), std::end(dem::bead_chain_keys));
    keys.push_back("skin_mode");
    skin.only_keys(keys);
    auto chain = dem::read_bead_chain(skin, b.radius_mm, default_skin_radius_fraction);
    b.skin.pressure_MPa = chain->pressure_MPa;
    b.bead_chain = chain;
  } else {
    skin.only_keys(std::vector<std::string_view>(std::begin(dem::skin_keys), std::end(dem::skin_keys)));
    b.skin = dem::read_skin(skin, b.radius_mm, {}, default_skin_radius_fraction);
  }
  const io::TomlTable bt = root.required_table("bending");
  bt.only_keys({"loading", "control", "levels", "snapshot_levels", "snapshot_magnification", "peak_tolerance",
                "opening_tolerance"});
  b.loading = bt.choice("loading", "three_point", {"three_point", "four_point"}) == "three_point"
                  ? BeamLoading::three_point
                  : BeamLoading::four_point;
  b.control =
      bt.choice("control", "load", {"load", "displacement"}) == "load" ? BeamControl::load : BeamControl::displacement;
  const auto levels = bt.numbers("levels");
  if (!levels || levels->empty()) bt.fail("levels", "missing (an increasing array of load or displacement levels)");
  b.levels = *levels;
  for (std::size_t i = 0; i < b.levels.size(); ++i)
    if (!(b.levels[i] > (i ? b.levels[i - 1] : 0.0))) bt.fail("levels", "must be positive and increasing");
  b.snapshot_levels = bt.numbers("snapshot_levels").value_or(std::vector<double>{});
  b.snapshot_magnification = bt.positive("snapshot_magnification", 1.0);
  b.peak_tolerance = bt.positive("peak_tolerance", 0.01);
  // Below 1e-6 of the peak, the bracket is finer than the relaxations that decide each try resolve.
  if (b.peak_tolerance >= 1 || b.peak_tolerance < 1e-6)
    bt.fail("peak_tolerance",
            format_number(b.peak_tolerance) +
                " must lie in [1e-6, 1): a fraction of the peak load (each "
                "halving of the bracket costs a level's run; below 1e-6 the relaxations decide nothing finer)");
  b.opening_tolerance = bt.positive("opening_tolerance", 0.01);
  if (b.opening_tolerance >= 1 || b.opening_tolerance < 1e-6)
    bt.fail("opening_tolerance", format_number(b.opening_tolerance) +
                                     " must lie in [1e-6, 1): a fraction of the first opening's "
                                     "load (each halving of its bracket costs a level's run)");
  b.relax.relaxation = dem::Relaxation::fire;
  if (const auto run = root.table("run")) {
    run->only_keys({"tolerance", "max_steps_per_level", "threads", "time_step_safety", "engine"});
    b.relax.tolerance = run->positive("tolerance", 1e-6);
    b.relax.max_steps =
        static_cast<std::uint64_t>(run->integer_in("max_steps_per_level", 20000, 1, dem::max_run_steps));
    b.relax.threads = static_cast<int>(run->integer_in("threads", 0, 0, dem::max_threads));
    b.relax.time_step_safety = run->positive("time_step_safety", 0.1);
    if (b.relax.time_step_safety > 1)
      run->fail("time_step_safety",
                format_number(b.relax.time_step_safety) + " is above 1, beyond the stability limit");
    b.engine = run->choice("engine", "native", {"native", "lammps"});
  } else {
    b.relax.max_steps = 20000;
  }
  return scene;
}
}  // namespace

BendingScene read_bending_scene(const std::filesystem::path& file) { return read_bending(io::TomlReader(file), file); }

BendingScene read_bending_scene_text(std::string_view text, const std::filesystem::path& name) {
  return read_bending(io::TomlReader(text, name), name);
}

void write_bending_outputs(output::OutputDirectory& dir, const BendingScene& scene, const BeamBendingResult& res) {
  io::write_file_atomically(dir.file("load_deflection.csv"), [&](std::ostream& out) {
    out << "# " << scene.name << ": midspan deflection (relative to the chord over the supports) against total load\n"
        << "load_N_per_mm,deflection_mm,relaxation_steps\n";
    char line[96];
    for (std::size_t k = 0; k < res.load.size(); ++k) {
      std::snprintf(line, sizeof line, "%s,%s,%llu\n", format_number(res.load[k]).c_str(),
                    format_number(res.deflection[k]).c_str(),
                    static_cast<unsigned long long>(k < res.steps.size() ? res.steps[k] : 0));
      out << line;
    }
  });
  io::PlotFigure curve{"load_deflection",
                       scene.name + ": load against midspan deflection",
                       "deflection (mm)",
                       "load (N/mm)",
                       false,
                       false,
                       {{"DEM", res.deflection, res.load, true, true}}};
  // The line of the initial stiffness, for reading EI off the plot.
  if (res.load.size() > 1 && res.deflection[1] > 0) {
    const double slope = res.load[1] / res.deflection[1];
    curve.series.push_back(
        {"initial slope (EI)", {0, res.deflection.back()}, {0, slope * res.deflection.back()}, true, false});
  }
  io::write_file_atomically(dir.file("load_deflection.svg"),
                            [&](std::ostream& out) { io::render_svg_plot(curve, out); });
  for (const BeamSnapshot& s : res.snapshots) {
    char name[64];
    std::snprintf(name, sizeof name, "network_F%.6g.svg", s.level);
    const double m = scene.spec.snapshot_magnification;
    const std::string what = scene.spec.control == BeamControl::load
                                 ? "load " + significant(s.level) + " N/mm"
                                 : "midspan displacement " + significant(s.level) + " mm";
    output::write_network_svg(
        dir.file(name),
        output::network_of(
            s.state,
            scene.name + ": " + what + (m != 1 ? ", displacements from the vacuum state x " + significant(m) : ""),
            &res.vacuum_state, m));
  }
  io::write_file_atomically(dir.file("bending.json"), [&](std::ostream& out) {
    io::JsonWriter w(out);
    w.begin_object()
        .field("scene", scene.name)
        .field("span_mm", res.span_mm)
        .field("height_mm", res.height_mm)
        .field("flexural_rigidity_N_mm2_per_mm", res.flexural_rigidity)
        .field("linearity", res.linearity)
        .field("first_opening_load_N_per_mm", res.first_opening_load ? *res.first_opening_load : NAN)
        .field("first_opening_lower_N_per_mm", res.opening_lower)
        .field("opening_tolerance", scene.spec.opening_tolerance)
        .field("skin_radius_mm", scene.spec.skin_radius_mm())
        .field("unstable_level", res.unstable_level)
        .field("peak_load_lower_N_per_mm", res.peak_lower)
        .field("peak_load_upper_N_per_mm", res.peak_upper)
        .field("wall_seconds", res.seconds);
    w.key("first_openings").begin_array();
    for (const ContactOpening& o : res.first_openings)
      w.begin_object()
          .field("i", o.i)
          .field("j", o.j)
          .field("x", o.midpoint.x)
          .field("y", o.midpoint.y)
          .field("tensile_side", o.tensile_side)
          .end_object();
    w.end_array().key("load").begin_array();
    for (double v : res.load) w.value(v);
    w.end_array().key("deflection").begin_array();
    for (double v : res.deflection) w.value(v);
    w.end_array().end_object();
    out << '\n';
  });
}

}  // namespace vac::protocols
