#pragma once
// A Model (HADES' "actuator") adds its own force and torque to the particles, independently of every
// other Model. A scene lists the Models it needs; no other Model runs. The step calls the force Models
// in scene order, then the supports (which cancel the held components and record the reactions), then
// global damping (which needs the net force).
//
// A Model owns its state and reports it: its bound on the time step, its health checks, its figures,
// and its part of the restart. A ModelSpec is the plain-data description a scene file loads into; it
// creates the runtime Model. Adding a Model is one file (spec, parser, Model) and one line in
// model_registry.cpp.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "dem/contact_force.hpp"
#include "dem/model_figures.hpp"
#include "dem/run_controls.hpp"
#include "dem/spec_writer.hpp"
#include "dem/state_io.hpp"
#include "dem/world.hpp"

namespace vac::dem {

enum class ModelStage { force, support, damping };

// A Model is written for a dimension (dem/space.hpp): Model for 2D scenes, Model3D for 3D ones. A spec
// that has both creates the one its scene needs (ModelSpec::create, create_3d).
template <class S>
class BasicModel {
public:
  using World = BasicWorld<S>;
  virtual ~BasicModel() = default;
  virtual const char* name() const = 0;  // the scene's type name
  virtual ModelStage stage() const { return ModelStage::force; }
  // Once, before any Model is initialised: bodies this Model brings, appended after the scene's
  // particles (a bead chain's beads).
  virtual void add_bodies(World&) {}
  // Once, before the first force evaluation (a support marks its particles' held degrees of freedom).
  virtual void initialise(World&) {}
  virtual void add_forces(World& world) = 0;

  // The largest force this Model may put on one particle (N/mm), for the automatic time step.
  virtual double force_scale(const World&) const { return 0; }
  // The stable time step this Model allows before the run (s), given the largest force any Model
  // applies (N/mm); INFINITY: no bound.
  virtual double critical_time_step(const World&, double /*load_scale*/) const { return INFINITY; }
  // The same, from the state of the last force evaluation (checked after every step).
  virtual double current_critical_time_step(const World&) const { return INFINITY; }
  // Throws SimulationError (naming the step) when the run has gone wrong in this Model's terms.
  virtual void check_health(const World&, const RunControls&) const {}

  virtual void report(ModelFigures&, const World&) const {}
  // Restart: the state the next step reads, in this Model's own records.
  virtual void save(StateWriter&) const {}
  virtual void restore(StateReader&, const World&) {}
  // Whether this Model finds the contacts and their forces (an engine with contacts of its own, LAMMPS,
  // reports this Model's figures from those).
  virtual bool computes_contacts() const { return false; }
  // A protocol's control of a running scene (the point loads' "load_factor"); false: not this Model's.
  virtual bool set_control(std::string_view /*name*/, double /*value*/) { return false; }
};

using Model = BasicModel<Planar>;
using Model3D = BasicModel<Spatial>;

struct SceneSpec;

// What a Model is, for the code that reasons about a scene's Models without knowing their types (the
// scene reader, the LAMMPS mapping, the run diagnosis): each Model's spec says it of itself.
struct ModelTraits {
  bool skin = false;        // a model of the vacuum's skin: a scene takes one (the APM, the bead chain)
  bool body_force = false;  // a load on every particle with a net resultant (gravity): it needs supports
  bool holds = false;       // holds degrees of freedom (supports)
  bool damps = false;       // damps the motion globally (relaxation = "damped" needs one)
  // Reads only the particles' state and its own parameters: no contact list, no bodies of its own (so
  // it runs unchanged inside LAMMPS' fix external callback, on the state gathered there).
  bool state_only = false;
};

class ModelSpec {
public:
  virtual ~ModelSpec() = default;
  virtual const char* type() const = 0;
  // A scene may list this type once at most (two contact laws, or two skins, would count twice).
  virtual bool once_per_scene() const { return true; }
  virtual std::unique_ptr<Model> create(const SceneSpec& scene) const = 0;
  // The Model of a 3D scene, for a type the registry lists as three_d (the scene reader refuses the others).
  virtual std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const;
  virtual void describe(SpecWriter& out) const = 0;
  // The vacuum pressure this Model applies (MPa), for the plausibility warnings; none for most Models.
  virtual std::optional<double> vacuum_pressure_MPa() const { return std::nullopt; }
  virtual ModelTraits traits() const { return {}; }
  // The contact law this Model applies on the scene's material; none but for the contact Model.
  virtual std::optional<ContactLawParameters> contact_law(const SceneSpec& /*scene*/) const { return std::nullopt; }
};

}  // namespace vac::dem
