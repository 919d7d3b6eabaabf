#pragma once
// Scene files (TOML, docs/scenes.md) into a SceneSpec. Any error names the file, the line and the key
// (io::TomlError, an InputError): a missing required key at its table's line, an unknown key, a value of
// the wrong type or out of range, a Model type no one registered, a Model listed twice that may appear
// once.
#include <filesystem>
#include <string_view>

#include "dem/scene_spec.hpp"

namespace vac::dem {

SceneSpec read_scene(const std::filesystem::path& file);
// The same from text, as if read from `name` (tests, fuzzing).
SceneSpec read_scene_text(std::string_view text, const std::filesystem::path& name);

}  // namespace vac::dem
