vacuumatics_test(test_edge_particle
  SOURCES edge_particle_test.cpp edge_particle_precision_test.cpp fast_atan_test.cpp fast_sin_test.cpp
  LIBS vacuumatics_analytic
  LABELS analytic)
vacuumatics_test(test_truss_solve
  SOURCES truss_solve_test.cpp
  LIBS vacuumatics_skin
  LABELS analytic)
vacuumatics_test(test_cell_grid
  SOURCES cell_grid_test.cpp
  LIBS vacuumatics_core
  LABELS analytic)
vacuumatics_test(test_sphere_packings
  SOURCES sphere_packings_test.cpp
  LIBS vacuumatics_analytic
  LABELS analytic)
