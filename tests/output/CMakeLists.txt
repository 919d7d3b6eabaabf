vacuumatics_test(test_output
  SOURCES network_figure_test.cpp figure_columns_test.cpp
  LIBS vacuumatics_output
  LABELS output)
