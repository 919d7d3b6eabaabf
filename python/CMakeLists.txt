# The Python module `vacuumatics` (pybind11 against Debian's python3 and python3-numpy). `make python`
# builds it into build/release/python; `cmake --install build/release --prefix P` puts it into
# P/${VACUUMATICS_PYTHON_INSTALL_DIR}, which Debian's python3 searches when P is /usr/local.
pybind11_add_module(vacuumatics_python MODULE NO_EXTRAS
  module.cpp
  array_helpers.cpp
  calc_bindings.cpp
  skin_bindings.cpp
  packing_bindings.cpp
  scene_dict.cpp
  simulate_bindings.cpp
  verify_bindings.cpp)
set_target_properties(vacuumatics_python PROPERTIES OUTPUT_NAME vacuumatics)
target_link_libraries(vacuumatics_python PRIVATE vacuumatics_options vacuumatics_verify vacuumatics_protocols
                      vacuumatics_output vacuumatics_dem vacuumatics_skin tomlplusplus::tomlplusplus)
target_compile_definitions(vacuumatics_python PRIVATE VACUUMATICS_VERSION="${PROJECT_VERSION}")

set(VACUUMATICS_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the Python module, under the prefix")
install(TARGETS vacuumatics_python LIBRARY DESTINATION ${VACUUMATICS_PYTHON_INSTALL_DIR})
