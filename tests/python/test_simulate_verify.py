"""vacuumatics.simulate against the CLI's summary.json, scene dicts, interrupts and the GIL, and
vacuumatics.verify against the CLI's report.json."""
import json
import os
import signal
import tempfile
import threading
import time
import tomllib
import unittest

import numpy as np

import vacuumatics as vac
from support import DATA, cli_error, run_cli

TRIANGLE = os.path.join(DATA, "scenes", "triangle_rs50.toml")


class Simulate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        out = os.path.join(cls.tmp.name, "cli")
        code, _, err = run_cli("simulate", TRIANGLE, "--out", out, "--quiet")
        assert code == 0, err
        with open(os.path.join(out, "summary.json")) as f:
            cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_against_summary(self, got):
        s = self.summary
        self.assertTrue(got["converged"])
        self.assertEqual(got["steps"], s["steps"])
        self.assertEqual(got["time_s"], s["time_s"])
        self.assertEqual(got["skin_radius_mm"], s["skin_radius_mm"])
        for key, value in s["residual"].items():
            self.assertEqual(got["residual"][key], value, key)
        for k, p in enumerate(s["particles"]):
            self.assertEqual(got["position"][k, 0], p["x"])
            self.assertEqual(got["position"][k, 1], p["y"])
            self.assertEqual(got["radius"][k], p["r"])
            self.assertEqual(got["prestress"][k, 0], p["fx"])
            self.assertEqual(got["prestress"][k, 1], p["fy"])
        c = got["contacts"]
        self.assertEqual([(int(i), int(j)) for i, j in zip(c["i"], c["j"])], [(x["i"], x["j"]) for x in s["contacts"]])
        for k, x in enumerate(s["contacts"]):
            self.assertEqual(c["F_n"][k], x["F_n"])

    def test_the_triangle_matches_summary_json(self):
        self.check_against_summary(vac.simulate(TRIANGLE))

    def test_a_scene_dict_runs_like_its_file(self):
        with open(TRIANGLE, "rb") as f:
            scene = tomllib.load(f)
        self.check_against_summary(vac.simulate(scene))

    def test_out_writes_what_the_cli_writes(self):
        out = os.path.join(self.tmp.name, "python")
        vac.simulate(TRIANGLE, out=out)
        with open(os.path.join(out, "summary.json")) as f:
            mine = json.load(f)
        for key in ("steps", "time_s", "converged", "residual", "particles", "contacts"):
            self.assertEqual(mine[key], self.summary[key], key)
        self.assertTrue(os.path.isfile(os.path.join(out, "state.restart")))

    def test_bad_scenes_raise_the_clis_message(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.toml")
            with open(TRIANGLE) as f:
                text = f.read().replace("radius_mm = 50.0", "radius_mm = -50.0")
            with open(path, "w") as f:
                f.write(text)
            cli = cli_error("simulate", path, "--out", os.path.join(d, "out"))
            with self.assertRaises(ValueError) as e:
                vac.simulate(path)
            self.assertEqual(str(e.exception), cli)
        with open(TRIANGLE, "rb") as f:
            scene = tomllib.load(f)
        scene["run"]["tolerence"] = 1e-9
        with self.assertRaises(ValueError) as e:
            vac.simulate(scene)
        self.assertIn("tolerence", str(e.exception))
        self.assertNotIn("<scene dict>", str(e.exception))  # no line of a file that is not there
        scene["run"].pop("tolerence")
        scene["particles"]["radius_mm"] = -3.0
        with self.assertRaises(ValueError) as e:
            vac.simulate(scene)
        self.assertTrue(str(e.exception).startswith("scene['particles']['radius_mm']: must be positive"), str(e.exception))
        scene["particles"].pop("radius_mm")
        scene["run"]["tolerence"] = 1e-9
        scene["run"].pop("tolerence")
        scene["run"]["tolerance"] = None
        with self.assertRaises(ValueError) as e:
            vac.simulate(scene)
        self.assertIn("scene['run']['tolerance']", str(e.exception))
        with self.assertRaises(FileNotFoundError) as e:
            vac.simulate(os.path.join(DATA, "scenes", "no_such_scene.toml"))
        self.assertIn("no such file", str(e.exception))
        with self.assertRaises(ValueError) as e:
            vac.simulate(TRIANGLE, engine="warp")
        self.assertIn("warp", str(e.exception))

    def long_scene(self):
        with open(TRIANGLE, "rb") as f:
            scene = tomllib.load(f)
        scene["run"] = {"relaxation": "none", "max_steps": 10**9}  # runs until stopped
        return scene

    def test_ctrl_c_stops_the_run_and_raises_keyboard_interrupt(self):
        def interrupt(signum, frame):
            raise KeyboardInterrupt
        previous = signal.signal(signal.SIGALRM, interrupt)
        try:
            signal.setitimer(signal.ITIMER_REAL, 0.3)
            start = time.perf_counter()
            with self.assertRaises(KeyboardInterrupt):
                vac.simulate(self.long_scene())
            elapsed = time.perf_counter() - start
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
        self.assertLess(elapsed, 5.0)  # 1e9 steps would take hours; the run stopped at the signal

    def test_the_gil_is_released_while_the_engine_runs(self):
        # Another Python thread keeps running while simulate() works: it counts while the triangle relaxes.
        done = threading.Event()
        counts = []

        def count():
            n = 0
            while not done.is_set():
                n += 1
            counts.append(n)

        t = threading.Thread(target=count)
        t.start()
        try:
            start = time.perf_counter()
            scene = self.long_scene()
            scene["run"]["max_steps"] = 200_000
            vac.simulate(scene)
            elapsed = time.perf_counter() - start
        finally:
            done.set()
            t.join()
        print(f"\nsimulate ran {elapsed:.3f} s while another thread counted to {counts[0]}")
        # With the GIL held throughout, the counter would only run in the switch interval before the
        # call (5 ms): far fewer than 1e5 increments.
        self.assertGreater(counts[0], 100_000)

    @unittest.skipUnless("lammps" in vac.engines(), "the LAMMPS engine is not built (liblammps-dev not found)")
    def test_the_lammps_engine_gives_the_native_forces(self):
        scene = os.path.join(DATA, "scenes", "engines", "triangle_rs50.toml")
        native, lammps = vac.simulate(scene), vac.simulate(scene, engine="lammps", out=os.path.join(self.tmp.name, "lmp"))
        self.assertEqual(lammps["engine"], "lammps")
        # The figure, 1e-6 of the largest contact force (measured 2e-12).
        np.testing.assert_allclose(lammps["contacts"]["F_n"], native["contacts"]["F_n"], rtol=1e-6)
        self.assertTrue(os.path.exists(os.path.join(self.tmp.name, "lmp", "lammps.log")))
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "lmp", "state.restart")))
        with self.assertRaisesRegex(ValueError, 'relaxation = "fire" is not mapped'):
            vac.simulate(TRIANGLE, engine="lammps")

    def test_a_bending_scene_runs_its_protocol(self):
        with open(os.path.join(DATA, "scenes", "beam_4x20_fixed.toml"), "rb") as f:
            scene = tomllib.load(f)
        scene["bending"]["levels"] = scene["bending"]["levels"][:2]
        scene["bending"]["snapshot_levels"] = [0.5]
        got = vac.simulate(scene)
        self.assertEqual(len(got["load_N_per_mm"]), 3)
        self.assertGreater(got["flexural_rigidity_N_mm2_per_mm"], 0)
        self.assertEqual(got["vacuum_state"]["position"].shape[1], 2)
        self.assertEqual(got["skin_radius_mm"], 40.0)  # 0.8 R_p, the bending scenes' default

    def test_a_bending_result_has_the_first_openings_bracket_and_place(self):
        with open(os.path.join(DATA, "scenes", "beam_4x20_fixed.toml"), "rb") as f:
            scene = tomllib.load(f)
        scene["bending"]["opening_tolerance"] = 0.1  # not the file's 0.05: the setting reaches the protocol
        got = vac.simulate(scene)
        lower, upper = got["first_opening_lower_N_per_mm"], got["first_opening_load_N_per_mm"]
        self.assertLess(lower, upper)
        self.assertLessEqual(upper - lower, 0.1 * upper)
        self.assertEqual(got["opening_tolerance"], 0.1)
        first = got["first_openings"][0]
        self.assertTrue(first["tensile_side"])
        self.assertLess(abs(first["x_mm"] - 950.0), 1900.0 / 6)
        for key in ("i", "j", "y_mm"):
            self.assertIn(key, first)

    def test_a_3d_scene_returns_arrays_with_a_z_column(self):
        # The tetrahedron of four spheres: (4, 3) arrays, forces in N, the same state as summary.json.
        scene = os.path.join(DATA, "scenes", "3d", "tetrahedron.toml")
        out = os.path.join(self.tmp.name, "tetrahedron")
        code, _, err = run_cli("simulate", scene, "--out", out, "--quiet")
        self.assertEqual(code, 0, err)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        got = vac.simulate(scene)
        self.assertEqual(got["dimension"], 3)
        self.assertEqual(got["position"].shape, (4, 3))
        self.assertEqual(got["angular_velocity"].shape, (4, 3))
        self.assertEqual(got["contacts"]["force_on_j"].shape, (6, 3))
        for k, p in enumerate(summary["particles"]):
            self.assertEqual(list(got["position"][k]), [p["x"], p["y"], p["z"]])
        self.assertEqual(got["residual"]["mean_contact_force_N"], summary["residual"]["mean_contact_force_N"])
        # Every contact carries P / sqrt 6 of its 10 N loads, to the relaxation's 1e-10.
        np.testing.assert_allclose(got["contacts"]["F_n"], 10 / np.sqrt(6), rtol=1e-9)

    def test_a_missing_scene_raises_file_not_found(self):
        with self.assertRaises(FileNotFoundError):
            vac.simulate("/no/such/scene.toml")


class Verify(unittest.TestCase):
    def test_table1_matches_the_clis_report(self):
        with tempfile.TemporaryDirectory() as d:
            code, _, err = run_cli("verify", "--data", DATA, "--only", "table1", "--out", d, "--quiet")
            self.assertEqual(code, 0, err)
            with open(os.path.join(d, "report.json")) as f:
                cli = json.load(f)["results"]
        got = vac.verify(DATA, only="table1")
        self.assertEqual(len(got), len(cli))
        for mine, theirs in zip(got, cli):
            for key, value in theirs.items():
                if key != "seconds":
                    self.assertEqual(mine[key], value, f"{theirs['item']}: {key}")
        self.assertIn("discrepancy", [r["outcome"] for r in got])  # F_n at R_s = 50: the paper prints 11.6

    def test_a_missing_directory_raises(self):
        with self.assertRaises(FileNotFoundError):
            vac.verify("/no/such/data")


if __name__ == "__main__":
    unittest.main()
