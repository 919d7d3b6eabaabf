#include "python/scene_dict.hpp"

#include <toml++/toml.h>
#include <cstdint>
#include <sstream>
#include <variant>

#include "core/input_error.hpp"

namespace vac::python {
namespace {

using TomlValue = std::variant<bool, std::int64_t, double, std::string, toml::table, toml::array>;

// One TOML value from a Python one; `where` is its key path, for the error. bool before int: Python's
// bool is an int.
TomlValue convert(const py::handle v, const std::string& where) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    try {
      return v.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw InputError("scene" + where + " = " + py::str(v).cast<std::string>() + ": an integer beyond 64 bits");
    }
  }
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    toml::table t;
    for (const auto& [k, x] : v.cast<py::dict>()) {
      const std::string key = py::str(k).cast<std::string>();
      std::visit([&](auto&& e) { t.insert_or_assign(key, std::move(e)); }, convert(x, where + "['" + key + "']"));
    }
    return t;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    toml::array a;
    std::size_t k = 0;
    for (const py::handle x : v)
      std::visit([&](auto&& e) { a.push_back(std::move(e)); }, convert(x, where + "[" + std::to_string(k++) + "]"));
    return a;
  }
  if (py::hasattr(v, "tolist")) {  // NumPy arrays and scalars
    const py::object plain = v.attr("tolist")();
    if (!plain.is(v)) return convert(plain, where);
  }
  throw InputError("scene" + where + ": a value of type " + py::str(v.get_type().attr("__name__")).cast<std::string>() +
                   " has no place in a scene (use numbers, strings, booleans, lists and dicts)");
}

}  // namespace

std::string scene_dict_to_toml(const py::dict& scene) {
  const TomlValue root = convert(scene, "");
  std::ostringstream out;
  out << toml::toml_formatter(std::get<toml::table>(root));
  return out.str();
}

}  // namespace vac::python
