#pragma once
// The one place a Snapshot is put together, for every engine and dimension: the particles' motion and the
// contacts as the engine has them (the native engine's World, or what LAMMPS gathers), and from the World
// and its Models everything else: radii, holds, each Model's figures, the clock and the residual.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dem/model.hpp"
#include "dem/snapshot.hpp"
#include "dem/world.hpp"

namespace vac::dem {

// The particles' motion as an engine holds it, in the World's particle order.
struct SnapshotMotion {
  std::vector<Vec2> position, velocity, force;          // mm, mm/s, N/mm (2D)
  std::vector<double> angle, angular_velocity, torque;  // rad, rad/s, N mm/mm (2D)
  SpatialMotion spatial;                                // 3D
  std::vector<SnapshotContact> contacts;                // in contact, in (i, j) order
};

// The native engine's motion: the World's own particles and contact pairs.
SnapshotMotion motion_of(const World& world);
SnapshotMotion motion_of(const World3D& world);

// `own_figures(model, figures)` may fill a Model's figures itself and return true (LAMMPS, whose contacts
// the World's contact list does not hold, reports the contact Model's from its own); otherwise the
// Model reports from the World.
template <class S>
using BasicFigureOverride = std::function<bool(const BasicModel<S>&, ModelFigures&)>;
using FigureOverride = BasicFigureOverride<Planar>;
template <class S>
Snapshot build_snapshot(const char* engine, SnapshotMotion motion, const BasicWorld<S>& world,
                        const std::vector<std::unique_ptr<BasicModel<S>>>& models, const Residual& residual,
                        const BasicFigureOverride<S>& own_figures = {});

}  // namespace vac::dem
