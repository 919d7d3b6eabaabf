find_package(NLopt REQUIRED)
add_library(vacuumatics_verify
  printed_value.cpp
  printed_table.cpp
  scenario.cpp
  fits.cpp
  check_helpers.cpp
  engine_checks.cpp
  check_context.cpp
  run_cache.cpp
  fit_checks.cpp
  friction_checks.cpp
  dem_3d_checks.cpp
  dem_checks.cpp
  beam_checks.cpp
  membrane_measures.cpp
  membrane_checks.cpp
  checks.cpp
  driver.cpp
  reports.cpp
  baseline.cpp)
find_package(Threads REQUIRED)
target_link_libraries(vacuumatics_verify PUBLIC Threads::Threads vacuumatics_skin vacuumatics_dem vacuumatics_protocols vacuumatics_output vacuumatics_io tomlplusplus::tomlplusplus NLopt::nlopt nlohmann_json::nlohmann_json)
