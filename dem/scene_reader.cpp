#include "dem/scene_reader.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/packing_generators.hpp"
#include "analytic/sphere_packings.hpp"
#include "dem/contact_list.hpp"
#include "dem/model_registry.hpp"
#include "io/disk_csv.hpp"
#include "io/sphere_csv.hpp"

namespace vac::dem {
namespace {

using io::TomlTable;

Packing read_particles(const TomlTable& t) {
  const std::string source = t.choice("source", "generator", {"generator", "csv", "inline"});
  if (source == "generator") {
    const std::string g = t.choice("generator", {"triangle", "hexagon", "beam", "cluster"});
    if (g == "cluster") {
      t.only_keys({"source", "generator", "count", "radius_min_mm", "radius_max_mm", "seed", "max_initial_overlap"});
      try {
        return grown_cluster(
            static_cast<std::size_t>(t.integer_in("count", 1, static_cast<long long>(max_packing_particles))),
            t.positive("radius_min_mm"), t.positive("radius_max_mm"),
            static_cast<std::uint64_t>(t.integer_in("seed", 1, 0, 1LL << 62)));
      } catch (const io::TomlError&) {
        throw;
      } catch (const InputError& e) {
        t.fail_here(e.what());
      }
    }
    if (g == "triangle") t.only_keys({"source", "generator", "radius_mm", "max_initial_overlap"});
    if (g == "hexagon") t.only_keys({"source", "generator", "radius_mm", "rings", "max_initial_overlap"});
    if (g == "beam")
      t.only_keys({"source", "generator", "radius_mm", "rows", "columns", "row_offset", "max_initial_overlap"});
    const double radius = t.positive("radius_mm", 50);
    try {
      if (g == "triangle") return triangle_packing(radius);
      if (g == "hexagon")
        return hexagon_packing(
            static_cast<std::size_t>(t.integer_in("rings", 1, 1, static_cast<long long>(max_hexagon_rings))), radius);
      const long long rows = t.integer_in("rows", 1, static_cast<long long>(max_packing_particles));
      const long long columns = t.integer_in("columns", 1, static_cast<long long>(max_packing_particles));
      if (rows * columns > static_cast<long long>(max_packing_particles))
        t.fail_here("rows x columns = " + std::to_string(rows * columns) + " is more than " +
                    std::to_string(max_packing_particles) + " particles");
      const std::string offset = t.choice("row_offset", "odd", {"odd", "even"});
      return beam_packing(static_cast<std::size_t>(rows), static_cast<std::size_t>(columns), radius,
                          offset == "odd" ? RowOffset::shift_odd_rows : RowOffset::shift_even_rows);
    } catch (const io::TomlError&) {
      throw;
    } catch (const InputError& e) {
      t.fail_here(e.what());
    }
  }
  if (source == "csv") {
    t.only_keys({"source", "file", "max_initial_overlap"});
    const std::string file = t.string("file");
    try {
      return read_disks_csv(t.reader().file().parent_path() / file);
    } catch (const InputError& e) {
      t.fail("file", e.what());
    }
  }
  t.only_keys({"source", "disks", "max_initial_overlap"});
  const toml::node* list = t.node("disks");
  if (!list || !list->as_array()) t.fail("disks", "inline particles need disks = [[x_mm, y_mm, r_mm], ...]");
  Packing p;
  const std::string key = t.key_path("disks");
  for (const toml::node& row : *list->as_array()) {
    const toml::array* a = row.as_array();
    if (!a || a->size() != 3) t.fail_at(row, key, "each disk is [x_mm, y_mm, r_mm]");
    double v[3];
    for (std::size_t k = 0; k < 3; ++k) {
      auto x = (*a)[k].value<double>();
      if (!x || !std::isfinite(*x)) t.fail_at(row, key, "each value must be a finite number");
      v[k] = *x;
    }
    if (!(v[2] > 0)) t.fail_at(row, key, "radius " + format_number(v[2]) + " mm must be positive");
    p.push_back({{v[0], v[1]}, v[2]});
  }
  if (p.empty()) t.fail("disks", "no disks");
  return p;
}

std::size_t count_of(const TomlTable& t, std::string_view key) {
  return static_cast<std::size_t>(t.integer_in(key, 1, static_cast<long long>(max_packing_particles)));
}

// Inline per-sphere 3-vectors (initial velocities): one row a sphere, finite.
std::vector<Vec3> read_rows_3(const TomlTable& t, std::string_view key, std::size_t count, const char* unit) {
  const toml::node* list = t.node(key);
  if (!list) return {};
  const std::string path = t.key_path(key);
  if (!list->as_array() || list->as_array()->size() != count)
    t.fail(key, "needs one [x, y, z] row in " + std::string(unit) + " per sphere (" + std::to_string(count) + ")");
  std::vector<Vec3> rows;
  for (const toml::node& row : *list->as_array()) {
    const toml::array* a = row.as_array();
    if (!a || a->size() != 3) t.fail_at(row, path, "each row is [x, y, z] in " + std::string(unit));
    double v[3];
    for (std::size_t k = 0; k < 3; ++k) {
      auto x = (*a)[k].value<double>();
      if (!x || !std::isfinite(*x)) t.fail_at(row, path, "each value must be a finite number");
      v[k] = *x;
    }
    rows.push_back({v[0], v[1], v[2]});
  }
  return rows;
}

// A 3D scene's spheres: generated (fcc, hcp, beam_block, random), from a CSV file (x,y,z,r) or inline.
std::vector<Sphere> read_spheres(const TomlTable& t) {
  const std::string source = t.choice("source", "generator", {"generator", "csv", "inline"});
  if (source == "generator") {
    const std::string g = t.choice("generator", {"fcc", "hcp", "beam_block", "random"});
    try {
      if (g == "fcc" || g == "hcp") {
        t.only_keys({"source", "generator", "rows", "columns", "layers", "radius_mm", "max_initial_overlap"});
        const std::size_t rows = count_of(t, "rows"), columns = count_of(t, "columns"), layers = count_of(t, "layers");
        // Each is at most max_packing_particles, so the product of two fits; the third is checked by division.
        if (rows * columns > max_packing_particles / layers)
          t.fail_here("rows x columns x layers = " + std::to_string(rows) + " x " + std::to_string(columns) + " x " +
                      std::to_string(layers) + " is more than " + std::to_string(max_packing_particles) + " particles");
        return close_packed_block(rows, columns, layers, t.positive("radius_mm", 5),
                                  g == "fcc" ? Stacking::fcc : Stacking::hcp);
      }
      if (g == "beam_block") {
        t.only_keys({"source", "generator", "length_mm", "width_mm", "height_mm", "radius_mm", "stacking",
                     "max_initial_overlap"});
        const Stacking stacking = t.choice("stacking", "fcc", {"fcc", "hcp"}) == "fcc" ? Stacking::fcc : Stacking::hcp;
        return beam_block(t.positive("length_mm"), t.positive("width_mm"), t.positive("height_mm"),
                          t.positive("radius_mm", 5), stacking);
      }
      t.only_keys({"source", "generator", "length_mm", "width_mm", "height_mm", "radius_min_mm", "radius_max_mm",
                   "solid_fraction", "seed", "max_initial_overlap"});
      return random_sphere_packing(t.positive("length_mm"), t.positive("width_mm"), t.positive("height_mm"),
                                   t.positive("radius_min_mm"), t.positive("radius_max_mm"),
                                   t.positive("solid_fraction", 0.2),
                                   static_cast<std::uint64_t>(t.integer_in("seed", 1, 0, 1LL << 62)));
    } catch (const io::TomlError&) {
      throw;
    } catch (const InputError& e) {
      t.fail_here(e.what());
    }
  }
  if (source == "csv") {
    t.only_keys({"source", "file", "max_initial_overlap"});
    const std::string file = t.string("file");
    try {
      return read_spheres_csv(t.reader().file().parent_path() / file);
    } catch (const InputError& e) {
      t.fail("file", e.what());
    }
  }
  t.only_keys({"source", "spheres", "velocities_mm_s", "angular_velocities_rad_s", "max_initial_overlap"});
  const toml::node* list = t.node("spheres");
  if (!list || !list->as_array())
    t.fail("spheres", "inline particles of a 3D scene need spheres = [[x_mm, y_mm, z_mm, r_mm], ...]");
  std::vector<Sphere> spheres;
  const std::string key = t.key_path("spheres");
  for (const toml::node& row : *list->as_array()) {
    const toml::array* a = row.as_array();
    if (!a || a->size() != 4) t.fail_at(row, key, "each sphere is [x_mm, y_mm, z_mm, r_mm]");
    double v[4];
    for (std::size_t k = 0; k < 4; ++k) {
      auto x = (*a)[k].value<double>();
      if (!x || !std::isfinite(*x)) t.fail_at(row, key, "each value must be a finite number");
      v[k] = *x;
    }
    if (!(v[3] > 0)) t.fail_at(row, key, "radius " + format_number(v[3]) + " mm must be positive");
    spheres.push_back({{v[0], v[1], v[2]}, v[3]});
  }
  if (spheres.empty()) t.fail("spheres", "no spheres");
  return spheres;
}

// Initial overlaps beyond a stated fraction mean a broken packing, not a prestress.
template <class S, class Particles>
void check_initial_overlaps(const TomlTable& t, const Particles& packing, double limit) {
  BasicParticleState<S> s;
  for (const auto& d : packing) s.add(d.centre, d.radius, 1.0);
  BasicContactList<S> probe;
  probe.update(s, 1);
  for (std::size_t c = 0; c < probe.candidate_count(); ++c) {
    const std::uint32_t i = probe.first()[c], j = probe.second()[c];
    const double overlap = s.radius[i] + s.radius[j] - norm(s.position[j] - s.position[i]);
    if (overlap > limit * std::min(s.radius[i], s.radius[j]))
      t.fail_here("particles " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " +
                  format_number(overlap) + " mm, more than particles.max_initial_overlap = " + format_number(limit) +
                  " of the smaller radius");
  }
}

void read_models(const TomlTable& root, SceneSpec& scene) {
  const std::vector<TomlTable> entries = root.tables("models");
  if (entries.empty()) root.fail("models", "a scene lists its Models as [[models]] tables");
  for (const TomlTable& entry : entries) {
    std::string names;
    for (const ModelType& m : model_types()) names += (names.empty() ? "" : ", ") + std::string(m.type);
    if (!entry.has("type")) entry.fail("type", "missing (every Model names its type: one of " + names + ")");
    const std::string type = entry.string("type");
    const ModelType* found = find_model_type(type);
    if (!found) entry.fail("type", "'" + type + "' is not one of " + names);
    if (scene.dimension == 3 && !found->three_d) {
      std::string three_d;
      for (const ModelType& m : model_types())
        if (m.three_d) three_d += (three_d.empty() ? "" : ", ") + std::string(m.type);
      entry.fail("type", "'" + type +
                             "' is a 2D Model and this scene is 3D ([scene] dimension = 3); a 3D scene takes " +
                             three_d +
                             ". The vacuum's skin in 3D is a membrane: the 3D membrane Model (a triangulated skin), "
                             "not built yet, will take its place");
    }
    auto spec = found->parse(entry, scene);
    if (spec->once_per_scene())
      for (const auto& earlier : scene.models)
        if (std::string_view(earlier->type()) == type)
          entry.fail("type", "a second '" + type + "' Model: a scene may list it once");
    // Two models of one skin: the APM would trace the beads as particles, and the vacuum would act twice.
    if (spec->traits().skin)
      for (const auto& earlier : scene.models)
        if (earlier->traits().skin)
          entry.fail("type", "'" + type + "' after '" + std::string(earlier->type()) +
                                 "': two models of the same skin (the vacuum's); a scene takes one");
    scene.models.push_back(std::move(spec));
  }
}

RunControls read_run(const std::optional<TomlTable>& table, const SceneSpec& scene) {
  RunControls c;
  if (!table) return c;
  const TomlTable& run = *table;
  run.only_keys({"relaxation", "max_steps", "time_step_s", "time_step_safety", "force_time_step", "tolerance",
                 "residual_interval", "threads", "runaway_overlap_fraction", "engine"});
  const std::string relax = run.choice("relaxation", "fire", {"fire", "damped", "none"});
  c.relaxation = relax == "fire" ? Relaxation::fire : relax == "damped" ? Relaxation::damped : Relaxation::none;
  if (c.relaxation == Relaxation::damped &&
      std::none_of(scene.models.begin(), scene.models.end(), [](const auto& m) { return m->traits().damps; }))
    run.fail("relaxation", "'damped' needs a damping Model in [[models]]");
  c.max_steps = static_cast<std::uint64_t>(run.integer_in("max_steps", 200000, 1, max_run_steps));
  c.time_step_s = run.number("time_step_s", 0);
  if (c.time_step_s < 0 || !std::isfinite(c.time_step_s))
    run.fail("time_step_s", format_number(c.time_step_s) + " s must be positive (or 0: automatic)");
  c.force_time_step = run.boolean("force_time_step", false);
  c.time_step_safety = run.positive("time_step_safety", 0.1);
  if (c.time_step_safety > 1 && !c.force_time_step)
    run.fail("time_step_safety",
             format_number(c.time_step_safety) +
                 " is above 1, beyond the stability limit (set force_time_step = true to run it anyway)");
  c.tolerance = run.positive("tolerance", 1e-6);
  c.residual_interval = static_cast<std::uint64_t>(run.integer_in("residual_interval", 10, 1, 1000000000));
  c.threads = static_cast<int>(run.integer_in("threads", 0, 0, max_threads));
  c.runaway_overlap_fraction = run.positive("runaway_overlap_fraction", 0.5);
  return c;
}

SceneSpec read(const io::TomlReader& reader) {
  const TomlTable root = reader.root();
  root.only_keys({"scene", "particles", "material", "models", "run", "output"});
  SceneSpec scene;
  scene.file = reader.file();
  scene.name = reader.file().stem().string();
  if (const auto s = root.table("scene")) {
    s->only_keys({"name", "title", "dimension"});
    scene.name = s->string("name", scene.name);
    s->string("title", "");
    scene.dimension = static_cast<int>(s->integer_in("dimension", 2, 2, 3));
  }
  const TomlTable particles = root.required_table("particles");
  if (scene.dimension == 3) {
    scene.spheres = read_spheres(particles);
    scene.initial_velocity_mm_s = read_rows_3(particles, "velocities_mm_s", scene.spheres.size(), "mm/s");
    scene.initial_angular_velocity_rad_s =
        read_rows_3(particles, "angular_velocities_rad_s", scene.spheres.size(), "rad/s");
  } else
    scene.particles = read_particles(particles);
  scene.max_initial_overlap = particles.positive("max_initial_overlap", 0.01);
  scene.material = read_material(root.table("material"));
  try {
    validate_particles(scene);
  } catch (const io::TomlError&) {
    throw;
  } catch (const InputError& e) {
    particles.fail_here(e.what());
  }
  if (scene.dimension == 3)
    check_initial_overlaps<Spatial>(particles, scene.spheres, scene.max_initial_overlap);
  else
    check_initial_overlaps<Planar>(particles, scene.particles, scene.max_initial_overlap);
  read_models(root, scene);
  const auto run = root.table("run");
  scene.run = read_run(run, scene);
  if (run) scene.engine = run->choice("engine", "native", {"native", "lammps"});
  if (const auto out = root.table("output")) {
    out->only_keys({"frame_interval", "csv", "vtk", "svg", "projection"});
    scene.output.frame_interval = static_cast<std::uint64_t>(out->integer_in("frame_interval", 0, 0, max_run_steps));
    scene.output.csv = out->boolean("csv", true);
    scene.output.vtk = out->boolean("vtk", true);
    scene.output.svg = out->boolean("svg", true);
    if (out->has("projection") && scene.dimension != 3)
      out->fail("projection", "belongs to a 3D scene (a 2D scene's network figure is its plane)");
    scene.output.projection = out->choice("projection", "xz", {"xy", "xz", "yz"});
  }
  return scene;
}

}  // namespace

SceneSpec read_scene(const std::filesystem::path& file) {
  const io::TomlReader reader(file);
  return read(reader);
}

SceneSpec read_scene_text(std::string_view text, const std::filesystem::path& name) {
  const io::TomlReader reader(text, name);
  return read(reader);
}

}  // namespace vac::dem
