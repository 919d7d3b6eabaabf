# The skin of any disk packing (the Atmospheric Pressure Model's imaginary skin) and the packing's
# forces under it. Built on the closed forms (analytic/); the DEM's pressure Model and the bead chain's
# layout use it.
add_library(vacuumatics_skin
  trace.cpp
  evaluate.cpp
  gap_turns.cpp
  compute.cpp
  carried.cpp
  outline.cpp
  walk_certificate.cpp
  sampling.cpp
  length_solve.cpp
  prestress_loads.cpp
  hertz_network.cpp
  packing_forces.cpp)
target_link_libraries(vacuumatics_skin PUBLIC vacuumatics_analytic)
