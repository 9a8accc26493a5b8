#!/usr/bin/python3
"""floe_post.research.second_harmonic_split on synthetic probe records: a known wave, its bound harmonic
(2 k), a free harmonic (k_2) and a reflected wave are recovered from seven probes with uneven
time steps; the default window waits for the free harmonic's full height; cases it cannot split
are refused by name. Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

from floe_post.research import second_harmonic_split as shs
from floe_post.waves import group_velocity, wavenumber as wave_number

TOOL = [sys.executable, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "research.py"), "second_harmonic_split"]
D = 9.81  # m, so that sqrt(D/g) = 1 s
PROBES = [1.5, 2.25, 3.0, 3.75, 4.5, 5.25, 6.0]
T = 7.43


def case_text(probes=PROBES, kind="regular", second_order=True):
    return ("units: {D: 9.81}\nfluid:\n  wavemaker: {type: " + kind + ", height: 0.1 D, period: 7.43 sqrt(D/g), "
            f"ramp_periods: 2, second_order: {'true' if second_order else 'false'}}}\n  probes: ["
            + ", ".join(f"{p} D" for p in probes) + "]\n")


def write_run(folder, text, eta, probes=PROBES, t_end=60.0):
    with open(os.path.join(folder, "case.yaml"), "w") as f:
        f.write(text)
    rng = random.Random(3)
    t, step = 0.0, 0
    with open(os.path.join(folder, "timeseries.csv"), "w") as f:
        f.write("t_s,macro_step," + ",".join(f"fluid_eta_{i}_m" for i in range(len(probes))) + "\n")
        while t <= t_end:
            f.write(f"{t!r},{step}," + ",".join(repr(eta(t, p * D)) for p in probes) + "\n")
            t += rng.uniform(0.005, 0.015)  # uneven macro steps, as in a coupled run
            step += 1


class SecondHarmonicSplit(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run = self.tmp.name
        self.w = 2 * math.pi / T
        self.k = wave_number(self.w, D, 9.81)
        self.k2 = wave_number(2 * self.w, D, 9.81)

    def tearDown(self):
        self.tmp.cleanup()

    def wave(self, a, bound, free, reflected=0.0, free_phase=2.2):
        w, k, k2 = self.w, self.k, self.k2

        def eta(t, x):
            return (a * math.cos(w * t - k * x) + bound * a * math.cos(2 * (w * t - k * x) + 0.4)
                    + free * a * math.cos(2 * w * t - k2 * x + free_phase)
                    + reflected * a * math.cos(w * t + k * x + 1.0))
        return eta

    def test_calibrates_the_stroke_that_cancels_the_free_harmonic(self):
        # First order: free 0.035; Madsen's stroke X_m halves it at the same phase, so the free
        # harmonic answers the stroke linearly and 2 X_m (phase 0) cancels it.
        other = os.path.join(self.run, "madsen")
        os.mkdir(other)
        write_run(self.run, case_text(second_order=False), self.wave(0.05 * D, 0.07, 0.035))
        write_run(other, case_text(), self.wave(0.05 * D, 0.07, 0.0175))
        x_m = shs.madsen_stroke(0.1 * D, self.k * D, D)
        out = subprocess.run([*TOOL, self.run, "--calibrate", other, "--json"],
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        cal = json.loads(out.stdout)
        self.assertAlmostEqual(cal["second_order_stroke_D"] * D / (2 * x_m), 1.0, delta=2e-3)
        self.assertAlmostEqual(cal["second_order_phase_deg"], 0.0, delta=0.3)
        # A measured stroke in the case is read as it is: from it and the first-order run, the
        # same answer.
        text = case_text().replace("second_order: true", f"second_order: true, second_order_stroke: {x_m / D!r} D, "
                                   "second_order_phase_deg: 0")
        write_run(other, text, self.wave(0.05 * D, 0.07, 0.0175))
        self.assertAlmostEqual(shs.calibrate(shs.analyse(self.run), shs.analyse(other))[0] / (2 * x_m), 1.0, delta=2e-3)
        # Two runs with the same stroke cannot calibrate.
        out = subprocess.run([*TOOL, self.run, "--calibrate", self.run], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("both runs have the same 2-omega stroke", out.stderr)

    def test_calibration_keeps_the_phase_and_its_sign(self):
        # The free harmonic answers the stroke c = X_2 exp(i phi) linearly, F(c) = F_0 (1 - c / c*),
        # with c* = 2 X_m at 20 deg. The second run's stroke is X_m at 50 deg, so its free
        # harmonic turns as well as shrinks; a flipped or conjugated phase would not give c*.
        import cmath
        x_m = shs.madsen_stroke(0.1 * D, self.k * D, D)
        c_star = 2 * x_m * cmath.exp(1j * math.radians(20.0))
        c_b = x_m * cmath.exp(1j * math.radians(50.0))
        f0 = 0.035 * cmath.exp(2.2j)
        f_b = f0 * (1 - c_b / c_star)
        other = os.path.join(self.run, "measured")
        os.mkdir(other)
        write_run(self.run, case_text(second_order=False), self.wave(0.05 * D, 0.07, abs(f0), free_phase=2.2))
        text = case_text().replace("second_order: true", f"second_order: true, second_order_stroke: {x_m / D!r} D, "
                                   "second_order_phase_deg: 50")
        write_run(other, text, self.wave(0.05 * D, 0.07, abs(f_b), free_phase=cmath.phase(f_b)))
        x2, phase, _ = shs.calibrate(shs.analyse(self.run), shs.analyse(other))
        self.assertAlmostEqual(x2 / abs(c_star), 1.0, delta=3e-3)
        self.assertAlmostEqual(phase, 20.0, delta=0.3)

    def test_madsens_stroke_for_case_b(self):
        # The C++ piston's value (tests/fluid/test_fluid_unit.cpp, MadsenSecondOrderStroke).
        self.assertAlmostEqual(shs.madsen_stroke(0.1 * D, 0.9605, D) / D, 3.514e-4, delta=0.002e-4)

    def test_recovers_a_known_bound_and_free_harmonic(self):
        a = 0.05 * D
        write_run(self.run, case_text(), self.wave(a, 0.07, 0.035, reflected=0.1))
        r = shs.analyse(self.run)
        self.assertAlmostEqual(r["a_m"] / a, 1.0, delta=1e-3)
        self.assertAlmostEqual(r["reflection"], 0.1, delta=1e-3)
        self.assertAlmostEqual(r["bound_ratio"], 0.07, delta=5e-4)
        self.assertAlmostEqual(r["free_ratio"], 0.035, delta=5e-4)
        self.assertLess(r["residual_ratio"], 1e-3)
        self.assertTrue(r["second_order"])
        # Stokes: k a (3 - s^2) / (4 s^3), s = tanh k D, a the measured amplitude.
        s = math.tanh(self.k * D)
        self.assertAlmostEqual(r["stokes_ratio"], self.k * r["a_m"] * (3 - s * s) / (4 * s ** 3), places=12)
        self.assertAlmostEqual(r["beat_length_D"] * D, 2 * math.pi / (self.k2 - 2 * self.k), places=9)

    def test_no_free_harmonic_reads_as_none(self):
        write_run(self.run, case_text(), self.wave(0.05 * D, 0.07, 0.0))
        self.assertLess(shs.analyse(self.run)["free_ratio"], 5e-4)

    def test_the_default_window_waits_for_the_free_harmonics_full_height(self):
        write_run(self.run, case_text(), self.wave(0.05 * D, 0.07, 0.0))
        r = shs.analyse(self.run)
        cg2 = group_velocity(2 * self.w, D, 9.81)
        self.assertAlmostEqual(r["from"], 2 * T + 6.0 * D / cg2, places=9)
        self.assertEqual(r["periods"], math.floor((60.0 - r["from"]) / T))

    def test_the_command_line_prints_the_split(self):
        write_run(self.run, case_text(second_order=False), self.wave(0.05 * D, 0.07, 0.035))
        out = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("first-order piston", out.stdout)
        self.assertIn("free harmonic  |A_f| / a = 0.035", out.stdout)

    def test_refuses_too_few_probes_a_non_regular_case_and_a_short_run(self):
        probes = [1.5, 3.0]
        write_run(self.run, case_text(probes), self.wave(0.05 * D, 0.07, 0.0), probes)
        out = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("has 2 probe(s) in fluid.probes; the split needs at least 3", out.stderr)
        write_run(self.run, case_text(kind="solitary"), self.wave(0.05 * D, 0.07, 0.0))
        out = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertIn("expected a regular-wave case", out.stderr)
        write_run(self.run, case_text(), self.wave(0.05 * D, 0.07, 0.0), t_end=30.0)
        out = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertIn("holds no whole period", out.stderr)

    def test_refuses_probes_too_close_to_tell_the_harmonics_apart(self):
        probes = [3.0, 3.05, 3.1]
        write_run(self.run, case_text(probes), self.wave(0.05 * D, 0.07, 0.0), probes)
        out = subprocess.run([*TOOL, self.run], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("cannot tell the", out.stderr)


if __name__ == "__main__":
    unittest.main()
