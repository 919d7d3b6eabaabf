"""examples/sweep_skin_radius.py runs and recovers the skin radius its forces were made with."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.environ["VACUUMATICS_EXAMPLES"], "sweep_skin_radius.py")


class Example(unittest.TestCase):
    def test_the_sweep_and_the_fit(self):
        with tempfile.TemporaryDirectory() as d:
            p = subprocess.run([sys.executable, SCRIPT, "--plot", os.path.join(d, "F_n.png")], capture_output=True,
                               text=True, check=False, cwd=d)
        self.assertEqual(p.returncode, 0, p.stderr)
        print("\n" + p.stdout)
        self.assertIn("R_s = 50 mm -> F_n = 11.547 N/mm", p.stdout)  # 20/sqrt(3), Table 1's discrepancy
        fitted = float(re.search(r"fit: R_s = (\S+) mm", p.stdout).group(1))
        # The forces were made at 75 mm; the search stops at 1e-10 in log R_s, so 1e-8 relative is ample
        # and still far below any change a wrong fit would make.
        self.assertLess(abs(fitted / 75.0 - 1), 1e-8)


if __name__ == "__main__":
    unittest.main()
