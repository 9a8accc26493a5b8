#!/usr/bin/python3
"""tools/validation_report.py's figures: drawn before the tables and linked from the report; the
dam break's front and the oscillating plate's tip taken from synthetic snapshots into their
digests (T, Z and the tip's deflection as the C++ validation tests measure them, thin-plate
theory's period), and named with the run that makes them while no digest has them. Run with
PYTHONPATH=tools (tests/tools/CMakeLists.txt)."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
REPORT = os.path.join(ROOT, "tools", "validation_report.py")
PLATE_CASE = os.path.join(ROOT, "cases", "validation", "oscillating_plate.yaml")
DAM_BREAK_CASE = os.path.join(ROOT, "cases", "validation", "dam_break.yaml")


def snapshot(path, t, **datasets):
    with h5py.File(path, "w") as h:
        h.attrs["time"] = t
        for k, v in datasets.items():
            h[k] = np.asarray(v)


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        runs = cls.runs = os.path.join(cls.tmp, "runs")
        cases = os.path.join(cls.tmp, "cases")
        os.makedirs(cases)
        for name in ("case_a.yaml", "case_b.yaml"):  # the linear peaks; no cascades (seconds each)
            shutil.copy(os.path.join(ROOT, "cases", "paper", name), cases)
        a = os.path.join(runs, "case_a")
        os.makedirs(a)
        with open(os.path.join(a, "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": 1.7, "pieces": 2}, f)
        # The dam break: the rightmost particle at 0.15 m, then 0.3 m (a = 0.15 m, dx = 0.00375 m).
        d = os.path.join(runs, "dam_break")
        os.makedirs(os.path.join(d, "snapshots"))
        shutil.copy(DAM_BREAK_CASE, os.path.join(d, "case.yaml"))
        for k, (t, right) in enumerate(((0.0, 0.15 - 0.001875), (0.1, 0.3))):
            snapshot(os.path.join(d, "snapshots", f"fluid_{k:06d}.h5"), t, x=[0.01, right], y=[0.0, 0.0])
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump({"status": "completed"}, f)
        # The plate: the particles within dx of the free end (x > 0.198 m) at t = 0 are ids 2 and 3;
        # in the second snapshot they have risen by 1 and 3 mm (stored in another order).
        p = os.path.join(runs, "oscillating_plate")
        os.makedirs(os.path.join(p, "snapshots"))
        shutil.copy(PLATE_CASE, os.path.join(p, "case.yaml"))
        snapshot(os.path.join(p, "snapshots", "ice_000000.h5"), 0.0, id=[0, 1, 2, 3],
                 x=[-0.04, 0.1, 0.199, 0.199], y=[-0.005, 0.0, -0.005, 0.005])
        snapshot(os.path.join(p, "snapshots", "ice_000001.h5"), 0.05, id=[3, 2, 1, 0],
                 x=[0.199, 0.199, 0.1, -0.04], y=[0.008, -0.004, 0.0, -0.005])
        with open(os.path.join(p, "summary.json"), "w") as f:
            json.dump({"status": "completed"}, f)
        cls.archive = os.path.join(cls.tmp, "archive")
        cls.out = os.path.join(cls.tmp, "docs", "validation.md")
        subprocess.run([sys.executable, REPORT, runs, "--archive", cls.archive, "--cases", cases, "--out", cls.out],
                       check=True, capture_output=True)
        with open(cls.out) as f:
            cls.text = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def digest(self, name):
        with open(os.path.join(self.archive, name + ".json")) as f:
            return json.load(f)

    def test_the_figures_come_first_and_exist(self):
        figures = self.text.index("## Figures")
        self.assertLess(figures, self.text.index("## Fracture length"))
        folder = os.path.join(self.tmp, "docs", "validation-figures")
        for name in ("fracture_lengths", "dam_break_front", "plate_tip"):
            self.assertIn(f"](validation-figures/{name}.png)", self.text)
            self.assertGreater(os.path.getsize(os.path.join(folder, name + ".png")), 1000)
        # Without the solitary and focused case files or runs there is nothing to draw for them.
        self.assertFalse(os.path.exists(os.path.join(folder, "focused_pieces.png")))
        self.assertNotIn("Not drawn yet", self.text)

    def test_the_dam_break_front_as_the_fluid_test_measures_it(self):
        d = self.digest("dam_break")
        unit = math.sqrt(2 * 9.81 / 0.15)
        self.assertEqual(d["front"][0], [0.0, 1.0])
        self.assertAlmostEqual(d["front"][1][0], 0.1 * unit, places=4)
        self.assertAlmostEqual(d["front"][1][1], (0.3 + 0.001875) / 0.15, places=5)

    def test_the_plate_tip_against_thin_plate_theory(self):
        d = self.digest("oscillating_plate")
        self.assertEqual(d["tip"], [[0.0, 0.0], [0.05, 0.002]])
        self.assertAlmostEqual(d["theory_period_s"], 0.254, delta=0.001)  # docs/physics.md
        c0 = math.sqrt(2.0e6 / (3 * (1 - 2 * 0.3975)) / 1000.0)
        self.assertAlmostEqual(d["theory_amplitude_m"], 0.01 * c0 * d["theory_period_s"] / (2 * math.pi), places=6)

    def test_a_missing_curve_names_the_run_that_makes_it(self):
        archive = os.path.join(self.tmp, "other_archive")
        out = os.path.join(self.tmp, "other", "validation.md")
        subprocess.run([sys.executable, REPORT, "--archive", archive, "--out", out, "--cases", self.tmp],
                       check=True, capture_output=True)
        with open(out) as f:
            text = f.read()
        self.assertIn("Not drawn yet, the dam break's front: no digest of dam_break with its curve. `floecoupler run "
                      "cases/validation/dam_break.yaml --out RUNS_DIR/dam_break", text)
        self.assertIn("no digest of oscillating_plate with its curve", text)
        self.assertIn("](validation-figures/fracture_lengths.png)", text)  # the experiment and the paper, no runs


if __name__ == "__main__":
    unittest.main()
