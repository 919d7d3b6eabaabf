cmake_minimum_required(VERSION 3.25)
project(vacuumatics VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(VACUUMATICS_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(VACUUMATICS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VACUUMATICS_BENCH "Build the Google Benchmark programs in bench/" ON)
option(VACUUMATICS_TESTS "Build the GoogleTest suites in tests/" ON)
option(VACUUMATICS_PYTHON "Build the Python module in python/ (pybind11-dev, python3-dev, python3-numpy)" ON)
option(VACUUMATICS_LAMMPS "Build the LAMMPS engine, when Debian's liblammps-dev is installed" ON)
option(VACUUMATICS_FUZZ "Build the libFuzzer programs in tests/fuzz (clang only; `make fuzz`)" OFF)

# Unity builds: each target's sources compiled in batches of 8 as one translation unit, so that the heavy
# headers (GoogleTest, CLI11, pybind11, Eigen, nlohmann_json, toml++) are parsed once a batch: half the
# compile time of a build (656 s of compiler time file by file, 327 s in batches, release, 2 cores). Each
# source still compiles alone (-DCMAKE_UNITY_BUILD=OFF): names at namespace scope are unique per target.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# ccache, where it is installed, for rebuilds of a tree already built once (a fresh clone on a machine
# without it builds the same, only without the cache).
find_program(VACUUMATICS_CCACHE ccache)
if(VACUUMATICS_CCACHE AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VACUUMATICS_CCACHE})
endif()

# Shared compile settings for every target of the project.
add_library(vacuumatics_options INTERFACE)
target_compile_options(vacuumatics_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # The compensated sums in analytic/ rely on every operation being rounded on its own.
  -ffp-contract=off
  # Nothing reads errno after a maths call; with it set, every sqrt carries a branch to glibc for a
  # negative argument (the results are the same either way: sqrt is correctly rounded in hardware).
  -fno-math-errno)
if(VACUUMATICS_WERROR)
  target_compile_options(vacuumatics_options INTERFACE -Werror)
endif()
if(VACUUMATICS_FUZZ)
  # Every library is instrumented for coverage, so the fuzzer sees inside it; the fuzz targets add
  # libFuzzer's main.
  target_compile_options(vacuumatics_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(vacuumatics_options INTERFACE -fsanitize=address,undefined)
endif()
if(VACUUMATICS_SANITIZE)
  target_compile_options(vacuumatics_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(vacuumatics_options INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # One ASan runtime for every program and the Python module: clang's shared one (the module needs it
    # preloaded into python, and the programs the tests start inherit that preload), found by rpath.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so OUTPUT_VARIABLE clang_asan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(clang_runtime_dir "${clang_asan}" DIRECTORY)
    target_link_options(vacuumatics_options INTERFACE -shared-libasan "-Wl,-rpath,${clang_runtime_dir}")
  endif()
endif()
target_include_directories(vacuumatics_options INTERFACE ${PROJECT_SOURCE_DIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
# The second engine (dem/lammps/): built when LAMMPS' CMake package is there; otherwise asking for it is
# an InputError that names the package, and its tests are skipped with that reason.
if(VACUUMATICS_LAMMPS)
  find_package(LAMMPS CONFIG QUIET)
  find_package(MPI COMPONENTS CXX QUIET)
  if(LAMMPS_FOUND AND MPI_FOUND)
    message(STATUS "LAMMPS engine: built (LAMMPS::lammps, ${MPI_CXX_LIBRARY_VERSION_STRING})")
  else()
    message(STATUS "LAMMPS engine: not built (Debian's liblammps-dev not found)")
    set(VACUUMATICS_LAMMPS OFF)
  endif()
endif()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(analytic)
add_subdirectory(skin)
add_subdirectory(dem)
add_subdirectory(output)
add_subdirectory(protocols)
add_subdirectory(verify)
add_subdirectory(cli)

if(VACUUMATICS_PYTHON)
  # Debian's python3, which python3-numpy and pybind11-dev are built for, before any other on the PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.6 CONFIG)
  if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "The Python module needs python3-dev, python3-numpy and pybind11-dev (scripts/install-deps.sh "
                        "installs them), or configure with -DVACUUMATICS_PYTHON=OFF to build without it")
  endif()
  add_subdirectory(python)
endif()

if(VACUUMATICS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(VACUUMATICS_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
