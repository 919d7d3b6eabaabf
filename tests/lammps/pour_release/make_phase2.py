# Phase 2's LAMMPS input: the pile of phase 1 (pile.txt) as atoms, and the law pour_release_native maps
# (its first line on stderr, kept in mapping.txt by run.sh).
import sys
steps = int(sys.argv[1])
pair_coeff = open('mapping.txt').readline().strip()
rows = [l.split() for l in open('pile.txt').read().splitlines()[9:]]
rows.sort(key=lambda r: int(r[0]))
out = ["# Phase 2 of examples/pour/in.pour.2d: its pile after 25000 steps, released (no walls) under its gravity,",
       "# with our Hertz law mapped onto pair granular (printed by native.cpp from dem/lammps/lammps_mapping).",
       "dimension 2", "atom_style sphere", "atom_modify map array", "boundary f f p", "newton off", "comm_modify vel yes",
       "region reg block -20 120 -30 60 -0.5 0.5 units box", "create_box 1 reg"]
for r in rows:
    out.append("create_atoms 1 single %s %s 0 units box" % (r[1], r[2]))
for k, r in enumerate(rows, 1):
    out.append("set atom %d diameter %.17g" % (k, 2 * float(r[6])))
    out.append("set atom %d mass %s" % (k, r[7]))
    out.append("set atom %d vx %s vy %s" % (k, r[3], r[4]))
    out.append("set atom %d omega 0 0 %s" % (k, r[5]))
out += ["pair_style granular",
        pair_coeff,
        "neighbor 0.2 bin", "neigh_modify delay 0", "timestep 0.001",
        "fix 1 all nve/sphere disc", "fix 2 all gravity 1.0 vector 0 -1 0", "fix 3 all enforce2d",
        "compute pr all pair/local force", "thermo 0", "run %d" % steps,
        "write_dump all custom lammps_%d.txt id x y vx vy omegaz fx fy tqz modify format float %%.17g" % steps]
open('phase2_%d.in' % steps, 'w').write("\n".join(out) + "\n")
