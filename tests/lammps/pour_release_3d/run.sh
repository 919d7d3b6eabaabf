#!/usr/bin/env bash
# The 3D counterpart of tests/lammps/pour_release/run.sh: a problem no one here wrote, LAMMPS' own
# examples/pour/in.pour (Debian's lammps-examples: spheres of diameter 1 poured under gravity into a
# periodic box with a floor, gran/hooke/history), its pile after the first 25000 steps released (no
# walls, no periodic images) under its gravity for 1, 500 and 2000 steps of 0.001 on both engines from the
# same state: LAMMPS with our Hertz-Mindlin law written as pair granular (k_n = 4/3 E*, k_t = 1.5 x 0.79
# k_n, mu 0.5, no dashpot), and `vacuumatics simulate` on the same spheres as a 3D scene.
# Usage: tests/lammps/pour_release_3d/run.sh BUILD_DIR (needs lmp, lammps-examples and /usr/bin/python3 with numpy)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build/release}" && pwd)
work=$(mktemp -d)
cd "$work"
sed -e 's/^run\t\t25000/run\t\t25000\nwrite_dump all custom pile.txt id x y z vx vy vz omegax omegay omegaz radius mass modify format float %.17g\nquit/' \
  /usr/share/lammps/examples/pour/in.pour > in.pour
lmp -in in.pour -log none -screen none
for n in 1 500 2000; do
  /usr/bin/python3 "$here/phase2.py" "$n"
  lmp -in "phase2_$n.in" -log none -screen none
  "$build/cli/vacuumatics" simulate "native_$n.toml" --out "out_$n" --quiet > /dev/null 2>&1
  python3 "$here/compare.py" "$n"
done
/usr/bin/python3 "$here/forces.py" "$build/python" 1 500 2000
echo "work files in $work"
