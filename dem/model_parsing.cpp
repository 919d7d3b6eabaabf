#include "dem/model_parsing.hpp"

#include <cmath>

namespace vac::dem {

std::vector<std::size_t> read_particle_indices(const io::TomlTable& t, std::string_view key, std::size_t count) {
  const toml::node* n = t.node(key);
  if (!n) t.fail(key, "missing (an array of particle indices is required)");
  const toml::array* a = n->as_array();
  if (!a) t.fail(key, "must be an array of particle indices");
  std::vector<std::size_t> out;
  for (const toml::node& e : *a) {
    const auto v = e.value_exact<long long>();
    if (!v || *v < 0 || static_cast<unsigned long long>(*v) >= count)
      t.fail_at(e, t.key_path(key), "particle indices run from 0 to " + std::to_string(count - 1));
    out.push_back(static_cast<std::size_t>(*v));
  }
  return out;
}

Vec2 read_vec2(const io::TomlTable& t, std::string_view key, Vec2 fallback, const char* unit) {
  const toml::node* n = t.node(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  double v[2] = {0, 0};
  bool ok = a && a->size() == 2;
  for (std::size_t k = 0; ok && k < 2; ++k) {
    const auto x = (*a)[k].value<double>();
    ok = x && std::isfinite(*x);
    if (ok) v[k] = *x;
  }
  if (!ok) t.fail(key, std::string("must be [x, y] in ") + unit + ", finite");
  return {v[0], v[1]};
}

Vec3 read_vec3(const io::TomlTable& t, std::string_view key, Vec3 fallback, const char* unit) {
  const toml::node* n = t.node(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (a && a->size() == 2)
    t.fail(key,
           std::string("has two components, but the scene is 3D ([scene] dimension = 3): give [x, y, z] in ") + unit);
  double v[3] = {0, 0, 0};
  bool ok = a && a->size() == 3;
  for (std::size_t k = 0; ok && k < 3; ++k) {
    const auto x = (*a)[k].value<double>();
    ok = x && std::isfinite(*x);
    if (ok) v[k] = *x;
  }
  if (!ok) t.fail(key, std::string("must be [x, y, z] in ") + unit + ", finite");
  return {v[0], v[1], v[2]};
}

}  // namespace vac::dem
