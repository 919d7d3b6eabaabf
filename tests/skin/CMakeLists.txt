vacuumatics_test(test_skin
  SOURCES skin_test.cpp skin_carried_test.cpp skin_gap_turns_test.cpp
  LIBS vacuumatics_skin vacuumatics_io
  LABELS skin)
