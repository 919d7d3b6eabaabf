#!/usr/bin/env bash
# The native engine on 1 and 2 threads and LAMMPS on 1 and 2 ranks, on the same 1e5-disk packing, in
# one run (bench/engines_side_by_side.cpp). Arguments, optional: ROWS COLUMNS STEPS SKIN_INTERVAL.
set -euo pipefail
bin="$(dirname "$0")/../build/release/bench/engines_side_by_side"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI and the project machines run as root
"$bin" native 1 "$@"
"$bin" native 2 "$@"
"$bin" lammps 1 "$@"
mpirun --oversubscribe -np 2 "$bin" lammps 1 "$@"
