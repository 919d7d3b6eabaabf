#pragma once
// Small readers the Models' scene parsers share.
#include <string_view>
#include <vector>

#include "core/vec2.hpp"
#include "core/vec3.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

// An array of particle indices, each in [0, count).
std::vector<std::size_t> read_particle_indices(const io::TomlTable& t, std::string_view key, std::size_t count);
// [x, y], finite.
Vec2 read_vec2(const io::TomlTable& t, std::string_view key, Vec2 fallback, const char* unit);
// [x, y, z], finite: a key of a 3D scene (two components are refused, naming the scene's dimension).
Vec3 read_vec3(const io::TomlTable& t, std::string_view key, Vec3 fallback, const char* unit);

}  // namespace vac::dem
