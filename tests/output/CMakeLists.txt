vacuumatics_test(test_output
  SOURCES network_figure_test.cpp
  LIBS vacuumatics_output
  LABELS output)
