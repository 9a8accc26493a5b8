#!/usr/bin/python3
"""floe_post.solitary (and floe_post.floe_response under it): the components
rebuild the sech^2 record at the floe's edge; a soft, light floe, or a piece of it, bends as the
linear surface does, and under a long low wave as the linear crest's curvature (long-wave
dispersion to first order);
the crest time is Goring's; both cascades break away from the ends and earlier breaks, in time;
bad input is named. Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import math
import os
import subprocess
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CASES = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "paper")
from floe_post import floe_response as lfr  # noqa: E402
from floe_post import solitary as swe  # noqa: E402


def solitary(name="solitary_h030", **changes):
    case = swe.case_from_yaml(os.path.join(CASES, name + ".yaml"))
    case.update(changes)
    return case


class SolitaryWaveEnvelope(unittest.TestCase):
    def test_reads_the_case(self):
        case = solitary()
        D = case["D"]
        self.assertAlmostEqual(case["H"], 0.3 * D)
        self.assertAlmostEqual(case["L"], 3.75 * D)
        self.assertAlmostEqual(case["left_edge"], 29.0 * D)
        self.assertEqual(case["rows"], 4)
        self.assertEqual(case["strength_at"], "particles")

    def test_the_components_rebuild_the_record_at_the_edge(self):
        case = solitary()
        _, _, T = swe.crest(case)
        waves = swe.spectrum(case)
        tau = np.linspace(-6.0 * T, 6.0 * T, 241)
        got = waves.elevation([0.0], tau)[:, 0]
        # The mean over the series' period (100 sqrt(D/g)) is left out: 2 H T / period.
        period = 100.0 * math.sqrt(case["D"] / case["g"])
        exact = case["H"] / np.cosh(tau / T) ** 2 - 2.0 * case["H"] * T / period
        self.assertLess(np.abs(got - exact).max(), 2e-3 * case["H"])

    def test_a_soft_light_piece_bends_as_the_linear_surface(self):
        # E and rho_I near zero: the plate is the water's surface. The piece [1 D, 3 D] sees the
        # wave where it lies: its curvature is eta_xx at x + 1 D along the floe, away from the
        # free ends' short boundary layers.
        case = solitary(E=100.0, rho_i=1.0)
        D = case["D"]
        waves = swe.spectrum(case)
        r = lfr.PlateResponse(case, waves, start=1.0 * D, length=2.0 * D, samples=101, modes=20)
        inner = (r.x > 0.2 * D) & (r.x < 1.8 * D)
        for tau in (0.0, 1.0, -0.5):
            exact = (-waves.amplitude[:, None] * waves.k[:, None] ** 2
                     * np.exp(1j * (np.outer(waves.k, r.x + 1.0 * D) - waves.omega[:, None] * tau))).sum(axis=0).real
            got = r.curvature([tau])[0]
            self.assertLess(np.abs(got - exact)[inner].max(), 0.01 * np.abs(exact).max(), tau)

    def test_under_a_long_low_wave_a_soft_floe_takes_the_linear_crests_curvature(self):
        # The record H sech^2(tau / T) at the edge, carried by linear long waves, k = (w / c0)(1 +
        # (w D / c0)^2 / 6), c0 = sqrt(g D), gives at the crest eta_xx = (eta_tt - D^2 eta_tttt /
        # (3 c0^2)) / c0^2 = -2 H / (c0 T)^2 (1 + 8 D^2 / (3 (c0 T)^2)), (D / c0 T)^2 = (K / D)^2
        # D^2 (1 + H / D). Against the sech^2 crest's own -2 H (K / D)^2 that is (1 + H / D)(1 +
        # 2 H / D (1 + H / D)): the nonlinear crest's speed c above c0, and dispersion.
        for h in (0.005, 0.01):
            case = solitary(E=100.0, rho_i=1.0, H=h * 0.4)
            D = case["D"]
            K, _, _ = swe.crest(case)
            r = lfr.PlateResponse(case, swe.spectrum(case), samples=101, modes=20)
            j = int(np.argmin(abs(r.x - 0.5 * D)))
            taus = np.linspace(-1.0, 1.0, 201) * math.sqrt(D / case["g"]) + r.x[j] / math.sqrt(case["g"] * D)
            kappa = r.curvature(taus)[:, j]
            expected = -2.0 * case["H"] * K**2 / D**2 * (1.0 + h) * (1.0 + 2.0 * h * (1.0 + h))
            # Left out, the dispersive term would be 1% and 2% of it.
            self.assertAlmostEqual(kappa.min() / expected, 1.0, delta=0.0015, msg=h)

    def test_the_crest_reaches_the_edge_when_gorings_trajectory_says(self):
        # chi = (K / D)(c t' - x - lambda) = 0, lambda = 3.8 D / K, t' from the paddle's start.
        case = solitary(left_edge=8.0 * 0.4)
        K, c, _ = swe.crest(case)
        self.assertAlmostEqual(K, math.sqrt(0.225))
        self.assertAlmostEqual(c, math.sqrt(9.81 * 0.4 * 1.3))
        unit = math.sqrt(0.4 / 9.81)
        self.assertAlmostEqual(swe.crest_at_edge_time(case) / unit, 5.0 + (3.8 / K + 8.0) / math.sqrt(1.3), places=9)

    def test_the_cascades_break_away_from_ends_and_hinges_and_in_time(self):
        case = solitary()
        _, c, T = swe.crest(case)
        waves = swe.spectrum(case)
        chip = 4.0 * case["dx"]
        threshold = case["sigma_f"]
        window = (-5 * T, case["L"] / c + 5 * T)
        free = lfr.cascade(case, waves, threshold, *window, chip, modes=20)
        hinged = lfr.hinged_cascade(case, waves, threshold, *window, chip, modes=20)
        self.assertGreaterEqual(len(free), 2)
        self.assertGreaterEqual(len(hinged), 2)
        self.assertEqual(free[0], hinged[0])  # before any break the two floes are one
        for breaks in (free, hinged):
            self.assertEqual(breaks, sorted(breaks))
            xs = [0.0, case["L"]]
            for _, x in breaks:  # each farther than the margin from the ends and the earlier breaks
                self.assertGreaterEqual(min(abs(x - e) for e in xs), chip - 1e-12, breaks)
                xs.append(x)
        # A margin of 0.45 L leaves only the floe's middle tenth to look in.
        hit = lfr.first_exceedance(case, waves, 0.0, case["L"], 0.1 * threshold, *window, 0.45 * case["L"], modes=20)
        self.assertLessEqual(abs(hit[1] - 0.5 * case["L"]), 0.05 * case["L"] + 1e-12)
        # Too strong a floe does not break.
        self.assertEqual(lfr.cascade(case, waves, 100.0 * threshold, *window, chip, modes=20), [])
        self.assertEqual(lfr.hinged_cascade(case, waves, 100.0 * threshold, *window, chip, modes=20), [])

    def test_bad_input_is_named(self):
        script = [os.path.join(TOOLS, "research.py"), "solitary_wave_envelope"]
        out = subprocess.run(["/usr/bin/python3", *script, os.path.join(CASES, "case_a.yaml")],
                             capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("fluid.wavemaker.type is 'regular'; expected solitary", out.stderr)
        out = subprocess.run(["/usr/bin/python3", *script, os.path.join(CASES, "solitary_h015.yaml"),
                              "--left-edge", "-1"], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("--left-edge -1: expected a distance from the paddle", out.stderr)


if __name__ == "__main__":
    unittest.main()
