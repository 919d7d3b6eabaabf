"""vacuumatics.skin, .packing and .truss against the CLI's JSON on the same input."""
import csv
import os
import tempfile
import unittest

import numpy as np

import vacuumatics as vac
from support import DATA, cli_error, cli_json


def read_disks(path):
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = list(csv.DictReader(f))
    return tuple(np.array([float(r[k]) for r in rows]) for k in ("x", "y", "r"))


class Skin(unittest.TestCase):
    def test_cluster15_matches_the_cli(self):
        path = os.path.join(DATA, "packings", "cluster15.csv")
        x, y, r = read_disks(path)
        for mode in (["--rs", "5"], ["--length", "80"], ["--ea", "500", "--rest-length", "78"]):
            cli = cli_json("skin", path, "--pv", "0.1", *mode, "--json")
            kw = {"--rs": {"R_s": 5.0}, "--length": {"length": 80.0}, "--ea": {"ea": 500.0, "rest_length": 78.0}}[mode[0]]
            got = vac.skin(x, y, r, 0.1, **kw)
            self.assertEqual(got["R_s"], cli["R_s"], mode)
            self.assertEqual(got["length"], cli["perimeter"], mode)
            self.assertEqual(got["area"], cli["area"], mode)
            edges = got["edges"]
            self.assertEqual(list(edges["i"]), [e["i"] for e in cli["edges"]])
            for k, e in enumerate(cli["edges"]):
                self.assertEqual(edges["alpha"][k], e["alpha"])
                self.assertEqual(edges["force"][k, 0], e["fx"])
                self.assertEqual(edges["force"][k, 1], e["fy"])
                self.assertEqual(edges["torque"][k], e["torque"])

    def test_the_forces_of_a_closed_skin_balance(self):
        x, y, r = read_disks(os.path.join(DATA, "packings", "cluster15.csv"))
        got = vac.skin(x, y, r, 0.1, R_s=50.0)
        total = got["edges"]["force"].sum(axis=0)
        scale = np.abs(got["edges"]["force"]).sum()
        self.assertLess(np.abs(total).max(), 1e-12 * scale)  # the skin's own tolerance is 1e-10 of sum |F|
        np.testing.assert_array_equal(got["arcs"]["tension"], got["arcs"]["radius"] * 0.1)  # eq. 1

    def test_a_packing_no_skin_can_close_raises_the_clis_message(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "apart.csv")
            with open(path, "w") as f:
                f.write("x,y,r\n0,0,10\n1000,0,10\n")
            cli = cli_error("skin", path, "--pv", "0.1", "--rs", "5")
        with self.assertRaises(ValueError) as e:
            vac.skin([0.0, 1000.0], [0.0, 0.0], [10.0, 10.0], 0.1, R_s=5.0)
        self.assertEqual(str(e.exception), cli)

    def test_bad_arrays_are_named(self):
        with self.assertRaises(ValueError) as e:
            vac.skin([0.0, 20.0], [0.0], [10.0, 10.0], 0.1, R_s=5.0)
        self.assertIn("differ in length", str(e.exception))
        with self.assertRaises(ValueError) as e:
            vac.skin([0.0, 20.0], [0.0, 0.0], [10.0, -10.0], 0.1, R_s=5.0)
        self.assertIn("-10", str(e.exception))
        with self.assertRaises(ValueError) as e:
            vac.skin([0.0], [0.0], [10.0], 0.1, R_s=5.0, length=100.0)
        self.assertIn("exactly one of", str(e.exception))


class Packing(unittest.TestCase):
    def test_beam_and_its_truss_forces_match_the_cli(self):
        for law in ("rigid", "linear", "hertz"):
            cli = cli_json("packing", "beam", "--rows", "3", "--cols", "5", "--rp", "50", "--pv", "0.1", "--rs", "50",
                           "--law", law, "--json")
            p = vac.packing("beam", rows=3, cols=5, R_p=50.0)
            got = vac.truss(p["x"], p["y"], p["r"], 0.1, 50.0, law=law)
            self.assertEqual(len(got["F_n"]), len(cli["contacts"]))
            for k, c in enumerate(cli["contacts"]):
                self.assertEqual((got["i"][k], got["j"][k]), (c["i"], c["j"]))
                self.assertEqual(got["F_n"][k], c["F_n"], law)
                if law == "hertz":
                    self.assertEqual(got["F_n_linearized"][k], c["F_n_linearized"])
            for k, q in enumerate(cli["particles"]):
                self.assertEqual(got["geometry"]["x"][k], q["x"])
                self.assertEqual(got["prestress"][k, 0], q["fx"])
            self.assertEqual(got["statically_determinate"], cli["statically_determinate"])
            self.assertEqual(list(zip(p["contacts"]["i"], p["contacts"]["j"])), [(c["i"], c["j"]) for c in cli["contacts"]])

    def test_every_kind(self):
        self.assertEqual(len(vac.packing("triangle")["x"]), 3)
        self.assertEqual(len(vac.packing("hexagon", rings=2)["x"]), 19)
        self.assertEqual(len(vac.packing("cluster", count=30, seed=4)["x"]), 30)
        self.assertEqual(len(vac.packing("square", rows=2, cols=3, allow_square=True)["x"]), 6)

    def test_bad_requests_are_named(self):
        with self.assertRaises(ValueError) as e:
            vac.packing("beam", rows=-3, cols=4)
        self.assertIn("rows = -3", str(e.exception))
        with self.assertRaises(ValueError) as e:
            vac.packing("square", rows=3, cols=3)
        self.assertIn("allow_square", str(e.exception))
        with self.assertRaises(ValueError) as e:
            vac.packing("pentagon")
        self.assertIn("pentagon", str(e.exception))
        p = vac.packing("triangle")
        with self.assertRaises(ValueError) as e:
            vac.truss(p["x"], p["y"], p["r"], 0.1, 50.0, law="plastic")
        self.assertIn("law = 'plastic'", str(e.exception))


if __name__ == "__main__":
    unittest.main()
