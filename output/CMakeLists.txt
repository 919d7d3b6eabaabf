add_library(vacuumatics_output diagnosis.cpp network_figure.cpp network_raster.cpp output_directory.cpp run_output.cpp network_svg.cpp
            figure_columns.cpp run_output_3d.cpp network_projection.cpp)
# libpng encodes the raster of networks too large for vectors (output/network_raster.hpp).
find_package(PNG REQUIRED)
target_link_libraries(vacuumatics_output PUBLIC vacuumatics_dem vacuumatics_io PRIVATE PNG::PNG)
