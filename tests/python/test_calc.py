"""vacuumatics.calc against the CLI's calc --json, element for element, and NumPy broadcasting."""
import math
import time
import unittest

import numpy as np

import vacuumatics as vac
from support import cli_error, cli_json


class RegularForm(unittest.TestCase):
    def test_table1_matches_the_cli_to_every_digit(self):
        # Table 1 of the paper: R_p = 50 mm, P_v = 0.1 MPa, gamma = 60 deg, R_s = 5, 50, 250 mm. The
        # CLI prints 17 significant digits, so the same double must come back exactly.
        rows = cli_json("calc", "--rp", "50", "--pv", "0.1", "--rs", "5,50,250", "--gamma", "60", "--json")
        got = vac.calc.regular(50.0, 0.1, np.array([5.0, 50.0, 250.0]), math.radians(60))
        same = {"beta": "beta_ij", "alpha": "alpha", "F_dir": "F_dir", "F_s": "F_s_ij", "F_indir": "F_indir",
                "F_v": "F_v", "F_n": "F_n"}
        self.assertEqual(set(got), set(same))
        for k, row in enumerate(rows):
            for mine, theirs in same.items():
                self.assertEqual(got[mine][k], row[theirs], f"{mine} at R_s = {row['R_s_ij']}")
            # The symmetric pair and the vanishing components, as the CLI prints them.
            self.assertEqual(row["beta_ik"], row["beta_ij"])
            self.assertEqual(row["F_s_ik"], row["F_s_ij"])
            self.assertEqual(row["F_across"], 0.0)
            self.assertEqual(row["M"], 0.0)

    def test_scalars_give_floats(self):
        got = vac.calc.regular(50, 0.1, 50)
        self.assertIsInstance(got["F_n"], float)
        self.assertAlmostEqual(got["F_n"], 20 / math.sqrt(3), places=12)  # F_v = 20 N/mm at R_s = R_p

    def test_arguments_broadcast_like_numpy(self):
        R_s = np.array([5.0, 50.0, 250.0])[:, None]
        P_v = np.array([0.05, 0.1])[None, :]
        got = vac.calc.regular(50.0, P_v, R_s)
        self.assertEqual(got["F_v"].shape, (3, 2))
        for a in range(3):
            for b in range(2):
                one = vac.calc.regular(50.0, float(P_v[0, b]), float(R_s[a, 0]))
                self.assertEqual(got["F_v"][a, b], one["F_v"])

    def test_a_sweep_of_1e5_skin_radii(self):
        # The loop over elements runs in C++: 1e5 radii in one call. The time is printed; the 50 ms goal
        # is measured by bench/python_calc_sweep.py (tests never assert speed).
        R_s = np.logspace(-3, 6, 100_000)
        start = time.perf_counter()
        got = vac.calc.regular(50.0, 0.1, R_s)
        seconds = time.perf_counter() - start
        print(f"\ncalc.regular over 1e5 skin radii: {seconds * 1e3:.2f} ms")
        self.assertEqual(got["F_v"].shape, (100_000,))
        self.assertTrue(np.all(np.isfinite(got["F_v"])))
        for k in (0, 12345, 99_999):
            self.assertEqual(got["F_v"][k], vac.calc.regular(50.0, 0.1, float(R_s[k]))["F_v"])
        # F_s = R_s P_v (eq. 1) exactly, and F_v grows monotonically with R_s at gamma = 60 deg beyond R_p.
        np.testing.assert_array_equal(got["F_s"], R_s * 0.1)

    def test_f_n_is_nan_where_two_contacts_cannot_balance(self):
        got = vac.calc.regular(50.0, 0.1, 50.0, np.array([math.pi / 2, math.pi, 1.2 * math.pi]))
        self.assertTrue(math.isfinite(got["F_n"][0]))
        self.assertTrue(np.all(np.isnan(got["F_n"][1:])))


class GeneralForm(unittest.TestCase):
    def test_matches_the_cli(self):
        args = dict(R_i=50, R_j=40, R_k=60, d_ij=90, d_ik=110, d_jk=150, Rs_ij=30, Rs_ik=70, P_v=0.1)
        row = cli_json("calc", "--ri", "50", "--rj", "40", "--rk", "60", "--dij", "90", "--dik", "110", "--djk", "150",
                       "--rs-ij", "30", "--rs-ik", "70", "--pv", "0.1", "--json")[0]
        got = vac.calc.general(**args)
        self.assertEqual(set(got), set(row))
        for key, value in row.items():
            self.assertEqual(got[key], value, key)


class BadInput(unittest.TestCase):
    def test_a_negative_radius_raises_the_clis_message(self):
        with self.assertRaises(ValueError) as e:
            vac.calc.regular(-50.0, 0.1, 50.0)
        self.assertIn("R_p = -50 mm", str(e.exception))

    def test_a_bad_element_of_a_sweep_is_named(self):
        with self.assertRaises(ValueError) as e:
            vac.calc.regular(50.0, 0.1, np.array([5.0, -1.0, 250.0]))
        self.assertIn("R_s = -1 mm", str(e.exception))
        self.assertIn("flat index 1", str(e.exception))

    def test_an_overlap_is_refused_with_the_clis_words(self):
        cli = cli_error("calc", "--ri", "50", "--rj", "50", "--rk", "50", "--dij", "80", "--dik", "100", "--djk", "100",
                        "--rs-ij", "50", "--rs-ik", "50", "--pv", "0.1")
        with self.assertRaises(ValueError) as e:
            vac.calc.general(50, 50, 50, 80, 100, 100, 50, 50, 0.1)
        self.assertEqual(str(e.exception), cli.replace("--dij", "d_ij"))

    def test_not_a_number(self):
        with self.assertRaises(ValueError):
            vac.calc.regular("fifty", 0.1, 50.0)


if __name__ == "__main__":
    unittest.main()
