vacuumatics_test(test_io
  SOURCES toml_reader_test.cpp json_writer_test.cpp atomic_file_test.cpp csv_reader_test.cpp svg_plot_test.cpp
  LIBS vacuumatics_io nlohmann_json::nlohmann_json
  LABELS io)
