#!/usr/bin/python3
"""floe_post.reflection on synthetic probe records: a known incident and reflected wave (with a
second harmonic and uneven time steps) is separated period by period, a reflection that starts
late shows in the periods after it, and cases it cannot separate are refused by name. Run with
Debian's /usr/bin/python3 (numpy, yaml)."""
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

from floe_post import reflection, waves

TOOL = [sys.executable, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "research.py"), "wave_reflection"]
D = 9.81  # m, so that sqrt(D/g) = 1 s and times read the same in both units


def write_run(folder, case_text, eta, t_end=80.0):
    with open(os.path.join(folder, "case.yaml"), "w") as f:
        f.write(case_text)
    rng = random.Random(7)
    t = 0.0
    with open(os.path.join(folder, "timeseries.csv"), "w") as f:
        f.write("t_s,macro_step,fluid_eta_0_m,fluid_eta_1_m\n")
        step = 0
        while t <= t_end:
            f.write(f"{t!r},{step},{eta(t, 4 * D)!r},{eta(t, 7.5 * D)!r}\n")
            t += rng.uniform(0.01, 0.03)  # macro steps of uneven length, as in a coupled run
            step += 1


def regular_case(probes="[4 D, 7.5 D]", kind="regular"):
    return ("units: {D: 9.81}\nfluid:\n  wavemaker: {type: " + kind + ", height: 0.1 D, period: 6 sqrt(D/g), "
            "ramp_periods: 2, start_time: 5 sqrt(D/g)}\n  probes: " + probes + "\n")


class WaveReflection(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run_dir = self.tmp.name
        self.omega = 2 * math.pi / 6.0
        self.k = waves.wavenumber(self.omega, D, 9.81)

    def tearDown(self):
        self.tmp.cleanup()

    def wave(self, a_inc, a_ref, ref_from=0.0):
        w, k = self.omega, self.k

        def eta(t, x):
            e = a_inc * math.cos(w * t - k * x) + 0.2 * a_inc * math.cos(2 * (w * t - k * x) + 0.3)
            if t >= ref_from:
                e += a_ref * math.cos(w * t + k * x + 1.1)
            return e
        return eta

    def test_dispersion_relation_and_its_limits(self):
        self.assertAlmostEqual(self.omega ** 2, 9.81 * self.k * math.tanh(self.k * D), places=12)
        # Shallow water: c_g -> sqrt(g D); deep water: c_g -> g / (2 omega).
        self.assertAlmostEqual(waves.group_velocity(1e-3, D, 9.81) / math.sqrt(9.81 * D), 1.0, places=5)
        self.assertAlmostEqual(waves.group_velocity(50.0, D, 9.81) / (9.81 / 100.0), 1.0, places=6)

    def test_separates_a_known_incident_and_reflected_wave(self):
        write_run(self.run_dir, regular_case(), self.wave(0.05 * D, 0.3 * 0.05 * D))
        w, start, stop, rows = reflection.periods(self.run_dir)
        # Full height at the farther probe: start + ramp + 7.5 D / c_g.
        self.assertAlmostEqual(start, 5 + 12 + 7.5 * D / w["cg"], places=9)
        self.assertGreaterEqual(len(rows), 6)
        for t0, h_inc, kr in rows:
            self.assertAlmostEqual(h_inc / (0.1 * D), 1.0, delta=2e-3, msg=f"period from {t0}")
            self.assertAlmostEqual(kr, 0.3, delta=2e-3, msg=f"period from {t0}")

    def test_a_reflection_that_arrives_late_shows_in_the_periods_after_it(self):
        write_run(self.run_dir, regular_case(), self.wave(0.05 * D, 0.5 * 0.05 * D, ref_from=45.0))
        r = subprocess.run([*TOOL, self.run_dir, "--from", "20"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        table = [line.split() for line in r.stdout.splitlines() if line[:14].strip().replace(".", "").isdigit()]
        before = [float(row[2]) for row in table if float(row[0]) + 6 <= 45.0]
        after = [float(row[2]) for row in table if float(row[0]) >= 45.0]
        self.assertTrue(before and after, r.stdout)
        self.assertTrue(all(kr < 0.005 for kr in before), r.stdout)
        self.assertTrue(all(abs(kr - 0.5) < 0.005 for kr in after), r.stdout)
        self.assertIn("wavelength", r.stdout)

    def test_cases_it_cannot_separate_are_refused_by_name(self):
        eta = self.wave(0.05 * D, 0.0)
        write_run(self.run_dir, regular_case(kind="solitary"), eta, t_end=1.0)
        r = subprocess.run([*TOOL, self.run_dir], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("fluid.wavemaker.type is 'solitary'; expected a regular-wave case", r.stderr)
        half = math.pi / self.k / D  # probes half a wavelength apart
        write_run(self.run_dir, regular_case(probes=f"[4 D, {4 + half!r} D]"), eta, t_end=1.0)
        r = subprocess.run([*TOOL, self.run_dir], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("0.5 wavelengths apart", r.stderr)
        write_run(self.run_dir, regular_case(probes="[4 D]"), eta, t_end=1.0)
        r = subprocess.run([*TOOL, self.run_dir], capture_output=True, text=True)
        self.assertIn("has 1 probe(s) in fluid.probes; --probes 0,1 needs two different ones", r.stderr)
        write_run(self.run_dir, regular_case(), eta, t_end=10.0)
        r = subprocess.run([*TOOL, self.run_dir], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("holds no whole period", r.stderr)


if __name__ == "__main__":
    unittest.main()
