#include "dem/models/bead_chain_model.hpp"

#include <algorithm>
#include <cmath>

#include "dem/figure_keys.hpp"
#include "dem/scene_spec.hpp"
#include "dem/simulation_error.hpp"
#include "dem/skin_spec.hpp"
#include "io/csv_reader.hpp"

namespace vac::dem {
namespace {

// 1 kg/m^2 of membrane is 1e-3 t / 1e6 mm^2.
constexpr double t_per_mm2_per_kg_per_m2 = 1e-9;

std::vector<Vec2> read_beads_csv(const std::filesystem::path& file) {
  const io::CsvTable t = io::read_csv(file);
  std::size_t x = t.header.fields.size(), y = x;
  for (std::size_t k = 0; k < t.header.fields.size(); ++k) {
    if (t.header.fields[k] == "x_mm") x = k;
    if (t.header.fields[k] == "y_mm") y = k;
  }
  if (x == t.header.fields.size() || y == t.header.fields.size())
    throw InputError(t.where(t.header) + "a bead chain's CSV needs the columns x_mm and y_mm");
  std::vector<Vec2> beads;
  for (const io::CsvRow& row : t.rows) {
    if (row.fields.size() != t.header.fields.size())
      throw InputError(t.where(row) + std::to_string(row.fields.size()) + " fields, the header has " +
                       std::to_string(t.header.fields.size()));
    beads.push_back({io::csv_number(t, row, x, "x_mm"), io::csv_number(t, row, y, "y_mm")});
    if (!std::isfinite(beads.back().x) || !std::isfinite(beads.back().y))
      throw InputError(t.where(row) + "a bead's centre must be finite");
  }
  if (beads.size() < 3)
    throw InputError(file.string() + ": a closed chain needs at least 3 beads, the file has " +
                     std::to_string(beads.size()));
  return beads;
}

}  // namespace

std::shared_ptr<BeadChainSpec> read_bead_chain(const io::TomlTable& t, double mean_particle_radius_mm,
                                               double default_radius_fraction) {
  auto s = std::make_shared<BeadChainSpec>();
  s->pressure_MPa = t.positive("pressure_MPa", s->pressure_MPa);
  s->bead_radius_mm = t.positive("bead_radius_mm");
  if (t.has("bead_spacing_mm")) s->bead_spacing_mm = t.positive("bead_spacing_mm");
  s->skin_radius_mm = read_skin_radius(t, mean_particle_radius_mm, default_radius_fraction);
  if (t.has("beads_csv")) {
    if (t.has("bead_spacing_mm"))
      t.fail("bead_spacing_mm", "belongs to a generated chain; beads_csv gives the beads themselves");
    const std::string file = t.string("beads_csv");
    const std::filesystem::path path = t.reader().file().parent_path() / file;
    s->beads_source = path.string();
    s->explicit_beads = read_beads_csv(path);
  }
  s->axial_stiffness_N_per_mm = t.positive("axial_stiffness_N_per_mm");
  s->rest_length_fraction = t.positive("rest_length_fraction", 1.0);
  s->bending_stiffness_N_mm2_per_mm = t.number("bending_stiffness_N_mm2_per_mm", 0.0);
  if (!(s->bending_stiffness_N_mm2_per_mm >= 0) || !std::isfinite(s->bending_stiffness_N_mm2_per_mm))
    t.fail("bending_stiffness_N_mm2_per_mm",
           format_number(s->bending_stiffness_N_mm2_per_mm) + " must be finite and not negative");
  s->skin_friction = t.number("skin_friction", 0.0);
  if (!(s->skin_friction >= 0) || !std::isfinite(s->skin_friction))
    t.fail("skin_friction", format_number(s->skin_friction) + " must be finite and not negative");
  s->areal_density_kg_per_m2 = t.positive("areal_density_kg_per_m2", s->areal_density_kg_per_m2);
  s->mass = t.choice("bead_mass", "physical", {"physical", "quasi_static"}) == "physical" ? BeadMass::physical
                                                                                          : BeadMass::quasi_static;
  return s;
}

std::shared_ptr<const ModelSpec> read_bead_chain_model(const io::TomlTable& t, const SceneSpec& scene) {
  std::vector<std::string_view> known(std::begin(bead_chain_keys), std::end(bead_chain_keys));
  known.push_back("type");
  t.only_keys(known);
  return read_bead_chain(t, mean_radius_of(scene.particles));
}

void BeadChainSpec::describe(SpecWriter& out) const {
  out.value("pressure_MPa", pressure_MPa);
  out.value("bead_radius_mm", bead_radius_mm);
  out.value("bead_spacing_mm", spacing());
  out.value("skin_radius_mm", skin_radius_mm);
  std::string beads;
  for (Vec2 b : explicit_beads) beads += format_number(b.x) + " " + format_number(b.y) + " ";
  out.value("beads", beads);
  out.value("axial_stiffness_N_per_mm", axial_stiffness_N_per_mm);
  out.value("rest_length_fraction", rest_length_fraction);
  out.value("bending_stiffness_N_mm2_per_mm", bending_stiffness_N_mm2_per_mm);
  out.value("skin_friction", skin_friction);
  out.value("areal_density_kg_per_m2", areal_density_kg_per_m2);
  out.value("bead_mass", mass == BeadMass::physical ? "physical" : "quasi_static");
  out.indices("members", members);
}

BeadChainLayout lay_out_bead_chain(const BeadChainSpec& spec, const SceneSpec& scene) {
  BeadChainLayout l;
  l.members = spec.members;
  if (l.members.empty())
    for (std::size_t i = 0; i < scene.particles.size(); ++i) l.members.push_back(i);
  const std::vector<std::size_t>& members = l.members;
  Packing enclosed;
  double smallest = INFINITY;
  for (std::size_t i : members)
    enclosed.push_back(scene.particles.at(i)), smallest = std::min(smallest, scene.particles[i].radius);
  if (enclosed.empty()) throw InputError("bead_chain: the chain encloses no particle");
  const std::string where =
      spec.explicit_beads.empty() ? "bead_chain" : "bead_chain (beads_csv " + spec.beads_source + ")";
  if (spec.explicit_beads.empty()) {
    try {
      l.beads = generated_bead_layout(enclosed, spec.bead_radius_mm, spec.spacing(), spec.skin_radius_mm);
    } catch (const InputError& e) {
      throw InputError(
          where +
          ": the bead line (the packing inflated by bead_radius_mm, at skin_radius_mm) has no skin: " + e.what());
    }
  } else {
    l.beads = spec.explicit_beads;
    if (twice_signed_area(l.beads) < 0) std::reverse(l.beads.begin(), l.beads.end());
  }
  const std::size_t n = l.beads.size();
  if (const auto k = segment_breaking_spacing_rule(l.beads, spec.bead_radius_mm, smallest))
    throw InputError(where + ": beads " + std::to_string(*k) + " and " + std::to_string((*k + 1) % n) + " are " +
                     format_number(norm(l.beads[(*k + 1) % n] - l.beads[*k])) +
                     " mm apart: the gap between their surfaces, " +
                     format_number(norm(l.beads[(*k + 1) % n] - l.beads[*k]) - 2 * spec.bead_radius_mm) +
                     " mm, must stay below the smallest enclosed radius " + format_number(smallest) +
                     " mm (half the gap a particle passes through), so that no particle can leave between two beads: "
                     "bead spacing at most 2 bead_radius_mm + R_min = " +
                     format_number(2 * spec.bead_radius_mm + smallest) + " mm");
  PolygonStrips inside;
  inside.build(l.beads);
  for (std::size_t k = 0; k < members.size(); ++k)
    if (!inside.contains(enclosed[k].centre))
      throw InputError(where + ": particle " + std::to_string(members[k]) +
                       " lies outside the chain: a bead chain must enclose every particle it holds");
  double shortest = INFINITY, total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = norm(l.beads[(k + 1) % n] - l.beads[k]);
    if (!(d > 0))
      throw InputError(where + ": beads " + std::to_string(k) + " and " + std::to_string((k + 1) % n) + " coincide");
    l.rest_length.push_back(spec.rest_length_fraction * d);
    shortest = std::min(shortest, d);
    total += d;
  }
  // Beads closer along the chain than their diameter overlap at rest: the springs join them, not contacts.
  l.joined_neighbours =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(2 * spec.bead_radius_mm / shortest * (1 + 1e-12))));
  l.physical_bead_mass = spec.areal_density_kg_per_m2 * t_per_mm2_per_kg_per_m2 * total / static_cast<double>(n);
  if (spec.mass == BeadMass::physical) {
    l.bead_mass = l.physical_bead_mass;
  } else {
    // A quasi-static relaxation does not depend on the masses: each bead weighs as the lightest particle,
    // so the beads do not set a time step a hundred times shorter than the particles'.
    double lightest = INFINITY;
    for (const Disk& d : enclosed)
      lightest = std::min(lightest, scene.material.density_t_per_mm3() * 3.14159265358979323846 * d.radius * d.radius);
    l.bead_mass = lightest;
  }
  if (!std::isnormal(l.bead_mass))
    throw InputError(where + ": the bead mass " + format_number(l.bead_mass) + " t/mm is not a usable mass");
  return l;
}

std::unique_ptr<Model> BeadChainSpec::create(const SceneSpec& scene) const {
  return std::make_unique<BeadChainModel>(*this, lay_out_bead_chain(*this, scene));
}

BeadChainModel::BeadChainModel(const BeadChainSpec& spec, BeadChainLayout layout)
    : pressure_(spec.pressure_MPa),
      bead_radius_(spec.bead_radius_mm),
      axial_stiffness_(spec.axial_stiffness_N_per_mm),
      bending_stiffness_(spec.bending_stiffness_N_mm2_per_mm),
      friction_(spec.skin_friction),
      skin_radius_(spec.skin_radius_mm),
      layout_(std::move(layout)) {
  tension_.assign(layout_.beads.size(), 0.0);
}

void BeadChainModel::add_bodies(World& w) {
  ParticleState& s = w.particles;
  first_ = s.size();
  for (Vec2 b : layout_.beads) {
    s.add(b, bead_radius_, 0.0);
    s.mass.back() = layout_.bead_mass;
    s.inertia.back() = 0.5 * layout_.bead_mass * bead_radius_ * bead_radius_;
    // A bead that rolled would pass no friction into the chain.
    s.constraint.back() = hold_rotation;
  }
  w.chain = {first_, layout_.beads.size(), layout_.joined_neighbours, friction_};
}

void BeadChainModel::add_forces(World& w) {
  ParticleState& s = w.particles;
  const std::size_t n = layout_.beads.size();
  Vec2* x = s.position.data() + first_;
  Vec2* f = s.force.data() + first_;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = k + 1 == n ? 0 : k + 1;
    const Vec2 d = x[next] - x[k];
    const double l = norm(d);
    const double stretch = l / layout_.rest_length[k] - 1;
    const double T = stretch > 0 ? axial_stiffness_ * stretch : 0.0;
    tension_[k] = T;
    const Vec2 pull = (l > 0 ? T / l : 0.0) * d;
    const Vec2 push = 0.5 * pressure_ * Vec2{-d.y, d.x};
    f[k] += pull + push;
    f[next] += push - pull;
  }
  if (bending_stiffness_ > 0) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t prev = k == 0 ? n - 1 : k - 1, next = k + 1 == n ? 0 : k + 1;
      const Vec2 a = x[k] - x[prev], b = x[next] - x[k];
      const double theta = std::atan2(cross(a, b), dot(a, b));
      const double moment = bending_stiffness_ / (0.5 * (layout_.rest_length[prev] + layout_.rest_length[k])) * theta;
      // d theta / d a = (a_y, -a_x) / |a|^2 and d theta / d b = (-b_y, b_x) / |b|^2.
      const Vec2 ga = (1.0 / dot(a, a)) * Vec2{a.y, -a.x}, gb = (1.0 / dot(b, b)) * Vec2{-b.y, b.x};
      f[prev] += moment * ga;
      f[k] -= moment * (ga - gb);
      f[next] -= moment * gb;
    }
  }
}

double BeadChainModel::force_scale(const World& w) const {
  double r = 0;
  for (std::size_t i : layout_.members) r = std::max(r, w.particles.radius[i]);
  return 2 * pressure_ * (r + skin_radius_);
}

double BeadChainModel::critical_time_step(const World& w, double) const { return current_critical_time_step(w); }

double BeadChainModel::current_critical_time_step(const World&) const {
  const double l = *std::min_element(layout_.rest_length.begin(), layout_.rest_length.end());
  const double omega2 = (4 * axial_stiffness_ / l + 16 * bending_stiffness_ / (l * l * l)) / layout_.bead_mass;
  return 2 / std::sqrt(omega2);
}

std::vector<Vec2> BeadChainModel::bead_positions(const World& w) const {
  return {w.particles.position.begin() + static_cast<long>(first_),
          w.particles.position.begin() + static_cast<long>(first_ + layout_.beads.size())};
}

void BeadChainModel::check_health(const World& w, const RunControls&) const {
  const std::span<const Vec2> polygon(w.particles.position.data() + first_, layout_.beads.size());
  inside_.build(polygon);
  for (std::size_t i : layout_.members) {
    const Vec2 p = w.particles.position[i];
    if (inside_.contains(p)) continue;
    const std::size_t k = nearest_segment(polygon, p);
    throw SimulationError(
        "step " + std::to_string(w.step) + ": particle " + std::to_string(i) + " escaped the bead chain: its centre (" +
        format_number(p.x) + ", " + format_number(p.y) + ") mm left the polygon of bead centres through segment " +
        std::to_string(k) + " (beads " + std::to_string(first_ + k) + " and " +
        std::to_string(first_ + (k + 1) % layout_.beads.size()) + ", tension " + format_number(tension_[k]) +
        " N/mm): the chain leaked (beads too far apart for the particles, or a membrane too slack or too soft)");
  }
}

void BeadChainModel::report(ModelFigures& f, const World& w) const {
  const std::vector<Vec2> beads = bead_positions(w);
  const std::size_t n = beads.size();
  double length = 0, rest = 0, largest = 0, sum = 0;
  std::vector<double> lengths(n);
  for (std::size_t k = 0; k < n; ++k) {
    lengths[k] = norm(beads[(k + 1) % n] - beads[k]);
    length += lengths[k];
    rest += layout_.rest_length[k];
    largest = std::max(largest, tension_[k]);
    sum += tension_[k];
  }
  f.scalars.push_back({figure::pressure_MPa, pressure_});
  f.scalars.push_back({figure::bead_radius_mm, bead_radius_});
  f.scalars.push_back({figure::bead_count, static_cast<double>(n)});
  f.scalars.push_back({figure::first_bead, static_cast<double>(first_)});
  f.scalars.push_back({figure::membrane_length_mm, length});
  f.scalars.push_back({figure::membrane_rest_length_mm, rest});
  f.scalars.push_back({figure::largest_tension_N_per_mm, largest});
  f.scalars.push_back({figure::mean_tension_N_per_mm, sum / static_cast<double>(n)});
  f.scalars.push_back({figure::bead_mass_t_per_mm, layout_.bead_mass});
  f.scalars.push_back({figure::bead_mass_scale, layout_.bead_mass / layout_.physical_bead_mass});
  f.series.push_back({figure::segment_tension_N_per_mm, tension_});
  f.series.push_back({figure::segment_length_mm, lengths});
  f.series.push_back({figure::segment_rest_length_mm, layout_.rest_length});
  f.polylines.push_back({figure::bead_chain_mm, beads});
  // What the membrane puts on each particle: its beads' contact forces (the bead chain's counterpart of
  // the APM's prestress).
  std::vector<Vec2> on_particles(w.particles.size());
  for (const ContactPair& c : w.contact_pairs()) {
    const bool bead_i = w.chain.contains(c.i), bead_j = w.chain.contains(c.j);
    if (bead_i == bead_j) continue;
    if (bead_j)
      on_particles[c.i] -= c.force_on_j;
    else
      on_particles[c.j] += c.force_on_j;
  }
  f.particle_vectors.push_back({figure::membrane_force_N_per_mm, on_particles});
}

void BeadChainModel::save(StateWriter& out) const {
  out.record("bead_chain").count(first_).count(layout_.beads.size());
  out.reals("segment_tension", tension_);
}

void BeadChainModel::restore(StateReader& in, const World&) {
  in.record("bead_chain");
  if (in.count() != first_ || in.count() != layout_.beads.size())
    in.fail("the bead chain's beads do not match this scene's");
  std::vector<double> t = in.reals("segment_tension");
  if (t.size() != tension_.size()) in.fail("the bead chain's tensions do not match its segments");
  for (double x : t)
    if (!(x >= 0) || !std::isfinite(x)) in.fail("a segment tension must be finite and not negative");
  tension_ = std::move(t);
}

}  // namespace vac::dem
