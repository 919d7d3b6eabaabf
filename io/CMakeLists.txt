add_library(vacuumatics_io atomic_file.cpp csv_reader.cpp disk_csv.cpp sphere_csv.cpp exit_cleanup.cpp progress.cpp text_wrap.cpp svg_plot.cpp toml_reader.cpp)
target_link_libraries(vacuumatics_io PUBLIC vacuumatics_core tomlplusplus::tomlplusplus)
