vacuumatics_test(test_dem_physics
  SOURCES dem_physics_test.cpp
  LIBS vacuumatics_dem GSL::gsl
  LABELS dem)
