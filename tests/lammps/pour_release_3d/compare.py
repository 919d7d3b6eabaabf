# Phase 2 compared: positions, velocities, rim speeds and momentum, LAMMPS against the native engine.
import csv, glob, sys
steps = sys.argv[1]
lam = {int(l.split()[0]) - 1: [float(x) for x in l.split()[1:]] for l in open('lammps_%s.txt' % steps).read().splitlines()[9:]}
f = sorted(glob.glob('out_%s/particles_*.csv' % steps))[-1]
ours = {int(r['i']): r for r in csv.DictReader(open(f))}
mass = {}
for l in open('pile.txt').read().splitlines()[9:]:
    v = l.split(); mass[int(v[0]) - 1] = float(v[11])
rows = sorted(mass)
dx = dv = dw = 0; vmax = 0; P = [[0, 0, 0], [0, 0, 0]]
for i in rows:
    L = lam[i]; r = ours[i]
    p = [float(r[k]) for k in ('x_mm', 'y_mm', 'z_mm')]; v = [float(r[k]) for k in ('vx_mm_s', 'vy_mm_s', 'vz_mm_s')]
    w = [float(r[k]) for k in ('wx_rad_s', 'wy_rad_s', 'wz_rad_s')]
    dx = max(dx, max(abs(a - b) for a, b in zip(p, L[0:3])))
    dv = max(dv, max(abs(a - b) for a, b in zip(v, L[3:6])))
    dw = max(dw, 0.5 * max(abs(a - b) for a, b in zip(w, L[6:9])))
    vmax = max(vmax, max(abs(x) for x in L[3:6]))
    for k in range(3): P[0][k] += mass[i] * L[3 + k]; P[1][k] += mass[i] * v[k]
print("step %s: positions %.3g (of the 20-unit box), velocities %.3g, rim speeds %.3g of the largest speed %.3g; "
      "momentum LAMMPS (%.15g, %.15g, %.15g) native (%.15g, %.15g, %.15g)" % (steps, dx / 20, dv / vmax, dw / vmax, vmax, *P[0], *P[1]))
