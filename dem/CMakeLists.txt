find_package(OpenMP REQUIRED)
add_library(vacuumatics_dem
  contact_list.cpp
  state_io.cpp
  material.cpp
  skin_spec.cpp
  scene_spec.cpp
  model_parsing.cpp
  model_registry.cpp
  models/contact_model.cpp
  models/contact_model_3d.cpp
  models/contact_model_3d_avx512.cpp
  models/pressure_model.cpp
  models/gravity_model.cpp
  models/point_load_model.cpp
  models/support_model.cpp
  models/damping_model.cpp
  models/wall_model.cpp
  models/bead_chain_layout.cpp
  models/bead_chain_model.cpp
  scene_reader.cpp
  simulation.cpp
  native_engine.cpp
  snapshot_builder.cpp
  lammps/lammps_mapping.cpp
  lammps/mpi_context.cpp)
# The 3D pair loop's eight-wide path: this file alone is built for AVX-512F and VL (called only where the
# processor has it), outside the unity build so that no other file shares its instruction set.
set_source_files_properties(models/contact_model_3d_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512vl"
                            SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(vacuumatics_dem PUBLIC vacuumatics_skin vacuumatics_io OpenMP::OpenMP_CXX)
# The LAMMPS engine, when Debian's liblammps-dev is installed (CMake package LAMMPS, with Open MPI).
if(VACUUMATICS_LAMMPS)
  target_sources(vacuumatics_dem PRIVATE lammps/lammps_engine.cpp)
  target_compile_definitions(vacuumatics_dem PUBLIC VACUUMATICS_HAVE_LAMMPS)
  # The 3D pair loop's eight-wide path: this file alone is built for AVX-512F and VL (called only where the
# processor has it), outside the unity build so that no other file shares its instruction set.
set_source_files_properties(models/contact_model_3d_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512vl"
                            SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(vacuumatics_dem PUBLIC LAMMPS::lammps MPI::MPI_CXX)
endif()
