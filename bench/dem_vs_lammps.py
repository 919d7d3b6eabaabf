#!/usr/bin/python3
"""The native DEM against LAMMPS on the same dense packing, side by side in one run (issue 16's workload).

A hexagonal lattice of spacing 1.99 mm with diameters uniform in [1.95, 2.05] mm (about 4.9 contacts a
disk), Hertz with tangential history, friction 0.5, no pressure, no dashpot, the same time step and
2000 steps. LAMMPS runs Debian's `lmp` with `pair_style gran/hertz/history`, units lj read as mm, s, N/mm;
ours runs `vacuumatics simulate` on the same disks (a CSV) with depth_mm = 2 so that one k_n holds for both
(docs/lammps.md: k_n = (4/3) E* / depth; k_t = 1.5 x 0.79 k_n). Wall times are each engine's own run loop:
LAMMPS' "Loop time", our summary.json's wall_seconds.

With --threads 2, ours runs on 2 OpenMP threads and LAMMPS on 2 MPI ranks (mpirun), each engine's own
way of using two cores. Debian's /usr/bin/python3 has numpy (python3-numpy); a Python without it will not do.

With --dimension 3 the workload is its 3D counterpart (issue 33): spheres on a face-centred cubic
lattice of nearest-neighbour distance 1.99 mm, diameters uniform in [1.95, 2.05] mm (jammed: about 9
contacts a sphere), the same law (k_n = (4/3) E*, no depth), friction 0.5, dt 1e-7 s; LAMMPS with
gran/hertz/history in `dimension 3`, ours with [scene] dimension = 3.

usage: bench/dem_vs_lammps.py [--disks 100000] [--steps 2000] [--threads 1] [--dimension 2]
"""
import argparse
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.path.join(HERE, "..", "build", "release", "cli", "vacuumatics")


def packing(n, seed=2026):
    columns = int(math.ceil(math.sqrt(n * 2 / math.sqrt(3))))
    rows = int(math.ceil(n / columns))
    k = np.arange(rows * columns)[:n]
    row, col = k // columns, k % columns
    x = 1.99 * (col + 0.5 * (row % 2))
    y = 1.99 * math.sqrt(3) / 2 * row
    d = np.random.default_rng(seed).uniform(1.95, 2.05, n)
    return x, y, d / 2


def fcc_packing(n, seed=2026):
    """n spheres of the FCC lattice (cubic cells of side 1.99 sqrt 2, four sites a cell), in a near cube."""
    a = 1.99 * math.sqrt(2)
    cells = int(math.ceil((n / 4) ** (1 / 3)))
    base = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    idx = np.stack(np.meshgrid(np.arange(cells), np.arange(cells), np.arange(cells), indexing="ij"), -1).reshape(-1, 3)
    sites = (idx[:, None, :] + base[None, :, :]).reshape(-1, 3)[:n] * a
    d = np.random.default_rng(seed).uniform(1.95, 2.05, n)
    return sites[:, 0], sites[:, 1], sites[:, 2], d / 2


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--disks", type=int, default=100000)
    a.add_argument("--steps", type=int, default=2000)
    a.add_argument("--threads", type=int, default=1)
    a.add_argument("--dimension", type=int, choices=[2, 3], default=2)
    a.add_argument("--repeats", type=int, default=1,
                   help="runs of each engine, alternating; the median and the least of their times are printed")
    o = a.parse_args()
    three_d = o.dimension == 3
    if three_d:
        x, y, z, r = fcc_packing(o.disks)
    else:
        x, y, r = packing(o.disks)
        z = np.zeros_like(x)
    E, nu, depth, density = 3000.0, 0.35, 2.0, 1000e-12  # MPa, -, mm, t/mm^3
    kn = 4.0 / 3.0 * E / (2 * (1 - nu * nu)) / (1.0 if three_d else depth)
    kt = 1.5 * 0.79 * kn
    # Both take this step, 1/50 of the stability limit of the stiffest contact (omega dt < 2 at about 5 us):
    # small enough that in 2000 steps (0.2 ms) the free edges' expansion, at the packing's sound speed of
    # about 360 m/s, reaches only 72 mm into the 630 mm packing, so it stays dense for the whole run.
    dt = 1e-7
    with tempfile.TemporaryDirectory() as tmp:
        if three_d:
            np.savetxt(os.path.join(tmp, "disks.csv"), np.column_stack([x, y, z, r]), delimiter=",", header="x,y,z,r",
                       comments="", fmt="%.17g")
        else:
            np.savetxt(os.path.join(tmp, "disks.csv"), np.column_stack([x, y, r]), delimiter=",", header="x,y,r",
                       comments="", fmt="%.17g")
        scene = os.path.join(tmp, "scene.toml")
        with open(scene, "w") as f:
            f.write(f"""[scene]
name = "dem_vs_lammps"
dimension = {o.dimension}
[particles]
source = "csv"
file = "disks.csv"
max_initial_overlap = 0.07
[material]
density_kg_m3 = 1000.0
young_modulus_MPa = {E}
poisson_ratio = {nu}
{"" if three_d else f"depth_mm = {depth}"}
restitution = 1.0
friction = 0.5
[[models]]
type = "contact"
law = "hertz"
[run]
relaxation = "none"
max_steps = {o.steps}
time_step_s = {dt}
threads = {o.threads}
[output]
csv = false
vtk = false
svg = false
""")
        with open(os.path.join(tmp, "atoms.data"), "w") as f:
            f.write(f"dem_vs_lammps\n\n{o.disks} atoms\n1 atom types\n\n")
            zlo, zhi = (z.min() - 5, z.max() + 5) if three_d else (-0.5, 0.5)
            f.write(f"{x.min() - 5} {x.max() + 5} xlo xhi\n{y.min() - 5} {y.max() + 5} ylo yhi\n{zlo} {zhi} zlo zhi\n\nAtoms # sphere\n\n")
            for i in range(o.disks):
                f.write(f"{i + 1} 1 {2 * r[i]!r} 1.0 {x[i]!r} {y[i]!r} {z[i]!r}\n")
        with open(os.path.join(tmp, "in.lammps"), "w") as f:
            mass = f"set type 1 density {density}" if three_d else f"set type 1 density/disc {density}"
            f.write(f"""units lj
dimension {o.dimension}
atom_style sphere
boundary m m {"m" if three_d else "p"}
comm_modify vel yes
read_data atoms.data
# read_data gave unit-density masses: the density, per sphere (4/3 pi r^3) or per disk (pi r^2)
{mass}
pair_style gran/hertz/history {kn!r} {kt!r} 0.0 0.0 0.5 0
pair_coeff * *
neighbor {0.2 * r.min()!r} bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve/sphere {"" if three_d else "disc"}
{"" if three_d else "fix 2 all enforce2d"}
timestep {dt}
thermo 0
run {o.steps}
""")
        env = dict(os.environ, OMP_NUM_THREADS="1")
        command = ["lmp", "-in", "in.lammps", "-log", "none", "-nocite"]
        if o.threads > 1:
            command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(o.threads)] + command
        loops, walls = [], []
        for _ in range(max(1, o.repeats)):  # alternating, so that the machine's drift meets both alike
            lmp = subprocess.run(command, cwd=tmp, capture_output=True, text=True, env=env)
            if lmp.returncode != 0:
                sys.exit("lmp failed:\n" + lmp.stdout[-2000:] + lmp.stderr[-2000:])
            loops.append(float(re.search(r"Loop time of ([0-9.eE+-]+)", lmp.stdout).group(1)))
            ours = subprocess.run([CLI, "simulate", scene, "--out", os.path.join(tmp, "out"), "--quiet"], capture_output=True, text=True)
            if ours.returncode != 0:
                sys.exit("vacuumatics failed:\n" + ours.stderr)
            with open(os.path.join(tmp, "out", "summary.json")) as f:
                summary = json.load(f)
            walls.append(summary["wall_seconds"])
            contacts = len(summary["contacts"])
    per = lambda s: s / o.steps / o.disks * 1e9
    loop, wall = statistics.median(loops), statistics.median(walls)
    what = "spheres" if three_d else "disks"
    print(f"{o.disks} {what}, {contacts} contacts ({2 * contacts / o.disks:.2f} a particle), {o.steps} steps, dt {dt} s")
    goal = "0.3" if three_d else "0.25"
    if len(walls) == 1:
        print(f"LAMMPS gran/hertz/history, {o.threads} rank(s): {loop:8.3f} s  {per(loop):7.1f} ns/particle-step")
        print(f"vacuumatics native, {o.threads} thread(s):      {wall:8.3f} s  {per(wall):7.1f} ns/particle-step")
        print(f"ratio ours / LAMMPS: {wall / loop:.3f}  (goal: <= {goal})")
        return
    print(f"LAMMPS gran/hertz/history, {o.threads} rank(s), median of {len(loops)}: {loop:8.3f} s  {per(loop):7.1f} "
          f"ns/particle-step (least {per(min(loops)):.1f})")
    print(f"vacuumatics native, {o.threads} thread(s), median of {len(walls)}:      {wall:8.3f} s  {per(wall):7.1f} "
          f"ns/particle-step (least {per(min(walls)):.1f})")
    print(f"ratio ours / LAMMPS: {wall / loop:.3f} of the medians, {min(walls) / min(loops):.3f} of the least  (goal: <= {goal})")


if __name__ == "__main__":
    main()
