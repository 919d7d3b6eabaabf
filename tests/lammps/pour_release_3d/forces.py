# The forces and torques of phase 2 on both engines (the native ones through the Python module).
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np, vacuumatics as vac
for steps in sys.argv[2:]:
    got = vac.simulate('native_%s.toml' % steps)
    lam = np.array([[float(x) for x in l.split()] for l in open('lammps_%s.txt' % steps).read().splitlines()[9:]])
    lam = lam[np.argsort(lam[:, 0])]
    f, t = lam[:, 10:13], lam[:, 13:16]
    print("step %s: net forces %.3g of the largest %.3g; torques/r %.3g of the largest force" % (
        steps, np.abs(got["force"] - f).max() / np.abs(f).max(), np.abs(f).max(),
        (np.abs(got["torque"] - t).max() / 0.5) / np.abs(f).max()))
