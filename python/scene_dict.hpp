#pragma once
// A scene given as a Python dict, written as TOML text for the scene readers: the dict holds exactly
// what a scene file would (docs/scenes.md), so both go through one reader and one set of checks.
#include <string>

#include "python/bindings.hpp"

namespace vac::python {

// ValueError naming the key for a value with no TOML form (None, an object).
std::string scene_dict_to_toml(const py::dict& scene);

}  // namespace vac::python
