#!/usr/bin/env bash
# An outside problem on both engines: the pile of LAMMPS' own examples/pour/in.pour.2d (Debian's
# lammps-examples), after its 25000 steps, released (walls removed) under its gravity; LAMMPS with our
# Hertz law mapped onto pair granular against the native engine, from the same state, law and step.
# Usage: tests/lammps/pour_release/run.sh BUILD_DIR (needs lmp and lammps-examples: apt-get install lammps lammps-examples)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build/release}" && pwd)
work=$(mktemp -d)
cd "$work"
# Phase 1: the example as LAMMPS ships it, with the state written at its end.
sed -e 's/^run\t\t25000/run\t\t25000\nwrite_dump all custom pile.txt id x y vx vy omegaz radius mass modify format float %.17g/' \
  /usr/share/lammps/examples/pour/in.pour.2d > in.pour.2d
lmp -in in.pour.2d -log none -screen none
"$build/tests/pour_release_native" 0 > /dev/null 2> mapping.txt
for n in 1 100 500 2000; do
  python3 "$here/make_phase2.py" "$n"
  lmp -in "phase2_$n.in" -log none -screen none
  "$build/tests/pour_release_native" "$n" > "native_$n.txt"
done
python3 "$here/compare.py"
echo "work files in $work"
