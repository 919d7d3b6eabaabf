include(GoogleTest)
function(vacuumatics_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE vacuumatics_options ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${T_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(io)
add_subdirectory(analytic)
add_subdirectory(skin)
add_subdirectory(verify)
add_subdirectory(dem)
add_subdirectory(protocols)
add_subdirectory(output)
add_subdirectory(fuzz)

# The CLI tests run the real program, as a user does.
vacuumatics_test(test_cli
  SOURCES cli/calc_command_test.cpp cli/skin_command_test.cpp cli/packing_command_test.cpp cli/simulate_command_test.cpp
          cli/verify_command_test.cpp cli/reliability_test.cpp cli/lammps_command_test.cpp cli/bead_chain_command_test.cpp
          cli/usability_test.cpp
  LIBS nlohmann_json::nlohmann_json vacuumatics_output
  LABELS cli)
target_compile_definitions(test_cli PRIVATE
  VACUUMATICS_CLI="$<TARGET_FILE:vacuumatics>"
  VACUUMATICS_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  VACUUMATICS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  $<$<BOOL:${VACUUMATICS_LAMMPS}>:VACUUMATICS_HAVE_LAMMPS>
  $<$<BOOL:${VACUUMATICS_SANITIZE}>:VACUUMATICS_SANITIZED>)
add_dependencies(test_cli vacuumatics)

# The Python module's tests (unittest, Debian's python3), run against the built module and program.
if(VACUUMATICS_PYTHON)
  add_subdirectory(python)
endif()

# The native half of the outside reference problem tests/lammps/pour_release/run.sh (not a test: it needs
# LAMMPS' examples and takes a few seconds).
if(NOT VACUUMATICS_SANITIZE)  # (a program to run by hand, not a test: the sanitizer build has no use for it)
  add_executable(pour_release_native lammps/pour_release/pour_release_native.cpp)
  target_link_libraries(pour_release_native PRIVATE vacuumatics_dem)
endif()

# The README and docs/ tested: every command of their shell and Python blocks is run and, where a block
# shows its output, compared to it (tests/docs/check_docs.py). Release build only: the sanitizer build's
# program prints the same and runs the same commands ten times slower.
if(NOT VACUUMATICS_SANITIZE AND VACUUMATICS_PYTHON)
  add_test(NAME docs.readme_and_docs_commands
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
      --cli $<TARGET_FILE:vacuumatics> --python-path ${PROJECT_BINARY_DIR}/python --repo ${PROJECT_SOURCE_DIR}
      $<$<BOOL:${VACUUMATICS_LAMMPS}>:--lammps> --mpiexec "${MPIEXEC_EXECUTABLE}")
  set_tests_properties(docs.readme_and_docs_commands PROPERTIES LABELS docs TIMEOUT 600)
endif()

# The style (.clang-format): every C++ file of the repository as clang-format 14 writes it. Release build
# only (one check is enough); scripts/install-deps.sh installs clang-format-14.
if(NOT VACUUMATICS_SANITIZE)
  find_program(VACUUMATICS_CLANG_FORMAT NAMES clang-format-14)
  if(VACUUMATICS_CLANG_FORMAT)
    add_test(NAME format.clang_format
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${VACUUMATICS_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
    set_tests_properties(format.clang_format PROPERTIES LABELS format)
  else()
    message(WARNING "clang-format-14 not found: the style check (ctest format.clang_format) is left out")
  endif()
endif()
