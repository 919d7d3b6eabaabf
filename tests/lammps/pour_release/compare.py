# Phase 2 compared: LAMMPS (lammps_N.txt) against the native engine (native_N.txt) after N steps.
import sys
rows = {int(r[0]): [float(x) for x in r[1:]] for r in (l.split() for l in open('pile.txt').read().splitlines()[9:])}
mass = {i: v[6] for i, v in rows.items()}
rad = {i: v[5] for i, v in rows.items()}
for n in (1, 100, 500, 2000):
    L = {int(r[0]): [float(x) for x in r[1:]] for r in (l.split() for l in open('lammps_%d.txt' % n).read().splitlines()[9:])}
    N = {int(r[0]): [float(x) for x in r[1:]] for r in (l.split() for l in open('native_%d.txt' % n).read().splitlines())}
    assert L.keys() == N.keys()
    vmax = max(abs(v[k]) for v in L.values() for k in (2, 3))
    fmax = max((v[5]**2 + v[6]**2) ** 0.5 for v in L.values())
    dx = max(abs(L[i][k] - N[i][k]) for i in L for k in (0, 1))
    dv = max(abs(L[i][k] - N[i][k]) for i in L for k in (2, 3)) / vmax
    dw = max(abs(L[i][4] - N[i][4]) * rad[i] for i in L) / vmax
    df = max(((L[i][5] - N[i][5])**2 + (L[i][6] - N[i][6])**2) ** 0.5 for i in L) / fmax
    dt = max(abs(L[i][7] - N[i][7]) / rad[i] for i in L) / fmax
    P = lambda S: (sum(mass[i] * S[i][2] for i in S), sum(mass[i] * S[i][3] for i in S))
    Lz = lambda S: sum(mass[i] * (S[i][0] * S[i][3] - S[i][1] * S[i][2]) + 0.5 * mass[i] * rad[i]**2 * S[i][4] for i in S)
    pl, pn = P(L), P(N)
    print("step %4d: positions %.2e (box units), velocities %.2e, rim speeds %.2e of the largest speed %.3g; "
          "net forces %.2e, torques/r %.2e of the largest force %.3g; momentum LAMMPS (%.15g, %.15g) native (%.15g, %.15g); "
          "angular momentum %.15g against %.15g" % (n, dx, dv, dw, vmax, df, dt, fmax, pl[0], pl[1], pn[0], pn[1], Lz(L), Lz(N)))
