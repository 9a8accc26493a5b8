#!/usr/bin/python3
"""Second-order wave generation in the SPH tank (cases/validation/second_order_wave.yaml, case B's
wave at dx = D/20): real `floecoupler run` processes and tools/research.py second_harmonic_split.

1. The first-order piston sends out a free second harmonic beside the Stokes bound one.
2. Madsen's (1971) second-order stroke reduces it, the bound harmonic staying Stokes'.
3. The two runs calibrate the 2-omega stroke (second_harmonic_split.py --calibrate); a run with
   that stroke has its free harmonic below a tenth of the first order's.

  /usr/bin/python3 tests/fluid/test_second_order_wave.py FLOECOUPLER
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
CASE = os.path.join(ROOT, "cases", "validation", "second_order_wave.yaml")
TOOL = os.path.join(ROOT, "tools", "research.py")
BIN = None
COARSE = "fluid.dx=0.05 D"


def run(out, *sets):
    args = [BIN, "run", CASE, "--in-process", "--no-plots", "--no-progress", "--out", out, "--set", COARSE]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")


def split(out, *extra):
    r = subprocess.run([sys.executable, TOOL, "second_harmonic_split", out, "--json", *extra], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"second_harmonic_split {out} failed:\n{r.stderr}")
    return json.loads(r.stdout)


class SecondOrderWave(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.first = os.path.join(cls.tmp.name, "first")
        cls.madsen = os.path.join(cls.tmp.name, "madsen")
        run(cls.first, "fluid.wavemaker.second_order=false")
        run(cls.madsen)
        cls.cal = split(cls.first, "--calibrate", cls.madsen)
        cls.calibrated = os.path.join(cls.tmp.name, "calibrated")
        run(cls.calibrated, f"fluid.wavemaker.second_order_stroke={cls.cal['second_order_stroke_D']} D",
            f"fluid.wavemaker.second_order_phase_deg={cls.cal['second_order_phase_deg']}")
        cls.r = {name: split(path) for name, path in
                 (("first", cls.first), ("madsen", cls.madsen), ("calibrated", cls.calibrated))}
        for name, r in cls.r.items():
            print(f"{name}: 2a/H {2 * r['a_m'] / r['height_m']:.3f}, bound {r['bound_ratio']:.4f} "
                  f"(Stokes {r['stokes_ratio']:.4f}), free {r['free_ratio']:.4f}, residual {r['residual_ratio']:.4f}")
        print(f"calibrated stroke {cls.cal['second_order_stroke_D']:.4g} D at {cls.cal['second_order_phase_deg']:.1f} deg")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_wave_and_its_bound_harmonic_are_stokes(self):
        for name, r in self.r.items():
            self.assertAlmostEqual(2 * r["a_m"] / r["height_m"], 1.0, delta=0.10, msg=name)
            self.assertAlmostEqual(r["bound_ratio"] / r["stokes_ratio"], 1.0, delta=0.08, msg=name)

    def test_the_first_order_piston_sends_out_a_free_harmonic(self):
        self.assertGreater(self.r["first"]["free_ratio"], 0.02)

    def test_madsens_stroke_reduces_the_free_harmonic(self):
        self.assertLess(self.r["madsen"]["free_ratio"], self.r["first"]["free_ratio"] - 0.005)

    def test_the_calibrated_stroke_cancels_it(self):
        # 0.1: a calibration with the phase's sign flipped would leave 2 sin(phase), about 0.3.
        self.assertLess(self.r["calibrated"]["free_ratio"], 0.1 * self.r["first"]["free_ratio"])


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit("usage: test_second_order_wave.py FLOECOUPLER (the built binary)")
    BIN = sys.argv.pop(1)
    unittest.main()
