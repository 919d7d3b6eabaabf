vacuumatics_test(test_dem_physics
  SOURCES dem_physics_test.cpp
  LIBS vacuumatics_dem GSL::gsl
  LABELS dem)
vacuumatics_test(test_dem_engine
  SOURCES contact_list_test.cpp contact_model_test.cpp contact_force_3d_test.cpp restart_test.cpp scene_reader_test.cpp friction_test.cpp
  LIBS vacuumatics_dem
  LABELS dem)

# The LAMMPS engine: its mapping (no LAMMPS needed) and its runs against the native engine (skipped,
# with the reason, in a build without LAMMPS). No leak checking: Open MPI and LAMMPS keep their state
# until exit (tests/cli/run_command.hpp, allow_mpi_leaks, says more); the rest of ASan and UBSan run.
vacuumatics_test(test_engine_3d
  SOURCES engine_3d_test.cpp
  LIBS vacuumatics_dem
  LABELS dem)
target_compile_definitions(test_engine_3d PRIVATE VACUUMATICS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

vacuumatics_test(test_lammps_engine
  SOURCES lammps_mapping_test.cpp lammps_engine_test.cpp
  LIBS vacuumatics_dem
  LABELS lammps
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
target_compile_definitions(test_lammps_engine PRIVATE VACUUMATICS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

vacuumatics_test(test_bead_chain
  SOURCES bead_chain_test.cpp
  LIBS vacuumatics_verify
  LABELS dem)
target_compile_definitions(test_bead_chain PRIVATE VACUUMATICS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
