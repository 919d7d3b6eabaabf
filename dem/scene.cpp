#include "dem/scene.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/disk_csv.hpp"
#include "analytic/input_error.hpp"
#include "analytic/packing_generators.hpp"
#include "dem/contact_model.hpp"
#include "dem/pressure_model.hpp"
#include "dem/simple_models.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {
namespace {

using io::TomlReader;

double positive(const TomlReader& r, const toml::table& t, const std::string& key, const std::string& path, double fallback) {
  const double v = r.number(t, key, path, fallback);
  if (!(v > 0) || !std::isfinite(v)) r.fail(t.get(key) ? *t.get(key) : static_cast<const toml::node&>(t), path,
                                            "must be positive and finite, got " + format_number(v));
  return v;
}

Packing read_particles(const TomlReader& r, const toml::table& t) {
  r.only_keys(t, "particles", {"source", "generator", "radius_mm", "rings", "rows", "columns", "row_offset", "file", "disks",
                               "max_initial_overlap"});
  const std::string source = r.choice(t, "source", "particles.source", "generator", {"generator", "csv", "inline"});
  try {
    if (source == "generator") {
      const std::string g = r.choice(t, "generator", "particles.generator", "", {"triangle", "hexagon", "beam"});
      const double radius = positive(r, t, "radius_mm", "particles.radius_mm", 50);
      if (g == "triangle") return triangle_packing(radius);
      if (g == "hexagon") return hexagon_packing(static_cast<std::size_t>(std::max(0LL, r.integer(t, "rings", "particles.rings", 1))), radius);
      const auto rows = r.integer(t, "rows", "particles.rows", 0), cols = r.integer(t, "columns", "particles.columns", 0);
      if (rows < 1) r.fail(t.get("rows") ? *t.get("rows") : static_cast<const toml::node&>(t), "particles.rows", "must be at least 1");
      if (cols < 1) r.fail(t.get("columns") ? *t.get("columns") : static_cast<const toml::node&>(t), "particles.columns", "must be at least 1");
      const std::string offset = r.choice(t, "row_offset", "particles.row_offset", "odd", {"odd", "even"});
      return beam_packing(static_cast<std::size_t>(rows), static_cast<std::size_t>(cols), radius,
                          offset == "odd" ? RowOffset::shift_odd_rows : RowOffset::shift_even_rows);
    }
    if (source == "csv") return read_disks_csv(r.file().parent_path() / r.string(t, "file", "particles.file"));
  } catch (const InputError& e) {
    r.fail(t, "particles", e.what());
  }
  const toml::node* list = t.get("disks");
  if (!list || !list->as_array()) r.fail(list ? *list : static_cast<const toml::node&>(t), "particles.disks",
                                         "inline particles need disks = [[x_mm, y_mm, r_mm], ...]");
  Packing p;
  for (const toml::node& row : *list->as_array()) {
    const toml::array* a = row.as_array();
    if (!a || a->size() != 3) r.fail(row, "particles.disks", "each disk is [x_mm, y_mm, r_mm]");
    double v[3];
    for (std::size_t k = 0; k < 3; ++k) {
      auto x = (*a)[k].value<double>();
      if (!x || !std::isfinite(*x)) r.fail(row, "particles.disks", "each value must be a finite number");
      v[k] = *x;
    }
    if (!(v[2] > 0)) r.fail(row, "particles.disks", "radius " + format_number(v[2]) + " mm must be positive");
    p.push_back({{v[0], v[1]}, v[2]});
  }
  if (p.empty()) r.fail(*list, "particles.disks", "no disks");
  return p;
}

std::vector<std::size_t> particle_list(const TomlReader& r, const toml::node& n, const std::string& path, std::size_t count) {
  const toml::array* a = n.as_array();
  if (!a) r.fail(n, path, "must be an array of particle indices");
  std::vector<std::size_t> out;
  for (const toml::node& e : *a) {
    auto v = e.value_exact<long long>();
    if (!v || *v < 0 || static_cast<std::size_t>(*v) >= count)
      r.fail(e, path, "particle indices run from 0 to " + std::to_string(count - 1));
    out.push_back(static_cast<std::size_t>(*v));
  }
  return out;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file) {
  const TomlReader r(file);
  const toml::table& root = r.root();
  r.only_keys(root, "", {"scene", "particles", "material", "models", "run", "output"});
  Scene scene;
  scene.file = file;
  scene.name = file.stem().string();
  if (const toml::table* s = r.table(root, "scene", "scene", false)) {
    r.only_keys(*s, "scene", {"name", "title"});
    scene.name = r.string(*s, "name", "scene.name", scene.name);
  }

  const toml::table& pt = *r.table(root, "particles", "particles", true);
  const Packing packing = read_particles(r, pt);

  const toml::table empty;
  const toml::table* mt = r.table(root, "material", "material", false);
  const toml::table& m = mt ? *mt : empty;
  r.only_keys(m, "material", {"density_kg_m3", "young_modulus_MPa", "poisson_ratio", "depth_mm", "restitution", "friction",
                              "tangential_stiffness_ratio"});
  const double density = positive(r, m, "density_kg_m3", "material.density_kg_m3", 1000) * 1e-12;  // t/mm^3
  ContactLawParameters& law = scene.contact_law;
  law.hertz.young_modulus_MPa = positive(r, m, "young_modulus_MPa", "material.young_modulus_MPa", 3000);
  law.hertz.poisson_ratio = r.number(m, "poisson_ratio", "material.poisson_ratio", 0.35);
  if (!(law.hertz.poisson_ratio > -1 && law.hertz.poisson_ratio < 0.5))
    r.fail(*m.get("poisson_ratio"), "material.poisson_ratio", "must lie in (-1, 0.5)");
  law.hertz.depth_mm = r.number(m, "depth_mm", "material.depth_mm", 0);
  const double e = r.number(m, "restitution", "material.restitution", 0.5);
  if (!(e > 0 && e <= 1)) r.fail(*m.get("restitution"), "material.restitution", "must lie in (0, 1]");
  law.damping_ratio = damping_ratio_from_restitution(e);
  law.friction = r.number(m, "friction", "material.friction", 0);
  if (law.friction < 0) r.fail(*m.get("friction"), "material.friction", "must not be negative");
  law.tangential_stiffness_ratio = positive(r, m, "tangential_stiffness_ratio", "material.tangential_stiffness_ratio", 0.79);

  for (const Disk& d : packing) scene.world.particles.add(d.centre, d.radius, density);

  // Initial overlaps beyond a stated fraction mean a broken packing, not a prestress.
  const double overlap_limit = r.number(pt, "max_initial_overlap", "particles.max_initial_overlap", 0.01);
  {
    ContactList probe;
    probe.update(scene.world.particles, 1);
    for (const ContactPair& c : probe.candidates()) {
      const auto& s = scene.world.particles;
      const double overlap = s.radius[c.i] + s.radius[c.j] - norm(s.position[c.j] - s.position[c.i]);
      if (overlap > overlap_limit * std::min(s.radius[c.i], s.radius[c.j]))
        r.fail(pt, "particles", "particles " + std::to_string(c.i) + " and " + std::to_string(c.j) + " overlap by " +
                                    format_number(overlap) + " mm, more than particles.max_initial_overlap = " +
                                    format_number(overlap_limit) + " of the smaller radius");
    }
  }

  const toml::node* models = root.get("models");
  if (!models || !models->as_array() || models->as_array()->empty())
    r.fail(models ? *models : static_cast<const toml::node&>(root), "models", "a scene lists its Models as [[models]] tables");
  auto supports = std::make_unique<SupportModel>();
  bool has_supports = false;
  std::size_t index = 0;
  for (const toml::node& node : *models->as_array()) {
    const std::string path = "models[" + std::to_string(index++) + "]";
    const toml::table* t = node.as_table();
    if (!t) r.fail(node, path, "must be a table");
    const std::string type = r.choice(*t, "type", path + ".type", "",
                                      {"contact", "atmospheric_pressure", "gravity", "point_loads", "supports", "damping"});
    if (type == "contact") {
      r.only_keys(*t, path, {"type", "law", "normal_stiffness_MPa"});
      law.law = r.choice(*t, "law", path + ".law", "hertz", {"hertz", "linear"}) == "hertz" ? NormalLaw::hertz : NormalLaw::linear;
      law.linear_stiffness_MPa = positive(r, *t, "normal_stiffness_MPa", path + ".normal_stiffness_MPa", 1e4);
      scene.models.push_back(std::make_unique<ContactModel>(law));
      scene.has_contact_model = true;
    } else if (type == "atmospheric_pressure") {
      r.only_keys(*t, path, {"type", "pressure_MPa", "skin_radius_mm", "skin_mode", "axial_stiffness_N_per_mm",
                             "rest_length_mm", "update_interval"});
      PressureModelParameters p;
      p.pressure_MPa = positive(r, *t, "pressure_MPa", path + ".pressure_MPa", 0.1);
      p.skin_radius_mm = positive(r, *t, "skin_radius_mm", path + ".skin_radius_mm", 50);
      const std::string mode = r.choice(*t, "skin_mode", path + ".skin_mode", "fixed", {"fixed", "constant_length", "elastic"});
      p.mode = mode == "fixed" ? SkinMode::fixed_radius : mode == "constant_length" ? SkinMode::constant_length : SkinMode::elastic;
      if (p.mode == SkinMode::elastic) {
        p.axial_stiffness = positive(r, *t, "axial_stiffness_N_per_mm", path + ".axial_stiffness_N_per_mm", 0);
        p.rest_length_mm = positive(r, *t, "rest_length_mm", path + ".rest_length_mm", 0);
      }
      const long long k = r.integer(*t, "update_interval", path + ".update_interval", 1);
      if (k < 1) r.fail(*t->get("update_interval"), path + ".update_interval", "must be at least 1");
      p.update_interval = static_cast<int>(k);
      scene.models.push_back(std::make_unique<PressureModel>(p));
    } else if (type == "gravity") {
      r.only_keys(*t, path, {"type", "acceleration_mm_s2"});
      Vec2 g{0, -9810};
      if (const toml::node* a = t->get("acceleration_mm_s2")) {
        const toml::array* arr = a->as_array();
        if (!arr || arr->size() != 2 || !(*arr)[0].value<double>() || !(*arr)[1].value<double>())
          r.fail(*a, path + ".acceleration_mm_s2", "must be [gx, gy] in mm/s^2");
        g = {*(*arr)[0].value<double>(), *(*arr)[1].value<double>()};
      }
      scene.models.push_back(std::make_unique<GravityModel>(g));
    } else if (type == "point_loads") {
      r.only_keys(*t, path, {"type", "loads", "ramp_steps"});
      std::vector<PointLoad> loads;
      const toml::node* list = t->get("loads");
      if (!list || !list->as_array()) r.fail(list ? *list : static_cast<const toml::node&>(*t), path + ".loads",
                                             "must be an array of {particle, fx_N_per_mm, fy_N_per_mm}");
      for (const toml::node& l : *list->as_array()) {
        const toml::table* lt = l.as_table();
        if (!lt) r.fail(l, path + ".loads", "each load is a table {particle, fx_N_per_mm, fy_N_per_mm}");
        r.only_keys(*lt, path + ".loads", {"particle", "fx_N_per_mm", "fy_N_per_mm"});
        const long long i = r.integer(*lt, "particle", path + ".loads.particle", -1);
        if (i < 0 || static_cast<std::size_t>(i) >= packing.size())
          r.fail(l, path + ".loads.particle", "particle indices run from 0 to " + std::to_string(packing.size() - 1));
        loads.push_back({static_cast<std::size_t>(i), {r.number(*lt, "fx_N_per_mm", path + ".loads.fx_N_per_mm", 0),
                                                        r.number(*lt, "fy_N_per_mm", path + ".loads.fy_N_per_mm", 0)}});
      }
      const long long ramp = r.integer(*t, "ramp_steps", path + ".ramp_steps", 0);
      scene.models.push_back(std::make_unique<PointLoadModel>(std::move(loads), static_cast<std::uint64_t>(std::max(0LL, ramp))));
    } else if (type == "supports") {
      r.only_keys(*t, path, {"type", "particles", "hold"});
      const toml::node* list = t->get("particles");
      if (!list) r.fail(*t, path + ".particles", "missing (the indices of the supported particles)");
      const std::string hold = r.choice(*t, "hold", path + ".hold", "all", {"all", "x", "y", "xy", "rotation"});
      std::uint8_t flags = hold_rotation;
      if (hold == "all") flags = hold_all;
      if (hold == "x") flags = hold_x;
      if (hold == "y") flags = hold_y;
      if (hold == "xy") flags = hold_x | hold_y;
      for (std::size_t i : particle_list(r, *list, path + ".particles", packing.size()))
        scene.world.particles.constraint[i] |= flags;
      has_supports = true;
    } else {
      r.only_keys(*t, path, {"type", "kind", "coefficient"});
      const std::string kind = r.choice(*t, "kind", path + ".kind", "cundall", {"cundall", "viscous"});
      const double c = positive(r, *t, "coefficient", path + ".coefficient", kind == "cundall" ? 0.7 : 1.0);
      if (kind == "cundall" && c >= 1) r.fail(*t->get("coefficient"), path + ".coefficient", "Cundall's alpha must lie in (0, 1)");
      scene.models.push_back(std::make_unique<DampingModel>(kind == "cundall" ? DampingKind::cundall : DampingKind::viscous, c));
    }
  }
  if (has_supports) scene.models.push_back(std::move(supports));

  const toml::table* rt = r.table(root, "run", "run", false);
  const toml::table& run = rt ? *rt : empty;
  r.only_keys(run, "run", {"relaxation", "max_steps", "time_step_s", "time_step_safety", "force_time_step", "tolerance",
                           "residual_interval", "threads", "runaway_overlap_fraction"});
  RunControls& c = scene.controls;
  const std::string relax = r.choice(run, "relaxation", "run.relaxation", "fire", {"fire", "damped", "none"});
  c.relaxation = relax == "fire" ? Relaxation::fire : relax == "damped" ? Relaxation::damped : Relaxation::none;
  if (c.relaxation == Relaxation::damped &&
      std::none_of(scene.models.begin(), scene.models.end(), [](const auto& model) { return model->stage() == ModelStage::damping; }))
    r.fail(run, "run.relaxation", "'damped' needs a damping Model in [[models]]");
  const long long steps = r.integer(run, "max_steps", "run.max_steps", 200000);
  if (steps < 1) r.fail(*run.get("max_steps"), "run.max_steps", "must be at least 1");
  c.max_steps = static_cast<std::uint64_t>(steps);
  c.time_step_s = r.number(run, "time_step_s", "run.time_step_s", 0);
  if (c.time_step_s < 0 || !std::isfinite(c.time_step_s)) r.fail(*run.get("time_step_s"), "run.time_step_s", "must be positive (or 0: automatic)");
  c.time_step_safety = positive(r, run, "time_step_safety", "run.time_step_safety", 0.1);
  c.force_time_step = r.boolean(run, "force_time_step", "run.force_time_step", false);
  c.tolerance = positive(r, run, "tolerance", "run.tolerance", 1e-6);
  c.residual_interval = static_cast<std::uint64_t>(std::max(1LL, r.integer(run, "residual_interval", "run.residual_interval", 10)));
  c.threads = static_cast<int>(std::max(0LL, r.integer(run, "threads", "run.threads", 0)));
  c.runaway_overlap_fraction = positive(r, run, "runaway_overlap_fraction", "run.runaway_overlap_fraction", 0.5);

  const toml::table* ot = r.table(root, "output", "output", false);
  const toml::table& out = ot ? *ot : empty;
  r.only_keys(out, "output", {"frame_interval", "csv", "vtk", "svg"});
  scene.output.frame_interval = static_cast<std::uint64_t>(std::max(0LL, r.integer(out, "frame_interval", "output.frame_interval", 0)));
  scene.output.csv = r.boolean(out, "csv", "output.csv", true);
  scene.output.vtk = r.boolean(out, "vtk", "output.vtk", true);
  scene.output.svg = r.boolean(out, "svg", "output.svg", true);
  return scene;
}

}  // namespace vac::dem
