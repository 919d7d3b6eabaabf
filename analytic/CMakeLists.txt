# The closed forms (the paper's equations 1-7), packing generators and the force networks of a packing
# under given loads. Links nothing of the project's but core/.
add_library(vacuumatics_analytic
  edge_particle.cpp
  packing_generators.cpp
  contact_network.cpp
  truss_solve.cpp
  supported_network.cpp
  sphere_packings.cpp)
target_link_libraries(vacuumatics_analytic PUBLIC vacuumatics_core GSL::gsl Eigen3::Eigen)
