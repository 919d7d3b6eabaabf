#pragma once
// The per-particle figures of a Snapshot as named columns, the same for every writer (CSV, VTK, JSON):
// each per-particle vector figure, summed over the Models that report it, and each per-particle
// scalar figure, in the order the Models report them. A new Model's figures appear with no change here.
#include <string>
#include <vector>

#include "dem/snapshot.hpp"

namespace vac::output {

struct VectorColumn {
  std::string name;  // e.g. "prestress_N_per_mm"
  std::vector<Vec2> values;
};
struct ScalarColumn {
  std::string name;  // e.g. "prestress_torque_N_mm_per_mm"
  std::vector<double> values;
};

std::vector<VectorColumn> vector_columns(const dem::Snapshot& s);
std::vector<ScalarColumn> scalar_columns(const dem::Snapshot& s);

}  // namespace vac::output
