#pragma once
// Scenes: TOML files that give the particles, the material, the Models with their parameters, the run
// controls and the outputs. The format, with every key, its unit and its default, is docs/scenes.md.
// Any error names the file, the line and the key (io::TomlError); bad values are InputError-like
// TomlErrors too.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/model.hpp"
#include "dem/simulation.hpp"

namespace vac::dem {

struct OutputOptions {
  std::uint64_t frame_interval = 0;  // steps between frames; 0: the final frame only
  bool csv = true, vtk = true, svg = true;
};

struct Scene {
  std::filesystem::path file;
  std::string name;
  World world;
  std::vector<std::unique_ptr<Model>> models;
  RunControls controls;
  ContactLawParameters contact_law;
  bool has_contact_model = false;
  OutputOptions output;
};

Scene load_scene(const std::filesystem::path& file);

}  // namespace vac::dem
