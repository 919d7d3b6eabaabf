find_package(OpenMP REQUIRED)
add_library(vacuumatics_dem
  contact_list.cpp
  contact_model.cpp
  pressure_model.cpp
  simulation.cpp
  scene.cpp
  run_output.cpp
  restart.cpp
  beam_bending.cpp
  beam_scene.cpp)
target_link_libraries(vacuumatics_dem PUBLIC vacuumatics_analytic vacuumatics_io OpenMP::OpenMP_CXX)
