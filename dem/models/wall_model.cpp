#include "dem/models/wall_model.hpp"

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/model_parsing.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

std::unique_ptr<Model> WallModelSpec::create(const SceneSpec&) const {
  throw InputError("Model type 'walls' runs in 3D scenes only");
}

std::unique_ptr<Model3D> WallModelSpec::create_3d(const SceneSpec& scene) const {
  std::optional<ContactLawParameters> law;
  for (const auto& m : scene.models)
    if (auto l = m->contact_law(scene)) law = l;
  // Without a contact Model the walls take the material's Hertz law.
  return std::make_unique<WallModel>(planes, law ? *law : contact_law_of(scene.material, NormalLaw::hertz, 0),
                                     friction >= 0 ? friction : scene.material.friction);
}

void WallModelSpec::describe(SpecWriter& out) const {
  for (const WallPlane& p : planes) {
    out.value("px", p.point.x), out.value("py", p.point.y), out.value("pz", p.point.z);
    out.value("nx", p.normal.x), out.value("ny", p.normal.y), out.value("nz", p.normal.z);
  }
  out.value("friction", friction);
}

std::shared_ptr<const ModelSpec> read_wall_model(const io::TomlTable& t, const SceneSpec& scene) {
  if (scene.dimension != 3)
    t.fail("type",
           "'walls' are planes of a 3D scene ([scene] dimension = 3); a 2D scene holds its particles by supports");
  t.only_keys({"type", "planes", "friction"});
  auto spec = std::make_shared<WallModelSpec>();
  if (!t.has("planes")) t.fail("planes", "missing (an array of {point_mm = [x, y, z], normal = [nx, ny, nz]})");
  for (const io::TomlTable& p : t.tables("planes")) {
    p.only_keys({"point_mm", "normal"});
    if (!p.has("point_mm") || !p.has("normal")) p.fail_here("a plane needs point_mm and normal");
    const Vec3 point = read_vec3(p, "point_mm", {}, "mm"), normal = read_vec3(p, "normal", {}, "(a direction)");
    const double length = norm(normal);
    if (!(length > 0) || !std::isfinite(length)) p.fail("normal", "must be a non-zero direction");
    spec->planes.push_back({point, (1.0 / length) * normal});
  }
  if (spec->planes.empty()) t.fail("planes", "no planes");
  if (t.has("friction")) {
    spec->friction = t.number("friction");
    if (!(spec->friction >= 0) || !std::isfinite(spec->friction))
      t.fail("friction", format_number(spec->friction) + " must be finite and not negative");
  }
  return spec;
}

WallModel::WallModel(std::vector<WallPlane> planes, ContactLawParameters law, double friction)
    : planes_(std::move(planes)), law_(law), friction_(friction) {
  sphere_law_.damping_ratio = law_.damping_ratio;
  sphere_law_.tangential_stiffness_ratio = law_.tangential_stiffness_ratio;
  sphere_law_.linear = law_.law == NormalLaw::linear;
  // A sphere against a fixed wall: omega^2 = k / m (normal), 3.5 k_t / m (the slip, as between spheres).
  mode_factor_ = friction_ > 0 ? std::max(1.0, 3.5 * law_.tangential_stiffness_ratio) : 1.0;
  damping_factor_ = std::sqrt(1.0 + law_.damping_ratio * law_.damping_ratio) - law_.damping_ratio;
}

double WallModel::coefficient(double radius) const {
  if (sphere_law_.linear) return law_.linear_stiffness_MPa;  // N/mm in a 3D scene
  const double e_star =
      law_.hertz.young_modulus_MPa / (2.0 * (1.0 - law_.hertz.poisson_ratio * law_.hertz.poisson_ratio));
  return 4.0 / 3.0 * e_star * std::sqrt(radius);
}

void WallModel::initialise(World& w) {
  spring_.assign(planes_.size() * w.particles.size(), {});
  for (double m : w.particles.mass) min_mass_ = std::min(min_mass_, m);
}

void WallModel::add_forces(World& w) {
  auto& s = w.particles;
  const std::size_t n = s.size();
  reaction_.assign(n, {});
  double stiffest = 0;
  // Each sphere on its own, the planes in order: the same sums on any thread count.
  for (std::size_t p = 0; p < planes_.size(); ++p) {
    const WallPlane& plane = planes_[p];
    for (std::size_t i = 0; i < n; ++i) {
      Vec3& spring = spring_[p * n + i];
      const double gap = dot(s.position[i] - plane.point, plane.normal);  // centre to plane, mm
      const double overlap = s.radius[i] - gap;
      if (!(overlap > 0)) {
        spring = {};
        continue;
      }
      SpherePairInput<double> in;
      // i is the sphere, j the wall: the normal from the sphere to the wall.
      in.normal = {-plane.normal.x, -plane.normal.y, -plane.normal.z};
      in.overlap = overlap;
      in.radius_i = s.radius[i], in.radius_j = 0;
      in.reduced_mass = s.mass[i];
      in.hertz_coefficient = coefficient(s.radius[i]);
      in.relative_velocity = {-s.velocity[i].x, -s.velocity[i].y, -s.velocity[i].z};
      in.omega_i = {s.angular_velocity[i].x, s.angular_velocity[i].y, s.angular_velocity[i].z};
      in.omega_j = {0, 0, 0};
      Vec3Lanes<double> xi{spring.x, spring.y, spring.z};
      const SpherePairOutput<double> out = sphere_contact_force(sphere_law_, friction_, w.elapsed, in, xi);
      spring = {xi.x, xi.y, xi.z};
      const Vec3 on_sphere{-out.force_on_j.x, -out.force_on_j.y, -out.force_on_j.z};
      s.force[i] += on_sphere;
      s.torque[i] += Vec3{out.torque_i.x, out.torque_i.y, out.torque_i.z};
      reaction_[i] += on_sphere;
      stiffest = std::max(stiffest, out.stiffness);
    }
  }
  stiffest_ = stiffest;
}

double WallModel::critical_time_step(const World& w, double load_scale) const {
  double r_max = 0;
  for (double r : w.particles.radius) r_max = std::max(r_max, r);
  const double K = coefficient(r_max);
  const double k =
      sphere_law_.linear ? K : hertz_tangent_stiffness(K, hertz_overlap_for_force(K, 10 * std::max(load_scale, 1e-12)));
  return k > 0 ? damping_factor_ * 2.0 / std::sqrt(mode_factor_ * k / min_mass_) : INFINITY;
}

double WallModel::current_critical_time_step(const World&) const {
  return stiffest_ > 0 ? damping_factor_ * 2.0 / std::sqrt(mode_factor_ * stiffest_ / min_mass_) : INFINITY;
}

void WallModel::report(ModelFigures& f, const World&) const {
  f.particle_vectors_3d.push_back({figure::wall_force_N, reaction_});
  Vec3 total;
  for (const Vec3& r : reaction_) total += r;
  f.scalars.push_back({figure::wall_force_x_N, total.x});
  f.scalars.push_back({figure::wall_force_y_N, total.y});
  f.scalars.push_back({figure::wall_force_z_N, total.z});
}

void WallModel::save(StateWriter& out) const {
  std::size_t touching = 0;
  for (const Vec3& x : spring_) touching += x.x != 0 || x.y != 0 || x.z != 0;
  out.record("walls").count(spring_.size()).count(touching);
  for (std::size_t k = 0; k < spring_.size(); ++k)
    if (spring_[k].x != 0 || spring_[k].y != 0 || spring_[k].z != 0) out.record("w").count(k).vec(spring_[k]);
}

void WallModel::restore(StateReader& in, const World& w) {
  in.record("walls");
  const std::uint64_t size = in.count(), touching = in.count();
  if (size != planes_.size() * w.particles.size() || touching > size)
    in.fail("the walls' records are of another scene (" + std::to_string(size) + " springs)");
  std::vector<Vec3> springs(size);
  for (std::uint64_t k = 0; k < touching; ++k) {
    in.record("w");
    const std::uint64_t at = in.count();
    if (at >= size) in.fail("a wall spring's index is out of range");
    springs[at] = in.vec3();
  }
  spring_ = std::move(springs);
}

}  // namespace vac::dem
