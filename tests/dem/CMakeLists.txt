vacuumatics_test(test_dem_physics
  SOURCES dem_physics_test.cpp
  LIBS vacuumatics_dem GSL::gsl
  LABELS dem)
vacuumatics_test(test_beam_bending
  SOURCES beam_bending_test.cpp
  LIBS vacuumatics_dem
  LABELS dem)
