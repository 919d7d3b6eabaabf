vacuumatics_test(test_verify
  SOURCES printed_value_test.cpp fits_test.cpp tiers_test.cpp
  LIBS vacuumatics_verify
  LABELS verify)
