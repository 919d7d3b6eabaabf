# Fuzz targets. Each harness is built twice: as a replay program (any compiler) that CTest runs over the
# committed corpus and every input that ever crashed (regressions/), within seconds; and, with
# VACUUMATICS_FUZZ=ON under clang, as a libFuzzer program that `make fuzz` runs for a set time.
set(FUZZ_HARNESSES scene_reader disk_csv scenario restart cli_numbers figures)
set(FUZZ_LIBS_scene_reader vacuumatics_dem)
set(FUZZ_LIBS_disk_csv vacuumatics_skin vacuumatics_io)
set(FUZZ_LIBS_scenario vacuumatics_verify)
set(FUZZ_LIBS_restart vacuumatics_dem)
set(FUZZ_LIBS_figures vacuumatics_output)
set(FUZZ_LIBS_cli_numbers vacuumatics_analytic vacuumatics_io CLI11::CLI11)
set(FUZZ_SOURCES_cli_numbers ${PROJECT_SOURCE_DIR}/cli/calc_command.cpp)

foreach(h ${FUZZ_HARNESSES})
  add_executable(fuzz_replay_${h} fuzz_${h}.cpp replay_main.cpp ${FUZZ_SOURCES_${h}})
  target_link_libraries(fuzz_replay_${h} PRIVATE vacuumatics_options ${FUZZ_LIBS_${h}})
  add_test(NAME fuzz_replay.${h}
           COMMAND fuzz_replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  set_tests_properties(fuzz_replay.${h} PROPERTIES LABELS fuzz TIMEOUT 120)
  if(VACUUMATICS_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.cpp ${FUZZ_SOURCES_${h}})
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${h} PRIVATE vacuumatics_options ${FUZZ_LIBS_${h}})
  endif()
endforeach()
