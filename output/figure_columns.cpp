#include "output/figure_columns.hpp"

#include <algorithm>

namespace vac::output {

std::vector<VectorColumn> vector_columns(const dem::Snapshot& s) {
  std::vector<VectorColumn> columns;
  for (const dem::ModelFigures& m : s.models)
    for (const auto& [figure_name, v] : m.particle_vectors) {
      const std::string& name = figure_name;  // a plain reference: clang 14 cannot capture a structured binding
      auto it = std::find_if(columns.begin(), columns.end(), [&](const VectorColumn& c) { return c.name == name; });
      if (it == columns.end()) it = columns.insert(columns.end(), {name, std::vector<Vec2>(s.size())});
      for (std::size_t i = 0; i < s.size() && i < v.size(); ++i) it->values[i] += v[i];
    }
  return columns;
}

std::vector<ScalarColumn> scalar_columns(const dem::Snapshot& s) {
  std::vector<ScalarColumn> columns;
  for (const dem::ModelFigures& m : s.models)
    for (const auto& [figure_name, v] : m.particle_scalars) {
      const std::string& name = figure_name;
      auto it = std::find_if(columns.begin(), columns.end(), [&](const ScalarColumn& c) { return c.name == name; });
      if (it == columns.end()) it = columns.insert(columns.end(), {name, std::vector<double>(s.size())});
      for (std::size_t i = 0; i < s.size() && i < v.size(); ++i) it->values[i] += v[i];
    }
  return columns;
}

}  // namespace vac::output
