#pragma once
// The atmospheric pressure Model: the prestress of the skin (analytic/skin.hpp) on the edge particles,
// recomputed every `update_interval` steps and held in between. The skin radius is fixed, or re-solved
// at every update so that the skin keeps its initial length (an inextensible skin, as HADES does), or
// from an elastic skin's EA and rest length.
#include <vector>

#include "dem/model.hpp"

namespace vac::dem {

enum class SkinMode { fixed_radius, constant_length, elastic };

struct PressureModelParameters {
  double pressure_MPa = 0.1;
  double skin_radius_mm = 50;   // fixed radius, or the starting guess of the other modes
  SkinMode mode = SkinMode::fixed_radius;
  double axial_stiffness = 0;   // elastic: EA [N/mm per mm of depth]
  double rest_length_mm = 0;    // elastic: L0
  int update_interval = 1;
  // The particles the skin encloses; empty: all. Support bodies of a bending test stand outside it.
  std::vector<std::size_t> members;

  static PressureModelParameters fixed(double pressure_MPa, double skin_radius_mm) {
    PressureModelParameters p;
    p.pressure_MPa = pressure_MPa;
    p.skin_radius_mm = skin_radius_mm;
    return p;
  }
};

class PressureModel final : public Model {
public:
  explicit PressureModel(PressureModelParameters p) : p_(p) {}
  const char* name() const override { return "atmospheric_pressure"; }
  void add_forces(World& world) override;
  // F_v <= 2 P_v (R_p + R_s), the bound of eqs. 2 and 5 with sin(alpha/2) <= 1.
  double force_scale(const World& w) const override {
    double r = 0;
    for (double x : w.particles.radius) r = r > x ? r : x;
    return 2 * p_.pressure_MPa * (r + (radius_ > 0 ? radius_ : p_.skin_radius_mm));
  }
  const PressureModelParameters& parameters() const { return p_; }
  double target_length() const { return target_length_; }
  double current_radius() const { return radius_; }
  // The skin length at each update, for the constant-length and elastic checks (mm).
  const std::vector<double>& length_history() const { return lengths_; }
  const std::vector<double>& radius_history() const { return radii_; }
  void set_pressure(double p) { p_.pressure_MPa = p; }
  // Restart: the cached forces stand in for the state between updates.
  void restore(double skin_radius, double target_length) { radius_ = skin_radius, target_length_ = target_length; }

private:
  void update(World& world);
  PressureModelParameters p_;
  double radius_ = 0, target_length_ = 0;
  std::vector<double> lengths_, radii_;
};

}  // namespace vac::dem
