add_library(vacuumatics_analytic
  input_error.cpp
  edge_particle.cpp)
target_link_libraries(vacuumatics_analytic PUBLIC vacuumatics_options)
