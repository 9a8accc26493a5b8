#!/usr/bin/python3
"""tools/validation_report.py on a synthetic runs folder: the errors against the experiment and
the paper, the first-yield position from the ice snapshots, legs summed, runs in progress and
missing runs named as such, and the archive of digests that lets runs made at different times
stand in one report. Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (h5py, yaml)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

from floe_post import plate as hydroelastic_floe
from floe_post import waves

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
REPORT = os.path.join(TOOLS, "validation_report.py")
PAPER_CASES = os.path.join(TOOLS, "..", "cases", "paper")
# The report's linear tables come from the case files. The focused groups' and the solitary
# waves' cascades take seconds and the report is written some forty times here, so the other
# tests give it the paper's case files without those; the Fig. 19 and Fig. 22 tests read one
# report written with all of them (full_report).
_FAST_CASES = tempfile.TemporaryDirectory()
for _name in os.listdir(PAPER_CASES):
    if not _name.startswith(("focused_", "solitary_")):
        os.symlink(os.path.abspath(os.path.join(PAPER_CASES, _name)), os.path.join(_FAST_CASES.name, _name))
FAST = ["--cases", _FAST_CASES.name, "--no-figures"]
_FULL = {}


def full_report():
    """The report from every case file of cases/paper, with one synthetic solitary H = 0.3 D run
    (first plastic strain at t = 3.5 s, 0.6 m along its floe; Goring's crest at its edge, 8 D from
    the paddle, at t = 19.04 sqrt(D/g)), written once."""
    if "text" not in _FULL:
        runs = tempfile.mkdtemp()
        run = os.path.join(runs, "solitary_h030")
        os.makedirs(run)
        with open(os.path.join(PAPER_CASES, "solitary_h030.yaml")) as f:
            case = f.read().replace("left_edge: 29 D", "left_edge: 8 D")
        with open(os.path.join(run, "case.yaml"), "w") as f:
            f.write(case)
        with open(os.path.join(run, "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "t_end_nd": 28.0, "pieces": 2,
                       "piece_lengths_m": [0.5, 1.0], "fracture_length_over_D": 1.25}, f)
        with open(os.path.join(run, "timeseries.csv"), "w") as f:
            f.write("t_s,max_plastic_strain,ice_max_principal_stress_along_m\n3.4,0,0.6\n3.5,0.01,0.2\n")
        out = os.path.join(runs, "all_cases.md")
        subprocess.run([sys.executable, REPORT, runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            _FULL["text"] = f.read()
    return _FULL["text"]


def section(text, title):
    """The rows (cells) of the table under '## TITLE' whose first cell starts with '0.'."""
    body = text.split(f"## {title}")[1].split("\n## ")[0]
    return [[c.strip() for c in line.strip("|").split("|")] for line in body.splitlines() if line.startswith("| 0.")]


def write_snapshot(path, time_s, x, strain, sxx):
    with h5py.File(path, "w") as h:
        h.attrs["time"] = time_s
        h["x"] = np.asarray(x, dtype=float)
        h["plastic_strain"] = np.asarray(strain, dtype=float)
        h["sxx"] = np.asarray(sxx, dtype=float)
        h["y"] = np.asarray([0.01 * (k % 2) for k in range(len(x))], dtype=float)


class SyntheticRuns(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        runs = self.runs = self.tmp.name
        a = os.path.join(runs, "case_a")
        os.makedirs(os.path.join(a, "snapshots"))
        with open(os.path.join(a, "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": 1.7, "pieces": 2,
                       "fracture_events": [{"t_s": 8.0, "x_m": 12.0}], "wall_seconds": 5.0,
                       "floecoupler_version": "0.1.0+g0123456789ab",
                       "solvers": {"fluid": {"name": "floe_fluid", "version": "0.1.0+g0123456789ab"},
                                   "ice": {"name": "floe_ice", "version": "0.1.0+g0123456789ab-dirty"}}}, f)
        with open(os.path.join(a, "case.yaml"), "w") as f:
            f.write("units: {D: 0.4}\nfluid:\n  dx: 0.0125 D\n  tank: {length: 18 D}\n")
        # Plastic strain first at t = 0.95 s. The step before, the largest principal stress was
        # 0.62 m along the floe (1.55 D); at the yield step it had moved to 0.3 m.
        with open(os.path.join(a, "timeseries.csv"), "w") as f:
            f.write("t_s,max_plastic_strain,ice_max_principal_stress_along_m\n"
                    "0.85,0,0.5\n0.9,0,0.62\n0.95,0.01,0.3\n1.0,0.3,0.7\n")
        with open(os.path.join(runs, "case_a.legs"), "w") as f:
            f.write("100\n200\n")
        # Floe from x = 3.2 m; yield first in the second snapshot, t = 1 s: at 3.2 + 0.6 m (0.1)
        # and, 0.25 D further, at 3.2 + 0.7 m (0.3) and 3.2 + 0.72 m (0.1): two sites, 1.5 D and
        # the weighted centre 0.705 m = 1.7625 D from the edge.
        # The largest tension before it is 20 kPa at 3.5 m (0.75 D) at t = 0.5 s; the larger
        # stresses at and after the yield do not count.
        x = [3.2, 3.5, 3.8, 3.9, 3.92, 4.7]
        snap = os.path.join(a, "snapshots")
        write_snapshot(os.path.join(snap, "ice_000000.h5"), 0.5, x, [0, 0.05, 0.09, 0, 0, 0], [1e3, 2e4, -3e4, 5e3, 0, 0])
        write_snapshot(os.path.join(snap, "ice_000001.h5"), 1.0, x, [0, 0.05, 0.1, 0.3, 0.1, 0], [0, 0, 4e4, 0, 0, 0])
        write_snapshot(os.path.join(snap, "ice_000002.h5"), 1.5, x, [0.9, 0.9, 0.9, 1.2, 0.9, 0.9], [5e4] * 6)
        c = os.path.join(runs, "case_b_no_separation")
        os.makedirs(c)
        with open(os.path.join(c, "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": None, "pieces": 1,
                       "t_end_nd": 58.0001}, f)
        b = os.path.join(runs, "case_b")
        os.makedirs(b)
        with open(os.path.join(b, "timeseries.csv"), "w") as f:
            f.write("t_s,t_nd,macro_step,max_plastic_strain\n0.1,0.5,10,0\n2.0,9.9,200,0.04\n")
        out = os.path.join(runs, "validation.md")
        subprocess.run([sys.executable, REPORT, *FAST, runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            self.text = f.read()

    def tearDown(self):
        self.tmp.cleanup()

    def row(self, name, separation=False):
        """The cells of NAME's row: in the separation model's table, or else in any other table
        (the separation table repeats its runs' names)."""
        text = self.text.split("## Runs")[0]
        before, title, after = text.partition("## Separation model")
        table, _, rest = after.partition("\n## ")
        text = title + table if separation else before + rest
        rows = [line for line in text.splitlines() if line.startswith(f"| {name} |")]
        self.assertEqual(len(rows), 1, self.text)
        return [c.strip() for c in rows[0].strip("|").split("|")]



class ValidationReport(SyntheticRuns):
    def test_the_runs_table_names_the_ice_solvers_build(self):
        # A digest says which build made the run, so a run of an older model cannot pass for the
        # current one unseen; a summary from before the builds named their commit says so.
        runs = self.text.split("## Runs", 1)[1]
        rows = {line.split("|")[1].strip(): line.split("|")[5].strip() for line in runs.splitlines()
                if line.startswith("| case_")}
        self.assertEqual(rows["case_a"], "0.1.0+g0123456789ab-dirty", runs)
        self.assertEqual(rows["case_b_no_separation"], "? (no commit: built before builds named it)", runs)
        self.assertEqual(rows["case_b"], "no summary yet", runs)

    def test_linear_theory_of_the_case_files_beside_the_experiment(self):
        # Case B's floe is nearly transparent to its wave: linear theory bends it most at its
        # middle, 1.000 D, 14.3% beyond the experiment's 0.875 D (floe_post.plate).
        rows = [line for line in self.text.splitlines() if line.startswith("| cases/paper/case_b.yaml |")]
        self.assertEqual(len(rows), 1, self.text)
        self.assertEqual([c.strip() for c in rows[0].strip("|").split("|")][1:3], ["1.000 (14.3%)", "0.875"])

    def test_linear_theory_gives_fig_13s_trends_for_cases_c_to_i(self):
        # The paper (Fig. 13): H_min falls as L_i / L grows, and near L_i / L = 0.8 it rises with
        # th_i / L. The linear plate at the heights the table gives must reach sigma_f exactly.
        section = self.text.split("## Minimum breaking wave height by linear theory")[1].split("\n## ")[0]
        rows = {}
        for line in section.splitlines():
            if line.startswith("| case_"):
                cells = [c.strip() for c in line.strip("|").split("|")]
                rows[cells[0]] = [float(c) for c in cells[1:]]
        self.assertEqual(sorted(rows), ["case_c", "case_d", "case_e", "case_f", "case_g", "case_h", "case_i"])
        groups = {}
        for name, (ratio, th_ratio, rgh, *_rest) in rows.items():
            groups.setdefault(round(th_ratio, 3), []).append((ratio, rgh))
        self.assertEqual(len(groups), 3, groups)
        for members in groups.values():
            members.sort()
            self.assertTrue(all(a[1] > b[1] for a, b in zip(members, members[1:])), members)
        self.assertLess(rows["case_c"][2], rows["case_i"][2])  # L_i / L 0.775 and 0.785
        case = hydroelastic_floe.case_from_yaml(os.path.join(TOOLS, "..", "cases", "paper", "case_f.yaml"))
        case["A"] = 0.5 * rows["case_f"][3] * case["D"]
        _, stress, _, i = hydroelastic_floe.bending_envelope(case)
        self.assertAlmostEqual(stress[i] / case["sigma_f"], 1.0, delta=2e-3)  # H_min / D to 4 digits

    def test_linear_theory_gives_fig_22s_trend_for_the_focused_groups(self):
        # The paper (Fig. 22): the pieces grow in number with A_f, and there is always a crack near
        # the focal point: the first break lies within 0.5 D of the focus at the floe's middle.
        self.assertNotIn("by linear theory (Fig. 22)", self.text)  # FAST
        rows = section(full_report(), "Focused wave groups by linear theory (Fig. 22)")
        self.assertEqual([r[0] for r in rows], ["0.05", "0.075", "0.1"], rows)
        for column in (4, 6):  # pieces by the particle and the surface readings
            pieces = [int(r[column]) for r in rows]
            self.assertTrue(all(a <= b for a, b in zip(pieces, pieces[1:])), (column, pieces))
        # The particle reading grows with A_f. The surface reading with the plane-strain fit's
        # 0.774 sigma_f breaks even the smallest group three times (3, 3, 3): not falling.
        pieces = [int(r[4]) for r in rows]
        self.assertLess(pieces[0], pieces[2], pieces)
        for r in rows:
            first = float(r[5].split(" ")[0])
            self.assertLess(abs(first - float(r[1])), 0.5, r)
            self.assertEqual(r[8].split(", ")[0], r[5].split(", ")[0], r)  # the hinged floe's first break too

    def test_linear_theory_of_the_solitary_waves_beside_the_runs(self):
        # Each intact floe hogs most near its middle under the crest (the paper: "upward bending
        # in the middle part under the solitary wave crest"), more for a higher wave; it breaks
        # first within its middle half, before the crest has passed its middle (t - t_c < 1), and
        # the cascade's first piece ends at the first break or up-wave of it.
        self.assertNotIn("by linear theory (Fig. 19)", self.text)  # FAST
        rows = section(full_report(), "Solitary waves by linear theory (Fig. 19)")
        self.assertEqual([r[0] for r in rows], ["0.15", "0.225", "0.3"], rows)
        peaks = [float(r[2]) for r in rows]
        self.assertTrue(peaks[0] < peaks[1] < peaks[2], peaks)
        for r in rows:
            self.assertIn("top", r[3])
            self.assertLess(abs(float(r[3].split(" ")[0]) - 1.875), 0.2, r)
            x, tau = r[4].split(" ")
            self.assertTrue(0.94 < float(x) < 2.81 and float(tau.strip("()")) < 1.0, r)
            self.assertLessEqual(float(r[6]), float(x) + 1e-9, r)
            hinged = r[10].split(", ")
            self.assertEqual(hinged[0], r[4], r)  # the same first break, before any hinge
            self.assertLess(float(r[11]), 1.0, r)  # the linear crest disperses over the floe
        # The synthetic H = 0.3 D run: its first plastic strain at 0.6 m = 1.5 D (the step before
        # the yield), at t = 3.5 s = 17.33 sqrt(D/g), 1.71 before its crest reached the edge.
        self.assertEqual(rows[2][12], "1.500 (-1.71), D/80")
        self.assertEqual(rows[2][13], "1.25")
        self.assertEqual(rows[0][12:], ["-", "-"])

    def test_frozen_force_pairs_beside_the_papers(self):
        os.makedirs(os.path.join(self.runs, "case_a_no_treatment"))
        with open(os.path.join(self.runs, "case_a_no_treatment", "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": 1.6, "pieces": 2}, f)
        self.rerun()
        section = self.text.split("## Frozen-force treatment (Section 5.1.5)")[1].split("\n## ")[0]
        self.assertIn("1.5675 with the treatment (Eq. 39) and 1.462 without it (-6.7%)", section)
        rows = [[c.strip() for c in line.strip("|").split("|")] for line in section.splitlines()
                if line.startswith("| case_a")]
        self.assertEqual(rows[0][:4], ["case_a / case_a_no_treatment", "1.7", "1.6", "-5.9%"])
        self.assertEqual(rows[1][1:4], ["-", "-", "-"])
        self.assertEqual(rows[1][4], "not run / not run")

    def test_the_goal_line_judges_each_run_at_d80(self):
        line = next(l for l in self.text.splitlines() if l.startswith("Goal (within 5%"))
        self.assertEqual(line, "Goal (within 5% of the experiment at D/80): case_a: case_a 1.7, 4.6% (within 5%; "
                               "completed). case_b: no fracture length at D/80 yet.")

    def test_errors_against_experiment_and_paper(self):
        r = self.row("case_a")
        self.assertEqual(r[1:4], ["D/80", "18 D", "1.7"])
        self.assertEqual(r[5], "4.6%")   # |1.7 - 1.625| / 1.625
        self.assertEqual(r[7], "8.5%")   # |1.7 - 1.5675| / 1.5675
        self.assertEqual(r[8], "39.62")  # 8 s / sqrt(0.4 / 9.81)

    def test_first_yield_is_where_the_stress_peaked_then_each_site_of_the_first_snapshot_past_0_1(self):
        # First plastic strain: 1.55 D (4.6% short of 1.625) at 0.95 s = 4.704 sqrt(D/g).
        # Past 0.1: 1.5 D, 7.7% short, and 1.7625 D, 8.5% past; t = 1 s = 4.952 sqrt(D/g).
        self.assertEqual(self.row("case_a")[9], "1.55 (5%) at 4.7; past 0.1 at 4.95: 1.5 (8%), 1.76 (8%)")

    def test_a_run_without_the_stress_columns_gives_the_sites_only(self):
        with open(os.path.join(self.runs, "case_a", "timeseries.csv"), "w") as f:
            f.write("t_s,max_plastic_strain\n0.9,0\n0.95,0.01\n")
        out = os.path.join(self.runs, "old.md")
        subprocess.run([sys.executable, REPORT, *FAST, self.runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            self.text = f.read()
        self.assertEqual(self.row("case_a")[9], "past 0.1 at 4.95: 1.5 (8%), 1.76 (8%)")

    def test_peak_tension_before_the_yield(self):
        # 0.75 D is 54% short of 1.625; t = 0.5 s = 2.476 sqrt(D/g)
        self.assertEqual(self.row("case_a")[10], "0.75 (54%), 20 kPa at 2.48")

    def test_the_crack_is_where_the_last_snapshot_has_the_largest_strain(self):
        # 3.9 m is 0.7 m = 1.75 D from the edge, 7.7% past 1.625; t = 1.5 s = 7.427 sqrt(D/g)
        self.assertEqual(self.row("case_a")[11], "1.75 (8%), 1.2 at 7.43")
        self.assertEqual(self.row("case_b_no_separation")[11], "-")

    def test_legs_are_summed(self):
        self.assertEqual(self.row("case_a")[14], "300 (2)")

    def rerun(self):
        out = os.path.join(self.runs, "validation.md")
        subprocess.run([sys.executable, REPORT, *FAST, self.runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            self.text = f.read()

    def test_without_a_piece_boundary_the_fracture_length_is_to_the_breaking_point(self):
        with open(os.path.join(self.runs, "case_b_no_separation", "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": None, "pieces": 1,
                       "t_end_nd": 60.0, "breaking_point_over_D": 0.92}, f)
        # case_a without its piece boundary: the largest strain of its last snapshot, 1.75 D.
        with open(os.path.join(self.runs, "case_a", "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": None, "pieces": 1,
                       "t_end_nd": 60.0}, f)
        self.rerun()
        r = self.row("case_b_no_separation")
        self.assertEqual((r[3], r[5]), ("0.92 (crack)", "5.1%"))
        r = self.row("case_a")
        self.assertEqual((r[3], r[5], r[7]), ("1.75 (crack)", "7.7%", "11.6%"))

    def test_solitary_pieces_and_first_piece_by_separation_else_by_the_first_crack_through(self):
        def solitary(name, summary):
            os.makedirs(os.path.join(self.runs, name))
            with open(os.path.join(self.runs, name, "summary.json"), "w") as f:
                json.dump(dict({"status": "completed", "depth_m": 0.4, "t_end_nd": 28.0}, **summary), f)
        # Parted by the separation test: its first piece, 0.5 m = 1.25 D.
        solitary("solitary_h030", {"pieces": 2, "piece_lengths_m": [0.5, 1.0], "fracture_length_over_D": 1.25,
                                   "pieces_by_cracks": 2, "piece_lengths_by_cracks_m": [0.49, 1.01]})
        # One piece yet, one crack through the thickness 0.6 m from the up-wave edge.
        solitary("solitary_h015", {"pieces": 1, "piece_lengths_m": [1.5], "pieces_by_cracks": 2,
                                   "piece_lengths_by_cracks_m": [0.6, 0.9]})
        # Whole by both: no first piece.
        solitary("solitary_h0225", {"pieces": 1, "piece_lengths_m": [1.5], "pieces_by_cracks": 1,
                                    "piece_lengths_by_cracks_m": [1.5]})
        self.rerun()
        self.assertEqual(self.row("0.3")[1:4], ["", "2 (2 by cracks)", "1.25"])
        self.assertEqual(self.row("0.15")[1:4], ["", "1 (2 by cracks)", "1.5 (through crack)"])
        self.assertEqual(self.row("0.225")[1:4], ["", "1 (1 by cracks)", "-"])

    def test_focused_cracks_are_placed_against_the_focus(self):
        f = os.path.join(self.runs, "focused_a010")
        os.makedirs(f)
        with open(os.path.join(f, "case.yaml"), "w") as out:
            out.write("units: {D: 0.4}\nfluid:\n  wavemaker: {type: focused, x_focus: 10 D}\n"
                      "ice:\n  floe: {left_edge: 3.2}\n")  # metres: 8 D, so the focus is 2 D along
        cracks = [{"along_over_D": 0.1, "depth_fraction": 1, "through_t_s": None, "at_edge": True},  # a chip
                  {"along_over_D": 1.2, "depth_fraction": 1, "through_t_s": 8.1, "at_edge": False},
                  {"along_over_D": 2.25, "depth_fraction": 1, "through_t_s": 8.4, "at_edge": False},
                  {"along_over_D": 1.9, "depth_fraction": 0.75, "through_t_s": None, "at_edge": False}]
        with open(os.path.join(f, "summary.json"), "w") as out:
            json.dump({"status": "completed", "depth_m": 0.4, "t_end_nd": 51.0, "pieces": 1,
                       "piece_lengths_m": [1.5], "pieces_by_cracks": 3, "cracks": cracks,
                       "piece_lengths_by_cracks_m": [0.48, 0.42, 0.6]}, out)
        self.rerun()
        self.assertEqual(self.row("0.1")[1:7], ["", "1 (3 by cracks)", "1.2, 1.05, 1.5", "1.2, 2.25", "2", "+0.25"])
        self.assertEqual(self.row("0.05")[1:], ["", "missing", "", "", "", "", "not run"])

    def test_focused_piece_lengths_add_up_to_the_floe_in_a_digest_written_before_they_did(self):
        # A digest of focused_a0075 from before floe_length_m: its pieces' spans overlap at slanted
        # cracks (3.76 D for a 3.75 D floe). From the boundaries, 0.39 and 0.785 m, and the floe's
        # 1.5 m instead.
        def run(name, summary):
            os.makedirs(os.path.join(self.runs, name))
            with open(os.path.join(self.runs, name, "summary.json"), "w") as out:
                json.dump(dict({"status": "completed", "depth_m": 0.4, "t_end_nd": 44.0, "pieces": 3,
                                "fracture_events": [{"t_s": 7.9, "x_m": 2.0, "along_m": 0.785},
                                                    {"t_s": 7.5, "x_m": 1.99, "along_m": 0.39}],
                                "pieces_by_cracks": 3, "piece_lengths_by_cracks_m": [0.39, 0.397, 0.713]},
                               **summary), out)
        run("focused_a0075", {"piece_lengths_m": [0.39, 0.4, 0.715]})
        with open(os.path.join(self.runs, "focused_a0075", "case.yaml"), "w") as out:
            out.write("units: {D: 0.4}\nfluid:\n  dx: 0.0125 D\n  tank: {length: 14.75 D}\n")
        # A summary with floe_length_m has lengths that partition the floe already: kept as written.
        run("focused_a010", {"piece_lengths_m": [0.4, 0.38, 0.72], "floe_length_m": 1.5})
        self.rerun()
        self.assertEqual(self.row("0.075")[1:4], ["D/80, 14.75 D", "3 (3 by cracks)", "0.975, 0.988, 1.79"])
        self.assertEqual(self.row("0.1")[3], "1, 0.95, 1.8")

    def test_the_separation_pairs_give_the_opening_at_the_first_fracture_of_the_run_with_the_model(self):
        # A floe of 10 x 2 particles, dx = 0.1 m, from x = 0: with the model it parted at 0.5 m
        # (1.25 D) and opened 3 dx with a fluid particle inside; without it the same place opened
        # 0.5 dx at the top row and 0.1 dx at the bottom, and no fluid came in.
        def run(name, shift_bottom, shift_top, fluid_x, summary, events):
            folder = os.path.join(self.runs, name)
            os.makedirs(os.path.join(folder, "snapshots"))
            with open(os.path.join(folder, "case.yaml"), "w") as f:
                f.write("units: {D: 0.4}\nfluid: {dx: 0.1}\nice:\n  floe: {left_edge: 0 D}\n")
            with open(os.path.join(folder, "summary.json"), "w") as f:
                json.dump(dict({"status": "completed", "depth_m": 0.4, "t_end_nd": 28.0}, **summary), f)
            if events:
                with open(os.path.join(folder, "fracture_events.csv"), "w") as f:
                    f.write("t_s,t_nd,x_m,along_m,along_over_D\n1.0,1.58,0.5,0.5,1.25\n")
            gx, gy = np.meshgrid(0.05 + 0.1 * np.arange(10), [0.05, 0.15])
            x0, y0 = gx.ravel(), gy.ravel()
            shift = np.where(y0 > 0.1, shift_top, shift_bottom) * (x0 > 0.5)
            for k, (t, dxs) in enumerate(((0.0, 0.0 * shift), ((0.4 / 9.81) ** 0.5, shift))):  # t = 1 sqrt(D/g)
                with h5py.File(os.path.join(folder, "snapshots", f"ice_{k:06d}.h5"), "w") as h:
                    h.attrs["time"] = t
                    h["id"], h["x"], h["y"] = np.arange(x0.size), x0 + dxs, y0
                    h["plastic_strain"] = np.zeros(x0.size)
                with h5py.File(os.path.join(folder, "snapshots", f"fluid_{k:06d}.h5"), "w") as h:
                    h.attrs["time"] = t
                    h["x"], h["y"] = np.asarray([fluid_x if k else 5.0]), np.asarray([0.05])
        run("solitary_h030", 0.3, 0.3, 0.65, {"pieces": 2, "fracture_length_over_D": 1.25}, True)
        run("solitary_h030_no_separation", 0.01, 0.05, 0.5, {"pieces": 1}, False)
        self.rerun()
        self.assertEqual(self.row("solitary_h030", separation=True)[1:8],
                         ["yes", "2", "1.25", "1", "3.00", "3.00", "1"])
        self.assertEqual(self.row("solitary_h030_no_separation", separation=True)[1:8],
                         ["no", "1", "1.25", "1", "0.10", "0.50", "0"])
        # The paper's pair, case B, is listed whether or not it was run.
        self.assertEqual(self.row("case_b_no_separation", separation=True)[1:3], ["no", "1"])
        self.assertEqual(self.row("case_b", separation=True)[1], "yes")

    def test_the_incident_wave_before_the_yield_from_the_two_probes(self):
        # D = 9.81 m: sqrt(D/g) = 1 s. Incident height 0.9 H, reflection 0.2 until the yield at
        # t = 60; after it a much larger wave, which must not count.
        d, h, period = 9.81, 0.1 * 9.81, 6.0
        omega = 2 * np.pi / period
        k = waves.wavenumber(omega, d, 9.81)
        run = os.path.join(self.runs, "case_b_surface_strength")
        os.makedirs(run)
        with open(os.path.join(run, "case.yaml"), "w") as f:
            f.write("units: {D: 9.81}\nfluid:\n  dx: 0.0125 D\n  tank: {length: 21 D}\n  wavemaker: {type: regular, "
                    "height: 0.1 D, period: 6 sqrt(D/g), ramp_periods: 2, start_time: 5 sqrt(D/g)}\n"
                    "  probes: [4 D, 7.5 D]\n")
        with open(os.path.join(run, "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": d, "fracture_length_over_D": None, "pieces": 1,
                       "t_end_nd": 80.0}, f)
        t = np.arange(0.0, 80.0, 0.02)
        amp = np.where(t < 60.0, 0.45 * h, 2.0 * h)
        eta = [amp * np.cos(omega * t - k * x) + 0.2 * amp * np.cos(omega * t + k * x) for x in (4 * d, 7.5 * d)]
        with open(os.path.join(run, "timeseries.csv"), "w") as f:
            f.write("t_s,max_plastic_strain,ice_max_principal_stress_along_m,fluid_eta_0_m,fluid_eta_1_m\n")
            for r in zip(t, np.where(t < 60.0, 0.0, 0.2), np.full_like(t, 3.0), *eta):
                f.write(",".join(repr(float(v)) for v in r) + "\n")
        out = os.path.join(self.runs, "validation.md")
        subprocess.run([sys.executable, REPORT, *FAST, self.runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            self.text = f.read()
        start = 5 + 12 + 7.5 * d / waves.group_velocity(omega, d, 9.81)
        periods = int((60.0 - start) // period)
        self.assertEqual(self.row("case_b_surface_strength")[12],
                         f"0.900 (0.900-0.900), 0.200; {periods} from {start:.3g}")
        self.assertEqual(self.row("case_a")[12], "-")  # no probes in its case

    def test_run_in_progress_and_runs_missing(self):
        self.assertRegex(self.row("case_b")[-1],
                         r"^in progress \(\d{4}-\d\d-\d\d\): t = 9.9 sqrt\(D/g\), macro step 200")
        self.assertEqual(self.row("case_a_no_treatment")[-1], "not run")

    def test_a_run_that_ended_unbroken_says_how_far_it_got(self):
        r = self.row("case_b_no_separation")
        self.assertEqual(r[3], "-")
        self.assertEqual(r[-1], "completed to t = 58 sqrt(D/g), no piece boundary")

    def test_a_variant_is_compared_with_its_base_cases_experiment_and_the_papers_run(self):
        v = os.path.join(self.runs, "case_b_surface_strength")
        os.makedirs(v)
        with open(os.path.join(v, "summary.json"), "w") as f:
            json.dump({"status": "stopped", "depth_m": 0.4, "fracture_length_over_D": 0.9, "pieces": 2,
                       "fracture_events": [{"t_s": 7.0, "x_m": 3.56}]}, f)
        out = os.path.join(self.runs, "variant.md")
        subprocess.run([sys.executable, REPORT, *FAST, self.runs, "--out", out], check=True, capture_output=True)
        with open(out) as f:
            self.text = f.read()
        r = self.row("case_b_surface_strength")
        # The paper's case B is the run this variant models: 0.9 against its 0.9125.
        self.assertEqual(r[3:8], ["0.9", "0.875", "2.9%", "0.9125", "1.4%"])
        self.assertEqual(self.row("case_b_no_separation")[6:8], ["-", "-"])  # the paper gives no value
        self.assertIn("_surface_strength: ice.material.flexural_strength_at=surface", self.text)


def tables(text):
    """The report without its first paragraph and its Runs section (which name the sources)."""
    body = text.split("## Fracture length", 1)[1]
    return body.split("## Runs", 1)[0]


class Archive(SyntheticRuns):
    """--archive keeps each run's digest, and the report is written from the most advanced one."""

    def report(self, *args):
        out = os.path.join(self.runs, "again.md")
        r = subprocess.run([sys.executable, REPORT, *FAST, *args, "--out", out], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            return f.read()

    def setUp(self):
        super().setUp()
        self.archive = os.path.join(self.runs, "archive")
        self.archived_text = self.report(self.runs, "--archive", self.archive)

    def write_progress(self, runs, name, t):
        os.makedirs(os.path.join(runs, name), exist_ok=True)
        with open(os.path.join(runs, name, "timeseries.csv"), "w") as f:
            f.write(f"t_s,t_nd,macro_step,max_plastic_strain\n1.0,{t},300,0.05\n")

    def test_the_archive_alone_gives_the_same_tables_once_the_folders_are_gone(self):
        self.assertEqual(sorted(os.listdir(self.archive)),
                         ["case_a.json", "case_b.json", "case_b_no_separation.json"])
        self.assertEqual(tables(self.report("--archive", self.archive)), tables(self.archived_text))
        self.assertEqual(tables(self.archived_text), tables(self.text))

    def test_digests_and_the_report_name_runs_not_folders(self):
        for name in os.listdir(self.archive):
            with open(os.path.join(self.archive, name)) as f:
                self.assertNotIn(self.runs, f.read(), name)
        self.assertNotIn(self.runs, self.archived_text)
        self.assertIn("Generated by `tools/validation_report.py RUNS_DIR --archive ARCHIVE`", self.archived_text)
        self.assertRegex(self.archived_text, r"\n\| case_a \| [^|]+ cores\) \| - \| \d{4}-\d\d-\d\d \| [^|]+ \|\n")

    def test_an_archived_digest_loses_the_folder_older_digests_kept(self):
        path = os.path.join(self.archive, "case_b_no_separation.json")
        with open(path) as f:
            d = json.load(f)
        d["folder"] = "/somewhere/runs/case_b_no_separation"
        with open(path, "w") as f:
            json.dump(d, f)
        self.assertNotIn("/somewhere", self.report("--archive", self.archive))
        os.makedirs(os.path.join(self.runs, "again", "case_b_no_separation"))
        with open(os.path.join(self.runs, "again", "case_b_no_separation", "summary.json"), "w") as f:
            json.dump({"status": "completed", "depth_m": 0.4, "pieces": 1, "t_end_nd": 59.0}, f)
        self.report(os.path.join(self.runs, "again"), "--archive", self.archive)
        with open(path) as f:
            self.assertNotIn("folder", json.load(f))

    def test_a_finished_run_is_not_replaced_by_a_newer_one_in_progress(self):
        later = os.path.join(self.runs, "later")
        self.write_progress(later, "case_a", 12.0)
        text = self.report(later, "--archive", self.archive)
        self.assertIn("| case_a | D/80 | 18 D | 1.7 |", text)
        with open(os.path.join(self.archive, "case_a.json")) as f:
            self.assertEqual(json.load(f)["summary"]["status"], "completed")

    def test_a_run_in_progress_that_got_further_replaces_the_archived_one(self):
        later = os.path.join(self.runs, "later")
        self.write_progress(later, "case_b", 12.0)
        text = self.report(later, "--archive", self.archive)
        self.assertIn("t = 12 sqrt(D/g), macro step 300", text)
        self.write_progress(later, "case_b", 4.0)  # a rerun not as far along: the archive keeps t = 12
        self.assertIn("t = 12 sqrt(D/g), macro step 300", self.report(later, "--archive", self.archive))

    def test_an_interrupted_run_gives_way_to_a_rerun_that_got_further(self):
        first = os.path.join(self.runs, "first")
        os.makedirs(os.path.join(first, "case_b"))
        with open(os.path.join(first, "case_b", "summary.json"), "w") as f:
            json.dump({"status": "interrupted", "depth_m": 0.4, "fracture_length_over_D": None,
                       "pieces": 1, "t_end_nd": 30.7}, f)
        self.assertIn("interrupted to t = 30.7", self.report(first, "--archive", self.archive))
        later = os.path.join(self.runs, "later")
        self.write_progress(later, "case_b", 35.0)
        self.assertIn("t = 35 sqrt(D/g), macro step 300", self.report(later, "--archive", self.archive))

    def tank_run(self, runs, name, tank, started, t, finished=False, broken_when_interrupted=False):
        """RUNS/NAME in a tank of TANK D, started by the runner at STARTED, at t / sqrt(D/g)
        (finished, or interrupted after the floe broke, or neither)."""
        self.write_progress(runs, name, t)
        with open(os.path.join(runs, name, "case.yaml"), "w") as f:
            f.write(f"units: {{D: 0.4}}\nfluid: {{dx: 0.0125 D, tank: {{length: {tank} D}}}}\n")
        if started:
            with open(os.path.join(runs, name + ".started"), "w") as f:
                f.write(started + "\n")
        summary = os.path.join(runs, name, "summary.json")
        if finished:
            with open(summary, "w") as f:
                json.dump({"status": "completed", "depth_m": 0.4, "fracture_length_over_D": 1.6, "pieces": 2,
                           "t_end_nd": t}, f)
        elif broken_when_interrupted:
            with open(summary, "w") as f:
                json.dump({"status": "interrupted", "depth_m": 0.4, "fracture_length_over_D": 1.5, "pieces": 2,
                           "t_end_nd": t}, f)
        elif os.path.exists(summary):
            os.remove(summary)

    def test_a_run_from_another_tank_replaces_a_finished_one_once_it_is_finished(self):
        # The archive holds case_a finished in an 18 D tank, from a folder with no .started.
        later = os.path.join(self.runs, "later")
        self.tank_run(later, "case_a", 14, "2026-12-19T08:00:00Z", 50.0)  # further along, not finished
        self.assertIn("| case_a | D/80 | 18 D | 1.7 |", self.report(later, "--archive", self.archive))
        self.tank_run(later, "case_a", 14, "2026-12-19T08:00:00Z", 30.0, finished=True)
        self.assertIn("| case_a | D/80 | 14 D | 1.6 |", self.report(later, "--archive", self.archive))
        with open(os.path.join(self.archive, "case_a.json")) as f:
            self.assertEqual(json.load(f)["tank_over_D"], 14.0)
        # Both finished: the newer run, in whatever order the folders come.
        for order in ((self.runs, later), (later, self.runs)):
            self.assertIn("| case_a | D/80 | 14 D | 1.6 |", self.report(*order, "--archive", self.archive))

    def test_of_two_unfinished_runs_from_two_tanks_the_newer_stands(self):
        old, new = os.path.join(self.runs, "old"), os.path.join(self.runs, "new")
        self.tank_run(old, "case_b", 21, "2026-12-10T08:00:00Z", 50.0)
        self.assertIn("t = 50 sqrt(D/g)", self.report(old, "--archive", self.archive))
        self.tank_run(new, "case_b", 14, "2026-12-19T08:00:00Z", 10.0)  # not as far, but the newer
        for order in ((old, new), (new, old)):
            text = self.report(*order, "--archive", self.archive)
            self.assertIn("t = 10 sqrt(D/g)", text)
            self.assertRegex(text, r"\n\| case_b \| [^|]+ \| 2026-12-19T08:00:00Z \|")
        # Within one tank the simulated time decides again: the new tank's run at t = 4 does not
        # replace its own t = 10.
        self.tank_run(new, "case_b", 14, "2026-12-19T09:00:00Z", 4.0)
        self.assertIn("t = 10 sqrt(D/g)", self.report(new, "--archive", self.archive))

    def test_a_broken_floe_stands_until_the_run_at_another_resolution_has_its_answer(self):
        # Case A at D/60 was interrupted after it broke the floe; its D/80 run just started must
        # not replace it (it did: the newer of two unfinished runs stood).
        old, new = os.path.join(self.runs, "old"), os.path.join(self.runs, "new")
        self.tank_run(old, "case_b", 21, "2026-12-10T08:00:00Z", 37.0, broken_when_interrupted=True)
        self.tank_run(new, "case_b", 14, "2026-12-19T08:00:00Z", 0.2)
        for order in ((old, new), (new, old)):
            self.assertIn("| case_b | D/80 | 21 D | 1.5 |", self.report(*order, "--archive", self.archive))
        self.tank_run(new, "case_b", 14, "2026-12-19T08:00:00Z", 40.0, broken_when_interrupted=True)
        self.assertIn("| case_b | D/80 | 14 D | 1.5 |", self.report(new, "--archive", self.archive))

    def test_a_damaged_digest_is_named(self):
        with open(os.path.join(self.archive, "case_a.json"), "w") as f:
            f.write("{not json")
        r = subprocess.run([sys.executable, REPORT, *FAST, "--archive", self.archive, "--out", os.devnull],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("case_a.json: not a digest", r.stderr)


class IceStressProfile(SyntheticRuns):
    """tools/research.py ice_stress_profile on the same synthetic run."""

    def test_largest_bending_stress_and_where(self):
        out = subprocess.run([sys.executable, os.path.join(TOOLS, "research.py"), "ice_stress_profile",
                              os.path.join(self.runs, "case_a"), "--to", "3", "--bin", "0.4"],
                             check=True, capture_output=True, text=True).stdout.splitlines()
        self.assertEqual(len(out), 2, out)  # the header and the t = 2.48 snapshot only
        fields = out[1].split()
        # |sxx| = 30 kPa at x = 3.8 m: 0.6 m = 1.5 D from the edge, the lower particle (y = 0)
        self.assertEqual(fields[:5], ["2.48", "30.0", "1.50", "bot", "0.09"])
        # bins of 0.4 D: 0 D holds 1 kPa, 0.75 D 20, 1.5 D 30, 1.75 D 5, 3.75 D 0
        self.assertEqual(fields[6:], ["1", "20", "0", "30", "5", "0", "0", "0", "0", "0"])

    def test_a_folder_without_a_case_is_refused_by_name(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "research.py"), "ice_stress_profile", self.runs],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("case.yaml has no units: D", r.stderr)


if __name__ == "__main__":
    unittest.main()
