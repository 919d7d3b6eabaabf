vacuumatics_test(test_beam_bending
  SOURCES beam_bending_test.cpp
  LIBS vacuumatics_protocols
  LABELS protocols)
