find_package(OpenMP REQUIRED)
add_library(vacuumatics_dem
  contact_list.cpp
  contact_model.cpp
  pressure_model.cpp
  simulation.cpp)
target_link_libraries(vacuumatics_dem PUBLIC vacuumatics_analytic OpenMP::OpenMP_CXX)
