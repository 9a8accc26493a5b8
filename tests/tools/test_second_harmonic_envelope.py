#!/usr/bin/python3
"""floe_post.research.second_harmonic_envelope: the free beam meets its equation and free ends; a soft floe
follows the Stokes wave with the wave's curvature and fibre stress; the plate answers in the
elevation's phase; the Stokes wave alone bends a floe symmetrically and the free harmonic does
not; the harmonics' numbers are Stokes's and the dispersion relation's; bad options are named.
Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import math
import os
import subprocess
import sys
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CASES = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "paper")
from floe_post import plate as hydroelastic_floe  # noqa: E402
from floe_post import waves  # noqa: E402
from floe_post.research import second_harmonic_envelope as she  # noqa: E402

G = 9.81


class SecondHarmonicEnvelope(unittest.TestCase):
    def setUp(self):
        self.case_b = hydroelastic_floe.case_from_yaml(os.path.join(CASES, "case_b.yaml"))

    def test_wavenumber_and_stokes_ratio(self):
        for omega, h in ((2.0, 0.4), (6.0, 0.4), (20.0, 0.4), (1.0, 5.0)):
            k = waves.wavenumber(omega, h, G)
            self.assertAlmostEqual(G * k * math.tanh(k * h) / omega**2, 1.0, places=12)
        # Deep water: a_2 = k a^2 / 2.
        self.assertAlmostEqual(waves.stokes_bound_ratio(2.0, 0.01, 50.0), 2.0 * 0.01 / 2.0, places=12)
        # Case B: its bound a_2 / a = 0.071 and its 6.56 D beat.
        wave = she.components(self.case_b)
        self.assertAlmostEqual(wave["bound_ratio"], 0.0712, places=4)
        self.assertAlmostEqual(wave["beat_length"] / self.case_b["D"], 6.56, places=2)

    def test_free_beam_meets_its_equation_and_free_ends(self):
        L, EI, m, kappa, omega = 0.8, 13.9, 17.8, 6.0, 4.0
        x = np.linspace(0.0, L, 801)
        c = she.free_beam_curvature(L, EI, m, kappa, omega, x, G)
        dx = x[1] - x[0]
        d4 = (c[4:] - 4 * c[3:-1] + 6 * c[2:-2] - 4 * c[1:-3] + c[:-4]) / dx**4
        spring = 1000.0 * G - m * omega**2
        # The curvature obeys the beam equation differentiated twice.
        lhs = EI * d4 + spring * c[2:-2]
        rhs = 1000.0 * G * (1j * kappa) ** 2 * np.exp(1j * kappa * x[2:-2])
        self.assertLess(np.abs(lhs - rhs).max(), 1e-4 * np.abs(rhs).max())
        scale = np.abs(c).max()
        self.assertLess(abs(c[0]) + abs(c[-1]), 1e-10 * scale)  # no moment at the ends
        slope = np.gradient(c, dx, edge_order=2)
        self.assertLess(abs(slope[0]) + abs(slope[-1]), 2e-3 * scale / L)  # no shear

    def test_a_soft_beam_follows_the_wave(self):
        L, EI, m, kappa, omega = 20.0, 1e-6, 5.0, 3.0, 5.0
        c = she.free_beam_curvature(L, EI, m, kappa, omega, np.array([L / 2]), G)[0]
        heave = 1.0 / (1.0 - m * omega**2 / (1000.0 * G))
        self.assertAlmostEqual(abs(c) / (kappa**2 * heave), 1.0, places=6)

    def soft_floe(self, E=1e4, rho_i=890.0, A=0.02):
        """A long, soft floe on case B's water and wave: it follows the waves it is given."""
        return dict(self.case_b, L=10.0, E=E, rho_i=rho_i, A=A)

    def test_a_soft_floe_in_the_stokes_wave_has_the_waves_curvature_and_fibre_stress(self):
        # Away from the ends the beam follows its load: curvature -k^2 a h1 cos(theta)
        # - (2k)^2 a_2 h2 cos(2 theta), theta = k x - w t, h_n = 1 / (1 - m (n w)^2 / rho g),
        # so the largest top-fibre tension is E' th / 2 max_theta of minus that.
        case = self.soft_floe()
        wave = she.components(case)
        k, w, a, th = wave["k"], case["omega"], case["A"], case["th"]
        m = case["rho_i"] * th
        h1, h2 = (1.0 / (1.0 - m * (n * w) ** 2 / (1000.0 * G)) for n in (1, 2))
        a2 = a * waves.stokes_bound_ratio(k, a, case["h"])
        theta = np.linspace(0, 2 * math.pi, 20001)
        hog = (k**2 * a * h1 * np.cos(theta) + 4 * k**2 * a2 * h2 * np.cos(2 * theta)).max()
        sag = (-k**2 * a * h1 * np.cos(theta) - 4 * k**2 * a2 * h2 * np.cos(2 * theta)).max()
        fibre = case["E"] / (1 - case["nu"] ** 2) * th / 2
        x, top, bottom = she.Envelope(case, "beam").tension(0.0, 0.0)
        inner = (x > 3.0) & (x < 7.0)
        np.testing.assert_allclose(top[inner], fibre * hog, rtol=2e-3)
        np.testing.assert_allclose(bottom[inner], fibre * sag, rtol=2e-3)
        self.assertGreater(hog / sag, 1.2, "the sharper crest hogs more than the flat trough sags")

    def test_the_plate_answers_a_free_wave_in_the_elevations_phase(self):
        # A vanishing plate is the water's surface: its curvature is -k^2 e^{i k x}, in the phase
        # of the elevation that the bound harmonic's beam is given.
        case = dict(self.soft_floe(E=100.0, rho_i=0.1), L=4.0)
        x = np.linspace(0.0, case["L"], 9)[1:-1]  # the free ends carry no moment
        for omega in (case["omega"], 2 * case["omega"]):
            k = waves.wavenumber(omega, case["h"], G)
            np.testing.assert_allclose(she.plate_curvature(case, omega, x), -k**2 * np.exp(1j * k * x),
                                       rtol=1e-3, atol=1e-3 * k**2)

    def test_stokes_wave_alone_bends_the_floe_symmetrically(self):
        # On the beam to the time sampling; the plate reflects 0.7% of case B's wave, so nearly.
        for model, tolerance in (("beam", 1e-4), ("hydroelastic", 5e-3)):
            x, top, bottom = she.Envelope(self.case_b, model).tension(0.0, 0.0)
            for fibre in (top, bottom):
                self.assertLess(np.abs(fibre - fibre[::-1]).max(), tolerance * fibre.max(), model)
            xp, which, _, band = she.peak(x, top, bottom)
            self.assertAlmostEqual(xp, self.case_b["L"] / 2, delta=x[1] - x[0])
            self.assertEqual(which, "top", "a sharper crest hogs the floe: its top fibre fails first")
            self.assertAlmostEqual(band[0] + band[1], self.case_b["L"], delta=2 * (x[1] - x[0]))

    def test_the_free_harmonic_tilts_the_envelope_and_changes_its_height(self):
        env = she.Envelope(self.case_b)
        peaks, heights = [], []
        for n in range(8):
            x, top, bottom = env.tension(0.035, 2 * math.pi * n / 8)
            self.assertGreater(np.abs(top - top[::-1]).max(), 1e-3 * top.max())
            xp, _, s, _ = she.peak(x, top, bottom)
            peaks.append(xp)
            heights.append(s)
        self.assertGreater(max(peaks) - min(peaks), 2 * (x[1] - x[0]))
        self.assertGreater(max(heights) / min(heights), 1.1)

    def test_the_beat_phase_turns_once_per_beat_length(self):
        wave = she.components(self.case_b)
        p0 = she.edge_phase(wave, 0.0)
        self.assertAlmostEqual(p0, math.pi, places=12)  # opposite to the bound harmonic at the paddle
        self.assertAlmostEqual(she.edge_phase(wave, wave["beat_length"]), p0, places=9)
        self.assertAlmostEqual(she.edge_phase(wave, wave["beat_length"] / 4), 1.5 * math.pi, places=9)

    def test_bad_options_are_named(self):
        tool = [os.path.join(TOOLS, "research.py"), "second_harmonic_envelope"]
        for option, words in ((["--free-ratio", "-0.1"], "--free-ratio -0.1: expected a ratio >= 0"),
                              (["--phases", "0"], "--phases 0: expected at least 1"),
                              (["--edges", "8,x"], "--edges '8,x': expected distances in D")):
            out = subprocess.run([sys.executable, *tool, os.path.join(CASES, "case_b.yaml"), *option],
                                 capture_output=True, text=True)
            self.assertNotEqual(out.returncode, 0)
            self.assertIn(words, out.stderr)
        out = subprocess.run([sys.executable, *tool, os.path.join(CASES, "solitary_h030.yaml")],
                             capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("expected regular", out.stderr)


if __name__ == "__main__":
    unittest.main()
