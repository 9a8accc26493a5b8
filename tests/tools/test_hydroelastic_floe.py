#!/usr/bin/python3
"""floe_post.plate: the linear plate-in-waves solution conserves energy, meets its
free-edge conditions (and a hinge its own), converges in the number of evanescent modes, goes
to open water for a vanishing plate and to the floe's own heave for a short stiff one; a case it
cannot solve is refused by name. Run with PYTHONPATH=tools and Debian's /usr/bin/python3 (numpy, yaml)."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CASES = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "paper")
TOOL = [sys.executable, os.path.join(TOOLS, "research.py"), "hydroelastic_floe"]

from floe_post import plate as hf  # noqa: E402


class HydroelasticFloe(unittest.TestCase):
    def test_roots_satisfy_their_dispersion_relations(self):
        K, h, beta, gamma = 1.8, 0.4, 1.4e-3, 0.0178
        k = hf.open_water_roots(K, h, 30)
        np.testing.assert_allclose(k * np.tanh(k * h), K, rtol=1e-10)
        kap = hf.plate_roots(K, h, beta, gamma, 30)
        f = kap * np.tanh(kap * h) * (beta * kap**4 + 1 - gamma * K)
        # The travelling and complex roots to 1e-9; the evanescent ones as far as tan can be
        # evaluated beside its pole (each in its own branch, (n - 1/2) pi < kappa h < n pi).
        np.testing.assert_allclose(f[:3], K, rtol=1e-9)
        np.testing.assert_allclose(f[3:], K, rtol=1e-4)
        n = np.arange(1, 31)
        for roots, first in ((k, 1), (kap, 3)):
            kh = roots[first:].imag * h
            self.assertTrue(np.all((kh > (n - 0.5) * np.pi) & (kh < n * np.pi)))
        self.assertTrue(np.all(kap.imag >= 0), "every plate root decays away from its edge")
        self.assertTrue(kap[1].real > 0 and kap[1].imag > 0, "the complex root in the first quadrant")

    def test_one_complex_root_from_soft_to_stiff_plates(self):
        # From a flexural length of 3 cm to 1.5 m (beta^(1/4)) and from long to short waves, the
        # root finder must land on the one first-quadrant root, not on its mirror images or k0.
        h, gamma = 0.4, 0.0178
        for K in (0.5, 2.0, 8.0, 15.0):
            for flex in (0.03, 0.1, 0.5, 1.5):
                kap = hf.plate_roots(K, h, flex**4, gamma, 5)
                k0, kc = kap[0], kap[1]
                self.assertTrue(kc.real > 0 and kc.imag > 1e-6 * abs(kc), (K, flex, kc))
                self.assertGreater(abs(kc - k0), 1e-6 * abs(k0))

    def test_energy_is_conserved_and_free_edges_hold(self):
        for name in ("case_a", "case_b", "case_c", "case_d", "case_e", "case_f", "case_g", "case_h", "case_i"):
            case = hf.case_from_yaml(os.path.join(CASES, name + ".yaml"))
            sol = hf.solve(case["L"], case["h"], case["th"], case["E"], case["nu"], case["rho_i"],
                           case["omega"], 40, g=case["g"])
            self.assertAlmostEqual(abs(sol["R"]) ** 2 + abs(sol["T"]) ** 2, 1.0, places=10, msg=name)
            ends = np.array([0.0, case["L"]])
            scale = np.abs(sol["deflection"](np.linspace(0, case["L"], 101), 2)).max()
            for d in (2, 3):  # no moment, no shear at either edge
                self.assertLess(np.abs(sol["deflection"](ends, d)).max(), 1e-9 * scale * case["L"] ** (d - 2))

    def test_bending_envelope_converges_in_the_modes(self):
        case = hf.case_from_yaml(os.path.join(CASES, "case_a.yaml"))
        peaks = [hf.bending_envelope(case, m)[1].max() for m in (10, 20, 40)]
        self.assertLess(abs(peaks[1] - peaks[2]) / peaks[2], 1e-3)
        self.assertLess(abs(peaks[0] - peaks[2]) / peaks[2], 1e-3)

    def test_joints_that_carry_everything_are_the_unbroken_plate(self):
        case = hf.case_from_yaml(os.path.join(CASES, "case_a.yaml"))
        args = (case["L"], case["h"], case["th"], case["E"], case["nu"], case["rho_i"], case["omega"], 20)
        whole = hf.solve(*args, g=case["g"])
        joined = hf.solve(*args, g=case["g"], hinges=[0.6, 1.1], joint="continuous")
        x = np.linspace(0.0, case["L"], 301)
        self.assertLess(abs(joined["R"] - whole["R"]) + abs(joined["T"] - whole["T"]), 1e-12)
        for d in (0, 2):
            ref = whole["deflection"](x, d)
            self.assertLess(np.abs(joined["deflection"](x, d) - ref).max(), 1e-12 * np.abs(ref).max())

    def test_a_hinge_carries_deflection_and_shear_but_no_moment(self):
        case = hf.case_from_yaml(os.path.join(CASES, "case_a.yaml"))
        args = (case["L"], case["h"], case["th"], case["E"], case["nu"], case["rho_i"], case["omega"], 20)
        sol = hf.solve(*args, g=case["g"], hinges=[1.1, 0.6])
        self.assertAlmostEqual(abs(sol["R"]) ** 2 + abs(sol["T"]) ** 2, 1.0, places=9)
        scale = [np.abs(sol["deflection"](np.linspace(0.0, case["L"], 301), d)).max() for d in range(4)]
        e = 1e-13  # either side of the hinge, near enough that the slope moves w by < 1e-12
        for xh in (0.6, 1.1):
            w = [sol["deflection"]([xh - e, xh + e], d) for d in range(4)]
            self.assertLess(abs(w[0][0] - w[0][1]), 1e-9 * scale[0])        # deflection goes on
            self.assertLess(abs(w[3][0] - w[3][1]), 1e-9 * scale[3])        # and shear
            self.assertLess(np.abs(w[2]).max(), 1e-9 * scale[2])            # no moment either side
            self.assertGreater(abs(w[1][0] - w[1][1]), 1e-3 * scale[1])     # the slope jumps
        # The whole floe bends differently: the hinges are not free ends, nor a weld.
        whole = hf.solve(*args, g=case["g"])
        self.assertGreater(abs(sol["R"] - whole["R"]), 0.01)
        with self.assertRaisesRegex(ValueError, r"expected distinct places inside the floe"):
            hf.solve(*args, g=case["g"], hinges=[case["L"]])

    def test_a_vanishing_plate_is_open_water(self):
        sol = hf.solve(1.0, 0.4, 0.001, 1.9e7, 0.3, 1.0, 4.0, 40)
        self.assertLess(abs(sol["R"]), 1e-4)
        self.assertAlmostEqual(abs(sol["T"]), 1.0, places=6)

    def test_a_short_stiff_plate_heaves_with_the_wave(self):
        # Much shorter than the wave and rigid: it rides the wave, amplified only by its own
        # inertia on the hydrostatic spring, 1 / (1 - m omega^2 / (rho g)).
        omega, m = 2.0, 890 * 0.02
        sol = hf.solve(0.1, 0.4, 0.02, 1e9, 0.3, 890, omega, 40)
        heave = np.abs(sol["deflection"](np.array([0.0, 0.05, 0.1]), 0))
        np.testing.assert_allclose(heave, 1.0 / (1.0 - m * omega**2 / (1000 * 9.81)), rtol=3e-3)

    def test_a_longer_floe_reflects_more_and_its_peak_leaves_the_middle(self):
        # Case B's floe (a third of its wavelength) is nearly transparent and bends most at its
        # middle; case A's (0.78 of its wavelength) reflects and bends most up-wave of it.
        a = hf.bending_envelope(hf.case_from_yaml(os.path.join(CASES, "case_a.yaml")))
        b = hf.bending_envelope(hf.case_from_yaml(os.path.join(CASES, "case_b.yaml")))
        self.assertGreater(abs(a[2]["R"]), 10 * abs(b[2]["R"]))
        L_a, L_b = a[0][-1], b[0][-1]
        self.assertLess(a[0][a[3]], 0.48 * L_a)
        self.assertAlmostEqual(b[0][b[3]] / L_b, 0.5, delta=0.01)

    def test_a_floe_past_its_heave_resonance_is_refused(self):
        with self.assertRaisesRegex(ValueError, "heave resonance"):
            hf.solve(1.0, 0.4, 0.5, 1e9, 0.3, 900, 10.0, 10)

    def test_a_solitary_case_is_refused_by_name(self):
        out = subprocess.run([*TOOL,
                              os.path.join(CASES, "solitary_h030.yaml")], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("fluid.wavemaker.type is 'solitary'; expected regular", out.stderr)

    def test_a_bad_stress_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.yaml")
            with open(os.path.join(CASES, "case_b.yaml")) as f:
                text = f.read().replace("youngs_modulus: 18.5125 MPa", "youngs_modulus: 18.5 GPa")
            with open(path, "w") as f:
                f.write(text)
            out = subprocess.run([*TOOL, path],
                                 capture_output=True, text=True)
            self.assertNotEqual(out.returncode, 0)
            self.assertIn("ice.material.youngs_modulus = '18.5 GPa'", out.stderr)

    def test_a_bad_number_or_length_is_named(self):
        with open(os.path.join(CASES, "case_b.yaml")) as f:
            text = f.read()
        for old, new, message in (("poisson_ratio: 0.33", "poisson_ratio: abc",
                                   "ice.material.poisson_ratio = 'abc': expected a number"),
                                  ("thickness: 0.05 D", "thickness: 0 D",
                                   "ice.floe.thickness = '0 D': expected a positive value"),
                                  ("poisson_ratio: 0.33", "poisson_ratio: 0.7",
                                   "ice.material.poisson_ratio = 0.7: expected a value in (0, 0.5)")):
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "bad.yaml")
                with open(path, "w") as f:
                    f.write(text.replace(old, new))
                out = subprocess.run([*TOOL, path],
                                     capture_output=True, text=True)
                self.assertNotEqual(out.returncode, 0)
                self.assertIn(message, out.stderr)


if __name__ == "__main__":
    unittest.main()
