#!/usr/bin/python3
"""floe_post.focused: a soft, light floe follows the group's surface and its
curvature, focused at x_f at t_f; one component gives the regular-wave plate's envelope; the
cascade breaks first where and when the envelope peaks, and not at all below it; a shorter piece
bends less; bad case files are named. Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import os
import subprocess
import unittest

import numpy as np

from floe_post import floe_response as lfr
from floe_post import focused as fge
from floe_post import plate as hydroelastic_floe

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CASES = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "paper")


def focused(**changes):
    case = fge.case_from_yaml(os.path.join(CASES, "focused_a010.yaml"))
    case.update(components=7, focus_along=2.0 * case["D"])
    case.update(changes)
    return case


class FocusedGroupEnvelope(unittest.TestCase):
    def test_reads_the_case_as_the_piston_makes_the_group(self):
        case = fge.case_from_yaml(os.path.join(CASES, "focused_a010.yaml"))
        D = case["D"]
        self.assertAlmostEqual(case["A_f"], 0.1 * D)
        self.assertEqual(case["components"], 29)
        self.assertEqual(case["rows"], 4)  # 0.05 D of D/80 particles
        self.assertAlmostEqual(case["focus_along"], (25.0 - 23.125) * D)  # the floe's middle
        self.assertAlmostEqual(case["dx"], 0.0125 * D)
        f = fge.frequencies(case)
        self.assertEqual(len(f), 29)
        self.assertAlmostEqual(f[0], 0.6)
        self.assertAlmostEqual(f[-1], 1.2)

    def test_a_soft_light_floe_follows_the_focused_surface(self):
        # E and rho_I near zero: the plate is the water's surface, w'' = -sum a k^2 cos(k (x - x_f)
        # - w tau), away from the free ends' short boundary layers.
        case = focused(E=100.0, rho_i=1.0)
        r = fge.GroupResponse(case, samples=201, modes=20)
        a = case["A_f"] / case["components"]
        inner = (r.x > 0.1 * case["L"]) & (r.x < 0.9 * case["L"])
        for tau in (0.0, 0.7, -2.0):
            exact = (-a * r.k**2 * np.cos(r.k * (r.x[:, None] - case["focus_along"]) - r.omega * tau)).sum(axis=1)
            got = r.curvature([tau])[0]
            self.assertLess(np.abs(got - exact)[inner].max(), 0.01 * np.abs(exact).max(), tau)
        # At the focus and t_f every component is at its crest: the curvature is -sum a k^2.
        j = int(np.argmin(abs(r.x - case["focus_along"])))
        self.assertAlmostEqual(r.curvature([0.0])[0][j] / -(a * (r.k**2).sum()), 1.0, places=2)

    def test_a_part_of_the_floe_sees_the_group_where_it_lies(self):
        # The part [1 D, 3 D] of a soft, light floe follows the surface there: x along the part
        # is x - 1 D along the floe.
        case = focused(E=100.0, rho_i=1.0)
        D = case["D"]
        r = lfr.PlateResponse(case, fge.spectrum(case), start=1.0 * D, length=2.0 * D, samples=101, modes=20)
        a = case["A_f"] / case["components"]
        inner = (r.x > 0.2 * D) & (r.x < 1.8 * D)
        for tau in (0.0, 0.9):
            exact = (-a * r.k**2 * np.cos(r.k * (r.x[:, None] + 1.0 * D - case["focus_along"])
                                          - r.omega * tau)).sum(axis=1)
            got = r.curvature([tau])[0]
            self.assertLess(np.abs(got - exact)[inner].max(), 0.01 * np.abs(exact).max(), tau)

    def test_one_component_is_the_regular_wave_plate(self):
        case = focused(components=1)
        r = fge.GroupResponse(case, samples=101, modes=20)
        stress, _, _ = r.tension_envelope(20.0 / r.omega[0], steps_per_period=80)
        regular = dict(case, A=case["A_f"], omega=r.omega[0])
        x, ref, _, _ = hydroelastic_floe.bending_envelope(regular, modes=20, samples=101)
        np.testing.assert_allclose(x, r.x)
        # 80 samples a period find the largest |cos| to within 1 - cos(pi / 80) = 0.08%.
        self.assertLess(np.abs(stress - ref).max(), 1e-3 * ref.max())
        self.assertTrue(np.all(stress <= ref * (1 + 1e-9)))

    def test_the_cascade_breaks_first_at_the_envelopes_peak(self):
        case = focused()
        window = 6.0 * (case["D"] / case["g"]) ** 0.5
        r = fge.GroupResponse(case, samples=201, modes=20)
        stress, when, _ = r.tension_envelope(window)
        i = int(np.argmax(stress))
        chip = 4.0 * case["dx"]
        self.assertEqual(fge.cascade(case, 1.001 * stress[i], window, chip), [])
        breaks = fge.cascade(case, 0.999 * stress[i], window, chip)
        self.assertEqual(len(breaks), 1)  # the parts, shorter plates, bend less
        tau, x = breaks[0]
        self.assertLess(abs(x - r.x[i]), 2.0 * case["L"] / 200)
        self.assertLess(abs(tau - when[i]), 2.0 * np.pi / r.omega.max() / 20)

    def test_bad_case_files_are_named(self):
        script = [os.path.join(TOOLS, "research.py"), "focused_group_envelope"]
        out = subprocess.run(["/usr/bin/python3", *script, os.path.join(CASES, "case_a.yaml")],
                             capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("fluid.wavemaker.type is 'regular'; expected focused", out.stderr)
        out = subprocess.run(["/usr/bin/python3", *script, os.path.join(CASES, "focused_a005.yaml"), "--window", "0"],
                             capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("--window 0: expected a positive time", out.stderr)


if __name__ == "__main__":
    unittest.main()
