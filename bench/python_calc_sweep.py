#!/usr/bin/env python3
"""The Python module's sweep cost: vacuumatics.calc.regular over 1e5 skin radii, against the 50 ms goal
of issue 17, with the scalar evaluations and the fresh output memory separated out.

  PYTHONPATH=build/release/python python3 bench/python_calc_sweep.py     (make bench runs it)
"""
import statistics
import time

import numpy as np

import vacuumatics as vac

N = 100_000
REPEATS = 21


def median_ms(f):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e3


R_s = np.logspace(-3, 6, N)
sweep = median_ms(lambda: vac.calc.regular(50.0, 0.1, R_s))
scalar = median_ms(lambda: [vac.calc.regular(50.0, 0.1, float(r)) for r in R_s[:1000]]) * N / 1000
fresh = median_ms(lambda: [np.ones(N) for _ in range(7)])  # the 7 result arrays, first touch only
print(f"calc.regular, {N} skin radii in one call: median {sweep:.2f} ms over {REPEATS} runs "
      f"({sweep * 1e6 / N:.0f} ns per element; goal 50 ms: {'met' if sweep < 50 else 'NOT met'})")
print(f"  of which filling 7 fresh arrays of {N} doubles costs {fresh:.2f} ms on this machine")
print(f"  the same through a Python loop of scalar calls: {scalar:.0f} ms (extrapolated from 1000)")
