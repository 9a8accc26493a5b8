#!/usr/bin/python3
"""floe_post.research.yield_events on a synthetic time series: the yield events, the closest approach and
the pressures in the window before each, the baseline, and bad folders refused by name. Run with
Debian's /usr/bin/python3 (numpy, yaml)."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = [sys.executable, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "research.py"), "yield_events"]
COLUMNS = ["t_s", "macro_step", "max_plastic_strain", "force_x_N", "force_y_N", "ice_max_principal_stress_Pa",
           "ice_max_principal_stress_x_m", "ice_max_principal_stress_along_m",
           "fluid_ice_gap_min_over_dx", "fluid_near_ice_fluid_pressure_max_Pa", "fluid_dummy_pressure_max_Pa"]


def run_tool(folder, *args):
    return subprocess.run([*TOOL, folder, *args], capture_output=True, text=True)


class YieldEvents(unittest.TestCase):
    def setUp(self):
        # D = 9.81 m, so sqrt(D/g) = 1 s and times read the same in both units. Floe edge at 2 D.
        self.tmp = tempfile.TemporaryDirectory()
        run = self.run_dir = self.tmp.name
        with open(os.path.join(run, "case.yaml"), "w") as f:
            f.write("units: {D: 9.81}\nfluid:\n  wavemaker: {start_time: 1 sqrt(D/g)}\n"
                    "ice:\n  floe: {left_edge: 2 D}\n")
        rows = []
        for k in range(1001):  # t = 0 to 10, steps of 0.01
            t = 0.01 * k
            eps = 0.0 if k < 600 else 0.02 if k < 625 else 0.15 if k < 800 else 0.4
            gap = 1.0 - 0.05 * (k % 3)  # 0.9 to 1.0 dx, the baseline
            p_fluid, p_dummy = 300.0 + t, 250.0
            if k == 590:  # the slam just before the first yield
                gap, p_fluid, p_dummy = 0.25, 8000.0, 6000.0
            if k == 300:  # a step with no fluid near the ice: NaN, not a contact
                gap = p_fluid = p_dummy = float("nan")
            sigma = 20e3 if k == 400 else 10e3
            x = 2 * 9.81 + (1.7 * 9.81 if k == 400 else 0.5 * 9.81)
            along = x - 2 * 9.81 - 0.1 * 9.81  # the floe drifted 0.1 D: along differs from x - edge
            # A steady force, with a fast alternating part only just before the first yield.
            fx = 1.0 + (40.0 * (-1) ** k if 565 < k < 605 else 0.0)
            rows.append([t, k, eps, fx, 260.0, sigma, x, along, gap, p_fluid, p_dummy])
        with open(os.path.join(run, "timeseries.csv"), "w") as f:
            f.write(",".join(COLUMNS) + "\n")
            for r in rows:
                f.write(",".join(repr(v) for v in r) + "\n")

    def tearDown(self):
        self.tmp.cleanup()

    def test_events_and_the_window_before_them(self):
        r = run_tool(self.run_dir, "--window", "0.2", "--jump", "0.1")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = {l.split()[0] + " " + l.split()[1]: l for l in r.stdout.splitlines() if l.strip()}
        first = lines["first plastic"].split()
        self.assertEqual(first[3:5], ["6.000", "0.02"])
        # The slam at t = 5.9 lies in the 0.2 window before the first yield.
        self.assertIn("0.250 (5.900)", lines["first plastic"])
        self.assertIn("8000 (5.900)", lines["first plastic"])
        self.assertIn("6000 (5.900)", lines["first plastic"])
        self.assertIn("6.250", lines["strain past"])
        fast = float(lines["first plastic"].split("|")[1].split()[-1])
        self.assertGreater(fast, 20.0)  # the +-40 N/m alternation, seen through a 3-row mean
        # 0.15 -> 0.4 at t = 8.0 is a rise by more than 0.1.
        self.assertIn("8.000", lines["strain rose"])

    def test_baseline_leaves_out_the_window_before_the_yield(self):
        out = run_tool(self.run_dir).stdout
        base = next(l for l in out.splitlines() if l.startswith("baseline"))
        # From the wavemaker's start (t = 1) to 0.2 before the first yield: the slam is not in it.
        self.assertIn("t = 1.00 to 5.80", base)
        self.assertIn("closest approach 0.900 dx", base)  # the NaN step (no fluid near) is no contact
        self.assertIn("largest 306 Pa at t = 5.790", base)  # 300 + t, the last row before the window
        self.assertIn("fast force rms", base)
        self.assertLess(float(base.split("fast force rms ")[1].split()[0]), 15.0)  # only its edge
        peak = next(l for l in out.splitlines() if l.startswith("largest principal"))
        self.assertIn("20.0 kPa at 1.60 D from the edge, t = 4.000", peak)  # along the floe, not x

    def test_the_pressure_peak_is_placed_where_the_run_wrote_its_x(self):
        # Newer runs also write the x of the largest near-ice pressure.
        path = os.path.join(self.run_dir, "timeseries.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        out = [lines[0] + ",fluid_near_ice_fluid_pressure_max_x_m"]
        for k, line in enumerate(lines[1:]):
            # NaN where no fluid was near the ice: the baseline's peak row then has no place.
            out.append(line + "," + repr(float("nan") if k == 579 else (2.5 if k == 590 else 3.0) * 9.81))
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")
        r = run_tool(self.run_dir, "--window", "0.2", "--jump", "0.1")
        self.assertEqual(r.returncode, 0, r.stderr)
        first = next(l for l in r.stdout.splitlines() if l.startswith("first plastic"))
        self.assertIn("8000 (5.900, 2.50 D)", first)
        base = next(l for l in r.stdout.splitlines() if l.startswith("baseline"))
        self.assertIn("largest 306 Pa at t = 5.790; largest dummy", base)

    def test_a_slow_creep_is_no_jump(self):
        # After the first yield the strain creeps by 0.006 per 0.2 sqrt(D/g): never 0.05 in a window.
        path = os.path.join(self.run_dir, "timeseries.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        out = [lines[0]]
        for line in lines[1:]:
            v = line.split(",")
            t = float(v[0])
            v[2] = repr(0.0 if t < 6.0 else 0.1 + 0.03 * (t - 6.0))
            out.append(",".join(v))
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")
        r = run_tool(self.run_dir, "--window", "0.2", "--jump", "0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("strain rose", r.stdout)
        self.assertIn("strain past 0.1", r.stdout)

    def test_a_series_without_the_interface_columns_is_refused_by_name(self):
        with open(os.path.join(self.run_dir, "timeseries.csv"), "w") as f:
            f.write("t_s,max_plastic_strain\n0,0\n")
        r = run_tool(self.run_dir)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("has no column force_x_N, force_y_N, fluid_ice_gap_min_over_dx", r.stderr)

    def test_the_depth_may_come_from_run_depth_in_metres(self):
        with open(os.path.join(self.run_dir, "case.yaml"), "w") as f:
            f.write("run: {depth: 9.81}\nice:\n  floe: {left_edge: 19.62}\n")
        r = run_tool(self.run_dir, "--from", "1")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("floe edge at 2 D", r.stdout)
        self.assertIn("20.0 kPa at 1.60 D from the edge", r.stdout)

    def test_a_folder_without_a_case_is_refused_by_name(self):
        os.remove(os.path.join(self.run_dir, "case.yaml"))
        r = run_tool(self.run_dir)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("case.yaml'; expected the folder of a run (its case.yaml)", r.stderr)

    def test_a_case_without_the_floe_is_refused_by_name(self):
        with open(os.path.join(self.run_dir, "case.yaml"), "w") as f:
            f.write("units: {D: 9.81}\n")
        r = run_tool(self.run_dir)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("case.yaml lacks the depth (units: D or run.depth) or ice.floe.left_edge", r.stderr)


if __name__ == "__main__":
    unittest.main()
