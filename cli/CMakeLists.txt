add_executable(vacuumatics main.cpp interrupt.cpp calc_command.cpp skin_command.cpp packing_command.cpp simulate_command.cpp
               verify_command.cpp)
# The version the program reports: the project's, and the commit it was built from, refreshed at every
# build (cli/write_version.cmake).
add_custom_target(vacuumatics_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/commit.hpp)
add_dependencies(vacuumatics vacuumatics_commit)
target_include_directories(vacuumatics PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(vacuumatics PRIVATE VACUUMATICS_VERSION="${PROJECT_VERSION}")
target_link_libraries(vacuumatics PRIVATE vacuumatics_skin vacuumatics_dem vacuumatics_output vacuumatics_protocols vacuumatics_verify vacuumatics_io CLI11::CLI11)
