#!/usr/bin/python3
"""floe_post.cracks (tools/research.py crack_opening) on synthetic snapshots: a floe cut at one place and pulled apart, with
a fluid particle in the gap; a hinge that opens at the top only; the place from
fracture_events.csv; bad folders refused by name. Run with PYTHONPATH=tools and Debian's /usr/bin/python3."""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

from floe_post import cracks as crack_opening

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = [sys.executable, os.path.join(HERE, "..", "..", "tools", "research.py"), "crack_opening"]

DX = 0.1  # D = 1 m; a floe of 10 x 3 particles from x = 0 to 1 m


def write_snapshot(folder, k, t, ix, iy, fx, fy, shuffle=False):
    ids = np.arange(ix.size)
    if shuffle:  # snapshots need not keep the particles in id order
        ids = ids[::-1]
        ix, iy = ix[::-1], iy[::-1]
    with h5py.File(os.path.join(folder, f"ice_{k:06d}.h5"), "w") as h:
        h.attrs["time"] = t
        h["id"], h["x"], h["y"] = ids, ix, iy
    with h5py.File(os.path.join(folder, f"fluid_{k:06d}.h5"), "w") as h:
        h.attrs["time"] = t
        h["x"], h["y"] = np.asarray(fx, float), np.asarray(fy, float)


class CrackOpening(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        run = self.run = self.tmp.name
        with open(os.path.join(run, "case.yaml"), "w") as f:
            f.write("units: {D: 1.0, g: 1.0}\nfluid: {dx: 0.1 D}\nice:\n  floe: {left_edge: 0 D}\n")
        snaps = os.path.join(run, "snapshots")
        os.makedirs(snaps)
        gx, gy = np.meshgrid(0.05 + DX * np.arange(10), 0.05 + DX * np.arange(3))
        x0, y0 = gx.ravel(), gy.ravel()
        write_snapshot(snaps, 0, 0.0, x0, y0, [2.0], [2.0])
        # Cut at 0.5 m and the right part pulled 3 dx away; a fluid particle in the gap, one far.
        right = x0 > 0.5
        write_snapshot(snaps, 1, 1.0, x0 + 3 * DX * right, y0, [0.65, 2.0], [0.15, 2.0], shuffle=True)
        # A hinge at the bottom: the right part turned 0.2 rad about (0.5, 0); the bottom row's
        # gap opens less than the top row's.
        c, s = np.cos(-0.2), np.sin(-0.2)
        rx, ry = x0 - 0.5, y0
        hx = np.where(right, 0.5 + c * rx - s * ry, x0)
        hy = np.where(right, s * rx + c * ry, y0)
        write_snapshot(snaps, 2, 2.0, hx, hy, [2.0], [2.0])

    def tearDown(self):
        self.tmp.cleanup()

    def test_a_cut_pulled_apart_opens_through_the_thickness_with_water_in_it(self):
        place, what, dx, rows = crack_opening.opening_series(self.run, 0.5)
        self.assertEqual((place, what, dx), (0.5, "given", DX))
        self.assertEqual([r[0] for r in rows], [0.0, 1.0, 2.0])
        t, lo, hi, wet = rows[0]
        self.assertAlmostEqual(lo, 0.0, places=12)
        self.assertAlmostEqual(hi, 0.0, places=12)
        self.assertEqual(wet, 0)
        t, lo, hi, wet = rows[1]
        self.assertAlmostEqual(lo, 3 * DX, places=12)
        self.assertAlmostEqual(hi, 3 * DX, places=12)
        self.assertEqual(wet, 1)

    def test_a_hinge_opens_at_the_top_more_than_at_the_bottom(self):
        _, _, _, rows = crack_opening.opening_series(self.run, 0.5)
        self.assertEqual(crack_opening.opening_series(self.run, 0.5, last_only=True)[3], rows[-1:])
        _, lo, hi, _ = rows[2]
        # Row y = 0.05 and 0.25 m: the pair (0.45, 0.55) turned 0.2 rad about (0.5, 0).
        def gap(y):
            c, s = np.cos(-0.2), np.sin(-0.2)
            jx, jy = 0.5 + c * 0.05 - s * y, s * 0.05 + c * y
            return np.hypot(jx - 0.45, jy - y) - DX
        self.assertAlmostEqual(lo, gap(0.05), places=12)
        self.assertAlmostEqual(hi, gap(0.25), places=12)
        self.assertLess(lo, hi)

    def test_each_row_is_its_own_even_where_the_hinge_is_at_the_top(self):
        # Rows at y = 0.05, 0.15, 0.25 m: turned about the top (0.5, 0.3), the bottom opens most
        # and the top row least; a bottom-up key rounding half-integers would merge two rows.
        snaps = os.path.join(self.run, "snapshots")
        for k in (1, 2):
            os.remove(os.path.join(snaps, f"ice_{k:06d}.h5"))
            os.remove(os.path.join(snaps, f"fluid_{k:06d}.h5"))
        gx, gy = np.meshgrid(0.05 + DX * np.arange(10), 0.05 + DX * np.arange(3))
        x0, y0 = gx.ravel(), gy.ravel()
        c, s = np.cos(0.2), np.sin(0.2)
        rx, ry = x0 - 0.5, y0 - 0.3
        right = x0 > 0.5
        write_snapshot(snaps, 1, 1.0, np.where(right, 0.5 + c * rx - s * ry, x0),
                       np.where(right, 0.3 + s * rx + c * ry, y0), [2.0], [2.0])
        _, _, _, rows = crack_opening.opening_series(self.run, 0.5)

        def gap(y):  # the pair (0.45, 0.55) in the row at y
            jx, jy = 0.5 + c * 0.05 - s * (y - 0.3), 0.3 + s * 0.05 + c * (y - 0.3)
            return np.hypot(jx - 0.45, jy - y) - DX
        _, lo, hi, _ = rows[1]
        self.assertAlmostEqual(lo, gap(0.25), places=12)
        self.assertAlmostEqual(hi, gap(0.05), places=12)

    def test_without_a_fluid_snapshot_the_water_is_unknown_not_zero(self):
        os.remove(os.path.join(self.run, "snapshots", "fluid_000001.h5"))
        _, _, _, rows = crack_opening.opening_series(self.run, 0.5)
        self.assertIsNone(rows[1][3])
        self.assertEqual(rows[2][3], 0)

    def test_a_fluid_snapshot_of_another_time_is_refused(self):
        snaps = os.path.join(self.run, "snapshots")
        with h5py.File(os.path.join(snaps, "fluid_000001.h5"), "r+") as h:
            h.attrs["time"] = 1.0 + 1e-12  # the solvers' clocks: the same time to round-off
        self.assertEqual(crack_opening.opening_series(self.run, 0.5)[3][1][3], 1)
        with h5py.File(os.path.join(snaps, "fluid_000001.h5"), "r+") as h:
            h.attrs["time"] = 1.5
        r = subprocess.run([*TOOL, self.run, "--at", "0.5"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("fluid_000001.h5 is at t = 1.5 s, its ice snapshot at 1.0 s", r.stderr)

    def test_the_place_comes_from_the_first_fracture_event(self):
        with open(os.path.join(self.run, "fracture_events.csv"), "w") as f:
            f.write("t_s,t_nd,x_m,along_m,along_over_D\n1.0,1.0,0.52,0.52,0.52\n1.5,1.5,0.8,0.8,0.8\n")
        r = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("crack at 0.52 D from the up-wave edge (first fracture event)", r.stdout)
        last = r.stdout.splitlines()[-2].split()  # t = 1: 300 mm, 3 dx, one fluid particle
        self.assertEqual(last[0], "1.000")
        self.assertEqual(last[1:3], ["300.00", "(3.00)"])
        self.assertEqual(last[-1], "1")

    def test_bad_folders_and_places_are_refused_by_name(self):
        r = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no fracture event and no breaking point; give the place with --at", r.stderr)
        r = subprocess.run([*TOOL, self.run, "--at", "3"], capture_output=True, text=True)
        self.assertIn("no ice particles on both sides of 3 D", r.stderr)
        empty = os.path.join(self.run, "empty")
        os.makedirs(os.path.join(empty, "snapshots"))
        with open(os.path.join(empty, "case.yaml"), "w") as f:
            f.write("units: {D: 1.0}\nfluid: {dx: 0.1 D}\nice:\n  floe: {left_edge: 0 D}\n")
        r = subprocess.run([*TOOL, empty, "--at", "0.5"], capture_output=True, text=True)
        self.assertIn("has no ice_*.h5 snapshots", r.stderr)
        r = subprocess.run([*TOOL, self.run, "--at", "0.5", "--every", "0"],
                           capture_output=True, text=True)
        self.assertIn("--every 0: expected a whole number of at least 1", r.stderr)


if __name__ == "__main__":
    unittest.main()
