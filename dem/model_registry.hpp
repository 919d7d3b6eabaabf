#pragma once
// The Models a scene may name, by their `type`, each with the parser that reads its [[models]] entry
// into a spec. LAMMPS registers its styles the same way; adding a Model adds one line to the table in
// model_registry.cpp and no branch anywhere else.
#include <memory>
#include <string_view>
#include <vector>

#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct SceneSpec;
using ModelParser = std::shared_ptr<const ModelSpec> (*)(const io::TomlTable& entry, const SceneSpec& scene_so_far);

struct ModelType {
  std::string_view type;
  ModelParser parse;
  // Runs in 3D scenes too (its spec's create_3d); a 3D scene naming any other type is refused before
  // the entry is parsed.
  bool three_d = false;
};

const std::vector<ModelType>& model_types();
const ModelType* find_model_type(std::string_view type);

}  // namespace vac::dem
