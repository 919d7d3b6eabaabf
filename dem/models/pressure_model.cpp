#include "dem/models/pressure_model.hpp"

#include <chrono>
#include <cmath>

#include "dem/figure_keys.hpp"
#include "dem/scene_spec.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"
#include "skin/outline.hpp"

namespace vac::dem {
namespace {

Packing enclosed(const Packing& all, const std::vector<std::size_t>& members) {
  if (members.empty()) return all;
  Packing p;
  for (std::size_t i : members) p.push_back(all[i]);
  return p;
}

}  // namespace

std::unique_ptr<Model> PressureModelSpec::create(const SceneSpec& scene) const {
  const double L0 = skin.mode == SkinMode::elastic ? skin.rest_length(enclosed(scene.particles, members)) : 0.0;
  return std::make_unique<PressureModel>(skin, members, L0);
}

void PressureModelSpec::describe(SpecWriter& out) const {
  skin.describe(out);
  out.indices("members", members);
}

std::shared_ptr<const ModelSpec> read_pressure_model(const io::TomlTable& t, const SceneSpec& scene) {
  std::vector<std::string_view> known(std::begin(skin_keys), std::end(skin_keys));
  known.push_back("type");
  t.only_keys(known);
  auto spec = std::make_shared<PressureModelSpec>();
  spec->skin = read_skin(t, mean_radius_of(scene.particles));
  return spec;
}

PressureModel::PressureModel(SkinSpec skin, std::vector<std::size_t> members, double rest_length_mm)
    : skin_(std::move(skin)), members_(std::move(members)), rest_length_(rest_length_mm) {}

double PressureModel::force_scale(const World& w) const {
  double r = 0;
  for (double x : w.particles.radius) r = r > x ? r : x;
  return 2 * skin_.pressure_MPa * (r + skin_.inflation_mm + (radius_ > 0 ? radius_ : skin_.skin_radius_mm));
}

void PressureModel::update(World& w) {
  const auto started = std::chrono::steady_clock::now();
  const ParticleState& s = w.particles;
  const DiskView view{s.position.data(), s.radius.data(), skin_.inflation_mm,
                      members_.empty() ? nullptr : members_.data(), members_.empty() ? s.size() : members_.size()};
  auto particle_of = [&](std::size_t k) { return members_.empty() ? k : members_[k]; };
  if (radius_ == 0) radius_ = skin_.skin_radius_mm;
  // A fixed skin reads the particles in place; the other modes' root finds trace a copy many times.
  if (skin_.mode != SkinMode::fixed_radius) {
    disks_.resize(view.size());
    for (std::size_t k = 0; k < view.size(); ++k) disks_[k] = view[k];
  }
  if (skin_.mode == SkinMode::constant_length) {
    if (target_length_ == 0) target_length_ = skin_length(disks_, radius_);  // the initial length is kept
    radius_ = skin_radius_for_length_near(disks_, target_length_, radius_).skin_radius;
  } else if (skin_.mode == SkinMode::elastic) {
    radius_ = skin_radius_for_elastic_skin_near(disks_, skin_.axial_stiffness_N_per_mm, rest_length_,
                                                skin_.pressure_MPa, radius_)
                  .skin_radius;
  }
  const bool fixed = skin_.mode == SkinMode::fixed_radius;
  // The first trace's connectivity search spared by a spanning forest of the contact candidates, where
  // they join every particle (the trace checks each edge at its inflation before it trusts them).
  if (fixed && members_.empty() && w.contacts.candidate_count() > 0 && w.contacts.searched_at().size() == s.size())
    carried_.seed_connectivity(s.size(), w.contacts.first().data(), w.contacts.second().data(),
                               w.contacts.candidate_count());
  const SkinLength length = fixed && !skin_.record_history ? SkinLength::on_demand : SkinLength::with_prestress;
  const SkinPrestress skin = fixed ? compute_skin_prestress(view, radius_, skin_.pressure_MPa, carried_, length)
                                   : compute_skin_prestress(disks_, radius_, skin_.pressure_MPa, carried_, length);
  if (prestress_.size() != s.size() || torque_.size() != s.size()) {
    prestress_.assign(s.size(), {});
    torque_.assign(s.size(), 0.0);
  }
  for (std::size_t i : loaded_) prestress_[i] = {}, torque_[i] = 0.0;
  loaded_.clear();
  for (const ParticlePrestress& e : skin.edge_particles) {
    const std::size_t i = particle_of(e.particle);
    prestress_[i] = e.total;
    torque_[i] = e.torque;
    loaded_.push_back(i);
  }
  length_ = skin.perimeter;
  length_known_ = length == SkinLength::with_prestress;
  updated_ = true;
  if (skin_.record_history) {
    lengths_.push_back(skin.perimeter);
    radii_.push_back(radius_);
  }
  ++update_stats_.updates;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (carried_.fresh_walks() != update_stats_.fresh_walks) update_stats_.fresh_seconds += seconds;
  update_stats_.fresh_walks = carried_.fresh_walks(), update_stats_.carried_walks = carried_.carried_walks();
  update_stats_.connectivity_searches = carried_.connectivity_searches();
  update_stats_.seconds += seconds;
}

// NaN after an update that failed (the skin no longer closes), whose disks the next evaluation had
// already begun to overwrite.
double PressureModel::length() const {
  if (!length_known_) length_ = carried_.has_evaluated() ? skin_length_of_last(carried_) : NAN, length_known_ = true;
  return length_;
}

void PressureModel::add_forces(World& w) {
  if (!updated_ || w.step % static_cast<std::uint64_t>(skin_.update_interval) == 0) update(w);
  for (std::size_t i : loaded_) {
    w.particles.force[i] += prestress_[i];
    w.particles.torque[i] += torque_[i];
  }
}

void PressureModel::report(ModelFigures& f, const World& w) const {
  f.scalars.push_back({figure::pressure_MPa, skin_.pressure_MPa});
  f.scalars.push_back({figure::skin_radius_mm, radius_});
  f.scalars.push_back({figure::skin_length_mm, length()});
  if (skin_.mode == SkinMode::constant_length) f.scalars.push_back({figure::target_length_mm, target_length_});
  if (skin_.mode == SkinMode::elastic) f.scalars.push_back({figure::rest_length_mm, rest_length_});
  f.particle_vectors.push_back({figure::prestress_N_per_mm, prestress_});
  f.particle_scalars.push_back({figure::prestress_torque_N_mm_per_mm, torque_});
  if (skin_.record_history) {
    f.series.push_back({figure::skin_length_mm, lengths_});
    f.series.push_back({figure::skin_radius_mm, radii_});
  }
  // The skin on the current positions, for drawings: its outline, and the direct (through the centre)
  // and skin (at the inflection points) forces of every covered arc.
  if (radius_ <= 0) return;
  Packing disks;
  auto particle_of = [&](std::size_t k) { return members_.empty() ? k : members_[k]; };
  const std::size_t n = members_.empty() ? w.particles.size() : members_.size();
  for (std::size_t k = 0; k < n; ++k)
    disks.push_back({w.particles.position[particle_of(k)], w.particles.radius[particle_of(k)] + skin_.inflation_mm});
  try {
    const Skin skin = compute_skin(disks, radius_, skin_.pressure_MPa);
    f.polylines.push_back({figure::skin_outline_mm, skin_outline(skin, disks)});
    std::vector<FigureArrow> direct, tension;
    for (const CoveredArc& a : skin.covered) {
      const Disk& d = disks[a.particle];
      direct.push_back({d.centre + d.radius * unit_at_angle(a.theta_start + 0.5 * a.alpha), a.prestress.direct});
      tension.push_back({a.start_point, a.prestress.skin_start});
      tension.push_back({a.end_point, a.prestress.skin_end});
    }
    f.arrows.push_back({figure::direct_force_N_per_mm, direct});
    f.arrows.push_back({figure::skin_force_N_per_mm, tension});
  } catch (const InputError&) {
    // A state whose skin no longer closes (a run that blew up) is drawn without it.
  }
}

void PressureModel::save(StateWriter& out) const {
  out.record("skin").real(radius_).real(target_length_).real(length()).count(updated_ ? 1 : 0);
  out.vecs("prestress", prestress_);
  out.reals("prestress_torque", torque_);
  if (skin_.record_history) {
    out.reals("skin_length_history", lengths_);
    out.reals("skin_radius_history", radii_);
  }
}

void PressureModel::restore(StateReader& in, const World& w) {
  in.record("skin");
  radius_ = in.finite();
  target_length_ = in.finite();
  length_ = in.finite();
  length_known_ = true;
  if (radius_ < 0 || target_length_ < 0 || length_ < 0) in.fail("the skin's radius and lengths must not be negative");
  updated_ = in.count() != 0;
  prestress_ = in.vecs("prestress");
  torque_ = in.reals("prestress_torque");
  if (prestress_.size() != w.particles.size() || torque_.size() != w.particles.size())
    in.fail("the prestress is given for " + std::to_string(prestress_.size()) + " particles, the scene has " +
            std::to_string(w.particles.size()));
  loaded_.clear();
  for (std::size_t i = 0; i < prestress_.size(); ++i)
    if (prestress_[i].x != 0.0 || prestress_[i].y != 0.0 || torque_[i] != 0.0) loaded_.push_back(i);
  if (skin_.record_history) {
    lengths_ = in.reals("skin_length_history");
    radii_ = in.reals("skin_radius_history");
  }
}

}  // namespace vac::dem
