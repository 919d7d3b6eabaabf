#!/usr/bin/env python3
"""Sweep the skin radius, fit it to a set of contact forces, and plot F_n against R_s.

  PYTHONPATH=build/release/python python3 examples/sweep_skin_radius.py [--plot F_n.png]

1. The paper's triangle (R_p = 50 mm, P_v = 0.1 MPa): F_n over R_s = 1 mm .. 10 m in one NumPy call.
2. "Measured" contact forces: the truss forces of the 19-disk hexagon under a skin of R_s = 75 mm.
   The skin radius is then fitted to them by least squares over log R_s: with SciPy's bounded scalar
   minimiser when SciPy is installed, else with a golden-section search written here.
3. With Matplotlib, F_n against R_s, the Table 1 radii marked, written to --plot.
Units: mm, MPa, N/mm.
"""
import argparse
import math

import numpy as np

import vacuumatics as vac

R_P, P_V = 50.0, 0.1


def sweep():
    R_s = np.logspace(0, 4, 2001)
    F_n = vac.calc.regular(R_P, P_V, R_s)["F_n"]
    for r in (5.0, 50.0, 250.0):  # Table 1
        print(f"triangle: R_s = {r:g} mm -> F_n = {vac.calc.regular(R_P, P_V, r)['F_n']:.6g} N/mm")
    return R_s, F_n


def hexagon_forces(R_s):
    p = vac.packing("hexagon", rings=2, R_p=R_P)
    return vac.truss(p["x"], p["y"], p["r"], P_V, R_s)["F_n"]


def misfit(log_R_s, measured):
    return float(np.sum((hexagon_forces(math.exp(log_R_s)) - measured) ** 2))


def golden_section(f, a, b, tolerance=1e-10):
    """The minimum of a unimodal f on [a, b], to `tolerance` in the argument."""
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tolerance:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def fit(measured):
    bounds = (math.log(1.0), math.log(1e4))
    try:
        from scipy.optimize import minimize_scalar
    except ImportError:
        return math.exp(golden_section(lambda t: misfit(t, measured), *bounds)), "golden section (SciPy not installed)"
    r = minimize_scalar(lambda t: misfit(t, measured), bounds=bounds, method="bounded", options={"xatol": 1e-10})
    return math.exp(r.x), "scipy.optimize.minimize_scalar"


def plot(R_s, F_n, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot: Matplotlib is not installed; skipped")
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(R_s, F_n, label="triangle, closed form")
    table = [5.0, 50.0, 250.0]
    ax.semilogx(table, [vac.calc.regular(R_P, P_V, r)["F_n"] for r in table], "o", label="Table 1 radii")
    ax.set_xlabel("skin radius R_s [mm]")
    ax.set_ylabel("contact force F_n [N/mm]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    print(f"plot: {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", default="F_n_against_R_s.png", help="where to write the figure (Matplotlib)")
    args = parser.parse_args()
    R_s, F_n = sweep()
    measured = hexagon_forces(75.0)
    fitted, how = fit(measured)
    print(f"fit: R_s = {fitted:.12g} mm from {len(measured)} hexagon contact forces by {how} (true 75 mm)")
    plot(R_s, F_n, args.plot)


if __name__ == "__main__":
    main()
