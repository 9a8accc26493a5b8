#!/usr/bin/python3
"""floe_post.research.focused_tank_geometry: the ideal group crests at A_f at the focus; away from the ramp
and the floe's reflection the field depends on x - x_f and t - t_f alone, so a shorter tank
gives the same group; a focus too soon after the ramp lacks its slow components; the piston
sends the floe's reflection back with the phase of its round trip; bad geometries are named.
Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import copy
import math
import os
import subprocess
import sys
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CASE = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "paper", "focused_a010.yaml")
from floe_post.research import focused_tank_geometry as ftg  # noqa: E402


class FocusedTankGeometry(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.case = ftg.case_from_yaml(CASE)
        cls.group = ftg.Group(cls.case, modes=10)
        cls.D = cls.case["D"]
        cls.unit = math.sqrt(cls.D / cls.case["g"])

    def geometry(self, text):
        return ftg.parse_geometry(text, self.case)

    def without_reflection(self):
        """The test's group with a floe that reflects nothing."""
        silent = copy.copy(self.group)
        silent.R = np.zeros_like(self.group.R)
        return silent

    def test_reads_the_paper_geometry(self):
        g = self.case["geometry"]
        self.assertAlmostEqual(g["left_edge"], 23.125 * self.D)
        self.assertAlmostEqual(g["x_focus"], 25.0 * self.D)
        self.assertAlmostEqual(g["t_focus"], 95.0 * self.unit)
        self.assertEqual(g["ramp_periods"], 3.0)

    def test_the_ideal_group_crests_at_its_amplitude_at_the_focus_only(self):
        g = self.case["geometry"]
        s = np.linspace(-1.5, 1.5, 301) * self.D
        at_focus = self.group.field(s, 0.0, g, ramp=False, reflection=False)
        self.assertAlmostEqual(float(at_focus[150]), self.case["A_f"], places=12)
        self.assertLess(float(np.abs(np.delete(at_focus, 150)).max()), self.case["A_f"])
        later = self.group.field(s, 10.0 * self.unit, g, ramp=False, reflection=False)
        self.assertLess(float(np.abs(later).max()), 0.6 * self.case["A_f"])

    def test_a_shorter_tank_makes_the_same_group_without_ramp_and_reflection(self):
        # A generation window long after the ramp: the slowest component (0.35 D per sqrt(D/g))
        # left the paddle 33 - 7.75 / 0.35 = 11 sqrt(D/g) after its start, past a 1-period ramp.
        near = self.geometry("left_edge=4 x_focus=5.875 t_focus=33 ramp_periods=1")
        dev, ideal = ftg.deviation(self.case, self.without_reflection(), near, self.case["geometry"],
                                   -6 * self.unit, 2 * self.unit, steps=41)
        self.assertLess(ideal, 1e-3)
        self.assertLess(dev, 0.03)  # the paper's own 3-period ramp leaves out 1.6% (its row of the table)

    def test_a_focus_too_soon_after_the_ramp_lacks_the_slow_components(self):
        soon = self.geometry("left_edge=8 x_focus=10 t_focus=41 ramp_periods=3")
        late = self.geometry("left_edge=8 x_focus=10 t_focus=60 ramp_periods=3")
        silent = self.without_reflection()
        _, soon_dev = ftg.deviation(self.case, silent, soon, soon, -9 * self.unit, 2 * self.unit, steps=41)
        _, late_dev = ftg.deviation(self.case, silent, late, late, -9 * self.unit, 2 * self.unit, steps=41)
        self.assertGreater(soon_dev, 0.1)
        self.assertLess(late_dev, 0.01)

    def test_the_piston_returns_the_reflection_with_its_round_trip_phase(self):
        # One component long after both have arrived: the two right-going waves sum to one of
        # height a |1 + R e^{2 i k e}|.
        g = self.geometry("left_edge=3 x_focus=4 t_focus=200 ramp_periods=1")
        i = 14
        a, k, R = self.group.spec.amplitude.real[i], self.group.spec.k[i], self.group.R[i]
        one = self.group.only(i)
        period = 2 * math.pi / one.spec.omega[0]
        peak = max(float(one.field(np.array([0.0]), tau, g)[0]) for tau in np.linspace(0.0, period, 400))
        self.assertGreater(abs(R), 0.2)
        self.assertAlmostEqual(peak, a * abs(1 + R * np.exp(2j * k * g["left_edge"])), delta=2e-4 * a)

    def test_a_focus_moved_along_the_floe_counts(self):
        # The same tank with the focus at the floe's up-wave edge instead of its middle: the same
        # group relative to the focus, but another one at each point of the floe.
        middle = self.geometry("left_edge=8 x_focus=9.875 t_focus=60 ramp_periods=1")
        edge = self.geometry("left_edge=8 x_focus=8 t_focus=60 ramp_periods=1")
        dev, _ = ftg.deviation(self.case, self.group, edge, middle, -3 * self.unit, 2 * self.unit, steps=21)
        self.assertGreater(dev, 0.5)

    def test_the_ramp_is_the_pistons(self):
        # focused_wave.cpp: a cosine ramp over ramp_periods periods of the band's centre.
        length = 3 * 2.0 / (0.6 + 1.2)
        self.assertAlmostEqual(float(self.group.ramp(np.array(0.5 * length), 3)), 0.5, places=12)
        self.assertEqual(float(self.group.ramp(np.array(length), 3)), 1.0)
        self.assertEqual(float(self.group.ramp(np.array(0.0), 3)), 0.0)
        self.assertEqual(float(self.group.ramp(np.array(0.1), 0)), 1.0)  # no ramp: a step

    def test_the_reflection_comes_back_only_after_its_round_trip(self):
        g = self.geometry("left_edge=8 x_focus=9.875 t_focus=41 ramp_periods=1")
        s = np.linspace(-1.875, 1.875, 31) * self.D
        # 16 sqrt(D/g) after the paddle's start: the fast components have reached the floe, none
        # of their reflections (2 x 8 D more, at 0.744 D per sqrt(D/g) at most) has come back.
        tau = (16.0 - 41.0) * self.unit
        with_r = self.group.field(s, tau, g)
        self.assertGreater(float(np.abs(with_r).max()), 1e-3 * self.case["A_f"])
        np.testing.assert_array_equal(with_r, self.group.field(s, tau, g, reflection=False))
        # Long after, it is there.
        late = (200.0 - 41.0) * self.unit
        self.assertGreater(float(np.abs(self.group.field(s, late, g) - self.group.field(s, late, g, reflection=False)).max()),
                           0.01 * self.case["A_f"])

    def test_bad_geometries_are_named(self):
        for text, words in (("left_edge=4 t_f=33", "t_f=33"), ("x_focus=abc", "not a number"),
                            ("left_edge=-1", "finite positive"), ("left_edge=4 x_focus=9", "off the floe"),
                            ("t_focus=nan", "finite positive"), ("ramp_periods=inf", "finite value >= 0"),
                            ("t_focus=30 t_focus=33", "t_focus given twice")):
            with self.assertRaises(ValueError) as e:
                self.geometry(text)
            self.assertIn(words, str(e.exception))
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "research.py"), "focused_tank_geometry", CASE,
                            "--geometry", "x_focus=40"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("focused_tank_geometry: --geometry: the focus 40 D lies off the floe", r.stderr)

    def test_prints_the_case_files_own_tank_first_at_no_difference(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "research.py"), "focused_tank_geometry", CASE,
                            "--geometry", "left_edge=4 x_focus=5.875 t_focus=33 ramp_periods=1"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = [line.split("|") for line in r.stdout.splitlines()[2:]]
        self.assertEqual(len(rows), 2)
        self.assertEqual(float(rows[0][0]), 23.125)
        self.assertEqual(float(rows[0][5]), 0.0)
        self.assertLess(float(rows[1][5]), 0.05)


if __name__ == "__main__":
    unittest.main()
