add_library(vacuumatics_analytic
  edge_particle.cpp
  disk_csv.cpp
  skin_trace.cpp
  skin_evaluate.cpp
  skin_gap_turns.cpp
  skin_scale.cpp
  skin_carried.cpp
  skin_walk_certificate.cpp
  skin_sampling.cpp
  skin_length_solve.cpp
  packing_generators.cpp
  contact_network.cpp
  truss_solve.cpp
  hertz_network.cpp
  packing_forces.cpp
  supported_network.cpp)
target_link_libraries(vacuumatics_analytic PUBLIC vacuumatics_core vacuumatics_io GSL::gsl Eigen3::Eigen)
