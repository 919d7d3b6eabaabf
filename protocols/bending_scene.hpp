#pragma once
// Bending scenes: a TOML file with a [bending] table describes a beam test instead of a free scene
// (docs/scenes.md, "Bending scenes"): a generator ([beam]) and a loading protocol ([bending]) over the
// same [material] and skin ([skin], the keys of an atmospheric_pressure Model) a plain scene has, read by
// the same parsers. `vacuumatics simulate` runs either kind.
#include <filesystem>
#include <string>
#include <string_view>

#include "output/output_directory.hpp"
#include "protocols/beam_bending.hpp"

namespace vac::protocols {

bool is_bending_scene(const std::filesystem::path& file);

struct BendingScene {
  std::string name;
  BeamBendingSpec spec;
};
BendingScene read_bending_scene(const std::filesystem::path& file);
// The same from text, as if read from `name` (the Python module's scene dicts).
BendingScene read_bending_scene_text(std::string_view text, const std::filesystem::path& name);

// Writes load_deflection.csv and .svg, network_<level>.svg for every snapshot, and bending.json
// (span, EI, linearity, first opening, the curve) into `directory`, each atomically.
void write_bending_outputs(output::OutputDirectory& directory, const BendingScene& scene,
                           const BeamBendingResult& result);

}  // namespace vac::protocols
