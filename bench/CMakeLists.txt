add_executable(bench_edge_particle bench_edge_particle.cpp)
target_link_libraries(bench_edge_particle PRIVATE vacuumatics_analytic benchmark::benchmark benchmark::benchmark_main)
add_executable(bench_skin bench_skin.cpp)
target_link_libraries(bench_skin PRIVATE vacuumatics_skin vacuumatics_io vacuumatics_options benchmark::benchmark benchmark::benchmark_main)
add_executable(bench_truss bench_truss.cpp)
target_link_libraries(bench_truss PRIVATE vacuumatics_skin benchmark::benchmark benchmark::benchmark_main)
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE vacuumatics_dem benchmark::benchmark benchmark::benchmark_main)
if(VACUUMATICS_LAMMPS)
  add_executable(engines_side_by_side engines_side_by_side.cpp)
  target_link_libraries(engines_side_by_side PRIVATE vacuumatics_dem vacuumatics_options)
endif()

add_executable(bench_bead_chain bench_bead_chain.cpp)
target_link_libraries(bench_bead_chain PRIVATE vacuumatics_dem benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_bead_chain PRIVATE VACUUMATICS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The speed-accuracy study (minutes): a ctest only under the label `long` (make test-long), at 1000
# disks and one run a setting; bench/speed_accuracy_study --repeats 3 is the study itself.
add_executable(speed_accuracy_study speed_accuracy_study.cpp)
target_link_libraries(speed_accuracy_study PRIVATE vacuumatics_protocols vacuumatics_options)
add_test(NAME SpeedAccuracyStudy COMMAND speed_accuracy_study --repeats 1 --disks 1000)
set_tests_properties(SpeedAccuracyStudy PROPERTIES LABELS long)
