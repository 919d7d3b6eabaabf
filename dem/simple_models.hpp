#pragma once
// The small Models: gravity, point loads, supports, global damping.
#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/model.hpp"

namespace vac::dem {

class GravityModel final : public Model {
public:
  explicit GravityModel(Vec2 acceleration_mm_s2) : g_(acceleration_mm_s2) {}
  const char* name() const override { return "gravity"; }
  void add_forces(World& w) override {
    for (std::size_t i = 0; i < w.particles.size(); ++i) w.particles.force[i] += w.particles.mass[i] * g_;
  }
  double force_scale(const World& w) const override {
    double m = 0;
    for (double x : w.particles.mass) m = m > x ? m : x;
    return m * norm(g_);
  }

private:
  Vec2 g_;
};

struct PointLoad {
  std::size_t particle = 0;
  Vec2 force;  // N/mm at full load
};

// Point loads, ramped linearly from zero over `ramp_steps` steps (0: applied at once).
class PointLoadModel final : public Model {
public:
  PointLoadModel(std::vector<PointLoad> loads, std::uint64_t ramp_steps) : loads_(std::move(loads)), ramp_(ramp_steps) {}
  const char* name() const override { return "point_loads"; }
  void add_forces(World& w) override {
    const double f = factor_ * (ramp_ == 0 ? 1.0 : std::min(1.0, static_cast<double>(w.step) / static_cast<double>(ramp_)));
    for (const PointLoad& l : loads_) w.particles.force[l.particle] += f * l.force;
  }
  const std::vector<PointLoad>& loads() const { return loads_; }
  // Load control: scale every load to `factor` of its given force from now on (the ramp is done).
  void set_factor(double factor) { factor_ = factor; ramp_ = 0; }
  double force_scale(const World&) const override {
    double f = 0;
    for (const PointLoad& l : loads_) f = f > norm(l.force) ? f : norm(l.force);
    return f;
  }

private:
  std::vector<PointLoad> loads_;
  std::uint64_t ramp_;
  double factor_ = 1.0;
};

// Supports hold chosen degrees of freedom: the held components of the net force become the reaction
// (recorded), and the integrator keeps those components of the velocity at zero.
class SupportModel final : public Model {
public:
  const char* name() const override { return "supports"; }
  ModelStage stage() const override { return ModelStage::support; }
  void add_forces(World& w) override {
    ParticleState& s = w.particles;
    w.reaction.assign(s.size(), {});
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.constraint[i] & hold_x) w.reaction[i].x = -s.force[i].x, s.force[i].x = 0;
      if (s.constraint[i] & hold_y) w.reaction[i].y = -s.force[i].y, s.force[i].y = 0;
      if (s.constraint[i] & hold_rotation) s.torque[i] = 0;
    }
  }
};

// Global damping towards a static state: viscous (F -= c m v, c in 1/s) or Cundall's local non-viscous
// damping (each component F_k -= alpha |F_k| sign(v_k), 0 < alpha < 1), which leaves the static state
// untouched and does not depend on the mass scale.
enum class DampingKind { viscous, cundall };
class DampingModel final : public Model {
public:
  DampingModel(DampingKind kind, double coefficient) : kind_(kind), c_(coefficient) {}
  const char* name() const override { return "damping"; }
  ModelStage stage() const override { return ModelStage::damping; }
  void add_forces(World& w) override {
    ParticleState& s = w.particles;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (kind_ == DampingKind::viscous) {
        s.force[i] -= c_ * s.mass[i] * s.velocity[i];
        s.torque[i] -= c_ * s.inertia[i] * s.angular_velocity[i];
      } else {
        s.force[i].x -= c_ * std::fabs(s.force[i].x) * sign(s.velocity[i].x);
        s.force[i].y -= c_ * std::fabs(s.force[i].y) * sign(s.velocity[i].y);
        s.torque[i] -= c_ * std::fabs(s.torque[i]) * sign(s.angular_velocity[i]);
      }
    }
  }

private:
  static double sign(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }
  DampingKind kind_;
  double c_;
};

}  // namespace vac::dem
