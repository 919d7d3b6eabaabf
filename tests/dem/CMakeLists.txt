vacuumatics_test(test_dem_physics
  SOURCES dem_physics_test.cpp
  LIBS vacuumatics_dem GSL::gsl
  LABELS dem)
vacuumatics_test(test_dem_engine
  SOURCES contact_list_test.cpp restart_test.cpp scene_reader_test.cpp friction_test.cpp
  LIBS vacuumatics_dem
  LABELS dem)
