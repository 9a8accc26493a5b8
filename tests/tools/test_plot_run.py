#!/usr/bin/python3
"""tools/plot_run.py on a synthetic output folder: the plots it writes, the floe panel of a
snapshot, the probes named by their x from the run's case.yaml, the pieces and the fragments.
Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (h5py, matplotlib, yaml)."""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

from floe_post import run_plots as plot_run

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "plot_run.py")


class PlotRun(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        out = self.out = self.tmp.name
        os.makedirs(os.path.join(out, "snapshots"))
        with open(os.path.join(out, "case.yaml"), "w") as f:
            f.write("units: {D: 0.4}\nfluid:\n  probes: [10 D, 2.5, 3 m]\n")
        with open(os.path.join(out, "timeseries.csv"), "w") as f:
            f.write("t_s,fluid_eta_0_m,fluid_eta_1_m,heave_m,pieces,fragments,through_cracks\n")
            for k in range(20):
                f.write(f"{0.1 * k},{0.01 * np.sin(k)},{0.01 * np.cos(k)},{0.001 * k},{1 + (k > 10)},"
                        f"{1 + (k > 10) + (k > 15)},{int(k > 8)}\n")
        # A 6 m tank of water 0.4 m deep, a 1 m floe of 2 rows at x = 2-3 m.
        xf, yf = np.meshgrid(np.arange(0.05, 6.0, 0.1), np.arange(0.05, 0.4, 0.1))
        self.ice_x = np.tile(np.arange(2.005, 3.0, 0.01), 2)
        self.ice_y = np.repeat([0.385, 0.395], 100)
        for k, t in enumerate((0.0, 1.0)):
            with h5py.File(os.path.join(out, "snapshots", f"fluid_{k:06d}.h5"), "w") as h:
                h.attrs["time"] = t
                h["x"], h["y"], h["p"] = xf.ravel(), yf.ravel(), 1000.0 * (0.4 - yf.ravel())
            with h5py.File(os.path.join(out, "snapshots", f"ice_{k:06d}.h5"), "w") as h:
                h.attrs["time"] = t
                h["x"], h["y"] = self.ice_x, self.ice_y
                h["plastic_strain"] = np.linspace(0.0, 0.2 * k, 200)

    def tearDown(self):
        self.tmp.cleanup()

    def test_writes_the_snapshots_and_the_series(self):
        r = subprocess.run([sys.executable, TOOL, self.out, "--snapshots", "2"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("wrote 5 plots", r.stdout)
        for f in ("snapshot_000000.png", "snapshot_000001.png", "wave_elevation.png", "heave.png", "pieces.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, "plots", f)), 1000, f)

    def test_the_breakup_gets_its_own_snapshot(self):
        ts = plot_run.read_timeseries(self.out)
        ts["max_plastic_strain"] = [0.02 * k for k in range(20)]  # 0.1 at k = 5, t = 0.5 s
        self.assertEqual([(round(t, 6), what) for t, what in plot_run.breakup_times(ts)],
                         [(0.5, "plastic strain 0.1"), (0.9, "first crack through the thickness"),
                          (1.1, "first piece boundary")])
        # One snapshot spread over the run (the first); the crack at t = 0.9 s adds the one at
        # t = 1.0 s; nothing follows the piece boundary at 1.1 s.
        r = subprocess.run([sys.executable, TOOL, self.out, "--snapshots", "1"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        shots = sorted(f for f in os.listdir(os.path.join(self.out, "plots")) if f.startswith("snapshot_"))
        self.assertEqual(shots, ["snapshot_000000.png", "snapshot_000001.png"])
        with h5py.File(os.path.join(self.out, "snapshots", "fluid_000001.h5")) as h:
            fl = {k: h[k][:] for k in ("x", "y", "p")}
        ic = {"x": self.ice_x, "y": self.ice_y, "plastic_strain": np.zeros(200)}
        fig = plot_run.snapshot_figure("case_x", 1.0, fl, ic, "first crack through the thickness")
        self.assertEqual(fig.axes[1].get_title(),
                         "case_x: the floe at t = 1.000 s (first snapshot after: first crack through the thickness)")

    def test_a_folder_that_is_not_there_is_named(self):
        r = subprocess.run([sys.executable, TOOL, os.path.join(self.out, "nope")], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("nope: not a folder; expected the --out folder of a run", r.stderr)

    def test_the_snapshot_has_a_panel_on_the_floe(self):
        with h5py.File(os.path.join(self.out, "snapshots", "fluid_000001.h5")) as h:
            fl = {k: h[k][:] for k in ("x", "y", "p")}
        ic = {"x": self.ice_x, "y": self.ice_y, "plastic_strain": np.zeros(200)}
        fig = plot_run.snapshot_figure("case_x", 1.0, fl, ic)
        tank, floe = fig.axes[0], fig.axes[1]
        self.assertEqual(tank.get_title(), "case_x: particles at t = 1.000 s")
        self.assertEqual(floe.get_title(), "case_x: the floe at t = 1.000 s")
        self.assertEqual((floe.get_xlabel(), floe.get_ylabel()), ("x [m]", "y [m]"))
        # The floe's centres span 2.005-2.995 m (0.99 m): a quarter of that either side; 0.15 of
        # it above and below the 0.385-0.395 m rows.
        np.testing.assert_allclose(floe.get_xlim(), (2.005 - 0.2475, 2.995 + 0.2475), atol=1e-12)
        np.testing.assert_allclose(floe.get_ylim(), (0.385 - 0.1485, 0.395 + 0.1485), atol=1e-12)
        labels = [a.get_xlabel() for a in fig.axes[2:]]
        self.assertEqual(labels, ["fluid pressure p [kPa]", "accumulated plastic strain [-]"])

    def test_a_time_series_is_titled_with_the_case_and_its_time_span(self):
        ts = plot_run.read_timeseries(self.out)
        fig = plot_run.series_figure("case_x", ts, ["heave_m"], "heave [m]", "heave of the floe's middle")
        self.assertEqual(fig.axes[0].get_title(), "case_x: heave of the floe's middle, t = 0 to 1.9 s")
        self.assertEqual((fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel()), ("t [s]", "heave [m]"))
        self.assertIsNone(plot_run.series_figure("case_x", ts, ["no_such_column"], "-", "-"))

    def test_probes_are_named_by_their_x(self):
        self.assertEqual(plot_run.probe_labels(self.out),
                         {"fluid_eta_0_m": "probe 0 at x = 10 D", "fluid_eta_1_m": "probe 1 at x = 2.5 m",
                          "fluid_eta_2_m": "probe 2 at x = 3 m"})
        with open(os.path.join(self.out, "case.yaml"), "w") as f:
            f.write("fluid: [unclosed\n")
        self.assertEqual(plot_run.probe_labels(self.out), {})  # the plots fall back to the column names


if __name__ == "__main__":
    unittest.main()
