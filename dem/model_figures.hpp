#pragma once
// The figures a Model reports about itself, as plain named data: scalars (the skin radius), one value or
// vector per particle (the prestress, the support reactions) and histories (the skin length at every
// update, when recorded). Outputs write whatever is here, so a new Model's figures reach summary.json,
// the frame CSVs and the VTK files with no change to the writers. Names carry their units.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace vac::dem {

struct FigureArrow {
  Vec2 at;      // mm
  Vec2 vector;  // N/mm (a force)
};

struct ModelFigures {
  std::string model;  // the Model's type name, as in a scene's [[models]] type
  std::vector<std::pair<std::string, double>> scalars;
  std::vector<std::pair<std::string, std::vector<Vec2>>> particle_vectors;     // 2D scenes
  std::vector<std::pair<std::string, std::vector<Vec3>>> particle_vectors_3d;  // 3D scenes
  std::vector<std::pair<std::string, std::vector<double>>> particle_scalars;
  std::vector<std::pair<std::string, std::vector<double>>> series;
  // For drawings: lines (the skin's outline) and forces at points (the skin forces at the inflection
  // points). Computed when reported, not every step.
  std::vector<std::pair<std::string, std::vector<Vec2>>> polylines;
  std::vector<std::pair<std::string, std::vector<FigureArrow>>> arrows;

  std::optional<double> scalar(std::string_view name) const {
    for (const auto& [n, v] : scalars)
      if (n == name) return v;
    return std::nullopt;
  }
  const std::vector<Vec2>* particle_vector(std::string_view name) const {
    for (const auto& [n, v] : particle_vectors)
      if (n == name) return &v;
    return nullptr;
  }
  const std::vector<Vec3>* particle_vector_3d(std::string_view name) const {
    for (const auto& [n, v] : particle_vectors_3d)
      if (n == name) return &v;
    return nullptr;
  }
  const std::vector<double>* particle_scalar(std::string_view name) const {
    for (const auto& [n, v] : particle_scalars)
      if (n == name) return &v;
    return nullptr;
  }
  const std::vector<double>* history(std::string_view name) const {
    for (const auto& [n, v] : series)
      if (n == name) return &v;
    return nullptr;
  }
};

}  // namespace vac::dem
