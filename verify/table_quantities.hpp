#pragma once
// The quantities a printed table of a regular edge particle can hold, by their names in data/ CSV files.
#include <string>

#include "analytic/edge_particle.hpp"

namespace vac::verify {

inline bool is_table_quantity(const std::string& q) {
  return q == "alpha" || q == "F_v;dir" || q == "F_s" || q == "F_v;indir" || q == "F_v" || q == "F_n";
}
constexpr const char* table_quantity_names = "alpha, F_v;dir, F_s, F_v;indir, F_v, F_n";

// Precondition: is_table_quantity(q).
inline double table_quantity(const RegularEdgeForces& r, const std::string& q) {
  if (q == "alpha") return r.forces.angles.alpha;
  if (q == "F_v;dir") return r.forces.F_dir;
  if (q == "F_s") return r.forces.F_s_ij;
  if (q == "F_v;indir") return r.forces.F_indir;
  if (q == "F_v") return r.forces.F_v;
  return r.F_n;
}

}  // namespace vac::verify
