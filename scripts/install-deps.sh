#!/usr/bin/env bash
# Installs the Debian packages the build needs, only those that are missing.
# Run as root (CI and the project machines are root); elsewhere it uses sudo.
#   --fuzz   also clang 14 and libFuzzer, for `make fuzz`
set -euo pipefail
packages=(cmake make g++ libeigen3-dev libgsl-dev libnlopt-cxx-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
          libboost-dev   # Boost.Multiprecision for the 50-digit reference tests
          libpng-dev     # the PNG of a contact network too large to draw as vectors
          python3-dev python3-numpy pybind11-dev  # the Python module
          liblammps-dev openmpi-bin lammps       # the LAMMPS engine (MPI: Open MPI); lmp for tests/lammps/
          clang-14 libclang-rt-14-dev libomp-14-dev  # the sanitizer build (clang: 40 % less compile time than GCC)
          clang-format-14)  # the style check (.clang-format, ctest format.clang_format)
for a in "$@"; do
  case "$a" in
    --fuzz) packages+=(libfuzzer-14-dev) ;;
    *) echo "install-deps.sh: unknown option $a" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
