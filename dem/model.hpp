#pragma once
// A Model (HADES' "actuator") adds its own force and torque to the particles, independently of every
// other Model. A scene lists the Models it needs; no other Model runs. The step calls the force Models
// in scene order, then the supports (which cancel the held components and record the reactions), then
// global damping (which needs the net force).
#include <memory>
#include <string>

#include "dem/world.hpp"

namespace vac::dem {

enum class ModelStage { force, support, damping };

class Model {
public:
  virtual ~Model() = default;
  virtual const char* name() const = 0;
  virtual ModelStage stage() const { return ModelStage::force; }
  virtual void add_forces(World& world) = 0;
  // The largest force this Model may put on one particle (N/mm), for the automatic time step.
  virtual double force_scale(const World&) const { return 0; }
};

}  // namespace vac::dem
