# Phase 2 of LAMMPS' examples/pour/in.pour (3D): its pile after the first 25000 steps (pile.txt), released
# (no walls, no periodic images) under its gravity (1, -z), on LAMMPS with our Hertz-Mindlin law written as
# pair granular, and the same state and law as a vacuumatics scene.
import sys, math
steps = int(sys.argv[1])
rows = [l.split() for l in open('pile.txt').read().splitlines()[9:]]
rows.sort(key=lambda r: int(r[0]))
E, nu, ratio = 6000.0, 0.0, 0.79          # E* = 3000: k_n = 4/3 E* = 4000; k_t = 1.5 ratio k_n
kn = 4.0 / 3.0 * E / (2 * (1 - nu * nu)); kt = 1.5 * ratio * kn
out = ["units lj", "dimension 3", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton off",
       "comm_modify vel yes", "region reg block -40 40 -40 40 -40 40 units box", "create_box 1 reg"]
for r in rows:
    out.append("create_atoms 1 single %s %s %s units box" % (r[1], r[2], r[3]))
for k, r in enumerate(rows, 1):
    out.append("set atom %d diameter %.17g" % (k, 2 * float(r[10])))
    out.append("set atom %d density 1.0" % k)
    out.append("set atom %d vx %s vy %s vz %s" % (k, r[4], r[5], r[6]))
    out.append("set atom %d omega %s %s %s" % (k, r[7], r[8], r[9]))
out += ["pair_style granular",
        "pair_coeff * * hertz %r 0 tangential mindlin %r 0.0 0.5 damping viscoelastic limit_damping" % (kn, kt),
        "neighbor 0.1 bin", "neigh_modify delay 0", "timestep 0.001",
        "fix 1 all nve/sphere", "fix 2 all gravity 1.0 vector 0 0 -1", "thermo 0", "run %d" % steps,
        "write_dump all custom lammps_%d.txt id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz modify format float %%.17g" % steps]
open('phase2_%d.in' % steps, 'w').write("\n".join(out) + "\n")
sph = ",\n  ".join("[%s, %s, %s, %s]" % (r[1], r[2], r[3], r[10]) for r in rows)
vel = ",\n  ".join("[%s, %s, %s]" % (r[4], r[5], r[6]) for r in rows)
spin = ",\n  ".join("[%s, %s, %s]" % (r[7], r[8], r[9]) for r in rows)
open('native_%d.toml' % steps, 'w').write(f"""[scene]
name = "pour_release_3d"
dimension = 3
[particles]
source = "inline"
max_initial_overlap = 0.3
spheres = [{sph}]
velocities_mm_s = [{vel}]
angular_velocities_rad_s = [{spin}]
[material]
density_kg_m3 = 1e12
young_modulus_MPa = {E}
poisson_ratio = {nu}
restitution = 1.0
friction = 0.5
tangential_stiffness_ratio = {ratio}
[[models]]
type = "contact"
[[models]]
type = "gravity"
acceleration_mm_s2 = [0.0, 0.0, -1.0]
[run]
relaxation = "none"
max_steps = {steps}
time_step_s = 0.001
threads = 1
[output]
vtk = false
svg = false
""")
