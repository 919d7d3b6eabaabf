#pragma once
// Bending scenes: a TOML file with a [bending] table describes a beam test instead of a free scene
// (docs/scenes.md, "Bending scenes"). `vacuumatics simulate` runs either kind.
#include <filesystem>
#include <string>

#include "dem/beam_bending.hpp"

namespace vac::dem {

bool is_bending_scene(const std::filesystem::path& file);

struct BeamScene {
  std::string name;
  BeamBendingSpec spec;
};
BeamScene load_beam_scene(const std::filesystem::path& file);

// Writes load_deflection.csv and .svg, network_<level>.svg for every snapshot, and bending.json
// (span, EI, linearity, first opening, the curve) into `directory`, each atomically.
void write_bending_outputs(const std::filesystem::path& directory, const BeamScene& scene, const BeamBendingResult& result);

}  // namespace vac::dem
