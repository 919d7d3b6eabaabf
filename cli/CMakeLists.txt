add_executable(vacuumatics main.cpp interrupt.cpp calc_command.cpp skin_command.cpp packing_command.cpp simulate_command.cpp
               verify_command.cpp)
target_link_libraries(vacuumatics PRIVATE vacuumatics_analytic vacuumatics_dem vacuumatics_output vacuumatics_protocols vacuumatics_verify vacuumatics_io CLI11::CLI11)
