#!/usr/bin/python3
"""Linear hydroelastic reference for a floe in regular waves: where does it bend most?

A free thin elastic plate of length L floats on water of depth h (its draft neglected) in a
regular incident wave. Linear potential flow with the plate's dispersion relation, solved by
eigenfunction matching at the two edges (Fox & Squire 1994; Kohout & Meylan 2008). Unlike the
free beam of `floecoupler check` (incident pressure only), this keeps the wave the floe
reflects and the waves it radiates, so its bending envelope need not be symmetric about the
floe's middle. It answers where linear theory puts the largest surface stress, and how large
it is, for a case's floe and wave.

    tools/hydroelastic_floe.py cases/paper/case_b.yaml [--modes 40] [--json]

Conventions: x from the up-wave edge, z up from the still water level, Phi = Re(phi e^{-i w t}).
Open water: phi_z = K phi at z = 0, K = w^2 / g. Under the plate:
(beta d_x^4 + 1 - gamma K) phi_z = K phi, beta = E' I / (rho_w g), gamma = rho_I th / rho_w,
E' = E / (1 - nu^2) (plane strain, as the SPH floe and check's beam).
"""
import argparse
import json
import math
import os
import sys

import numpy as np
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_folder import depth_and_gravity, length_m, time_s  # noqa: E402

def open_water_roots(K, h, modes):
    """k0 > 0 with k tanh(kh) = K, then i kappa_n with kappa tan(kappa h) = -K, n = 1..modes."""
    k = max(K, math.sqrt(K / h))
    for _ in range(100):
        f = k * math.tanh(k * h) - K
        k -= f / (math.tanh(k * h) + k * h / math.cosh(k * h) ** 2)
    roots = [complex(k, 0.0)]
    for n in range(1, modes + 1):
        roots.append(1j * _evanescent(n, h, lambda q: K / q))
    return np.array(roots)


def plate_roots(K, h, beta, gamma, modes):
    """The plate-covered roots with Im >= 0: the travelling k0, the two complex roots a + ib and
    -a + ib, then i kappa_n (n = 1..modes). f(k) = k tanh(kh) (beta k^4 + 1 - gamma K) - K."""
    c = 1.0 - gamma * K
    f = lambda k: k * np.tanh(k * h) * (beta * k**4 + c) - K
    def df(k):
        e = np.exp(-2.0 * k * h if k.real >= 0 else 2.0 * k * h)
        sech2 = 4.0 * e / (1.0 + e) ** 2
        return (np.tanh(k * h) + k * h * sech2) * (beta * k**4 + c) + k * np.tanh(k * h) * 4.0 * beta * k**3
    k0 = _newton(f, df, complex(max(K / c, (K / beta) ** 0.2), 0.0))
    # For |k| h large the complex pair sits near beta k^4 = -c (the tanh factor near 1).
    guess = (c / beta) ** 0.25 * np.exp(1j * math.pi / 4)
    kc = _newton(f, df, guess)
    if not (kc.imag > 0 and kc.real > 0):
        raise RuntimeError(f"plate dispersion: complex root {kc} not in the first quadrant")
    roots = [k0, kc, -np.conj(kc)]
    for n in range(1, modes + 1):
        roots.append(1j * _evanescent(n, h, lambda q: K / (q * (beta * q**4 + c))))
    roots = np.array(roots)
    residual = np.abs(f(roots[:3])) / K
    if residual.max() > 1e-9:
        raise RuntimeError(f"plate dispersion: roots not converged (residual {residual.max():.2e})")
    return roots


def _newton(f, df, k):
    for _ in range(200):
        step = f(k) / df(k)
        k = k - step
        if abs(step) < 1e-14 * abs(k):
            return complex(k)
    raise RuntimeError(f"Newton did not converge from {k}")


def _evanescent(n, h, tan_delta):
    """kappa = (n pi - delta) / h with tan(delta) = tan_delta(kappa): the n-th root of
    kappa tan(kappa h) = -(...), found by fixed point on the small offset delta (a bisection on
    kappa itself loses the digits where tan is steep)."""
    delta = 0.0
    for _ in range(200):
        kappa = (n * math.pi - delta) / h
        new = math.atan(tan_delta(kappa))
        if abs(new - delta) < 1e-15:
            return (n * math.pi - new) / h
        delta = new
    raise RuntimeError(f"evanescent root {n} did not converge")


def _depth_products(p, q, h):
    """int_{-h}^0 cosh(p (z+h)) cosh(q (z+h)) dz / (cosh(ph) cosh(qh)), for every pair, written
    in decaying exponentials so that no cosh of a large argument is formed (the integrand is
    even in p and in q, so both are first turned to Re >= 0)."""
    p = np.where(np.real(p) < 0, -p, p)
    q = np.where(np.real(q) < 0, -q, q)
    P, Q = np.meshgrid(p, q, indexing="ij")
    eP, eQ = np.exp(-2.0 * P * h), np.exp(-2.0 * Q * h)
    s, d = P + Q, P - Q
    same = np.abs(d) * h < 1e-10
    d_safe = np.where(same, 1.0, d)
    diff = np.where(same, 2.0 * h * eP, (eQ - eP) / d_safe)
    return ((1.0 - eP * eQ) / s + diff) / ((1.0 + eP) * (1.0 + eQ))


def solve(L, h, th, E, nu, rho_i, omega, modes=40, rho_w=1000.0, g=9.81):
    """Complex amplitudes for a unit incident potential at the surface. Returns a dict with the
    reflection R and transmission T of the travelling wave and a function of x for the plate's
    deflection derivatives per metre of incident wave amplitude."""
    K = omega**2 / g
    EI = E / (1.0 - nu**2) * th**3 / 12.0
    beta, gamma = EI / (rho_w * g), rho_i * th / rho_w
    k = open_water_roots(K, h, modes)          # M + 1
    kap = plate_roots(K, h, beta, gamma, modes)  # M + 3
    M1, P = len(k), len(kap)
    A = _depth_products(k, k, h).diagonal()    # open-water modes are orthogonal
    B = _depth_products(k, kap, h)             # (M+1) x (M+3)
    E_L = np.exp(1j * kap * L)
    # Unknowns: R (M+1), T (M+1), a (M+3), b (M+3).
    n_unk = 2 * M1 + 2 * P
    iR, iT, ia, ib = 0, M1, 2 * M1, 2 * M1 + P
    Asys = np.zeros((n_unk, n_unk), complex)
    rhs = np.zeros(n_unk, complex)
    row = 0
    for n in range(M1):  # phi continuous at x = 0
        Asys[row, iR + n] = A[n]
        Asys[row, ia:ia + P] = -B[n]
        Asys[row, ib:ib + P] = -B[n] * E_L
        rhs[row] = -A[0] if n == 0 else 0.0
        row += 1
    for n in range(M1):  # phi_x continuous at x = 0
        Asys[row, iR + n] = -1j * k[n] * A[n]
        Asys[row, ia:ia + P] = -B[n] * 1j * kap
        Asys[row, ib:ib + P] = B[n] * 1j * kap * E_L
        rhs[row] = -1j * k[0] * A[0] if n == 0 else 0.0
        row += 1
    for n in range(M1):  # phi continuous at x = L
        Asys[row, iT + n] = A[n]
        Asys[row, ia:ia + P] = -B[n] * E_L
        Asys[row, ib:ib + P] = -B[n]
        row += 1
    for n in range(M1):  # phi_x continuous at x = L
        Asys[row, iT + n] = 1j * k[n] * A[n]
        Asys[row, ia:ia + P] = -B[n] * 1j * kap * E_L
        Asys[row, ib:ib + P] = B[n] * 1j * kap
        row += 1
    # Free edges: no moment (w'' = 0) and no shear (w''' = 0) at x = 0 and L.
    # w ~ sum kap t (a e^{i kap x} + b e^{-i kap (x - L)}), t = tanh(kap h).
    wt = kap * np.tanh(kap * h)
    for d in (2, 3):
        Asys[row, ia:ia + P] = wt * (1j * kap) ** d
        Asys[row, ib:ib + P] = wt * (-1j * kap) ** d * E_L
        row += 1
        Asys[row, ia:ia + P] = wt * (1j * kap) ** d * E_L
        Asys[row, ib:ib + P] = wt * (-1j * kap) ** d
        row += 1
    sol = np.linalg.solve(Asys, rhs)
    R, T = sol[iR:iR + M1], sol[iT:iT + M1]
    a, b = sol[ia:ia + P], sol[ib:ib + P]
    amplitude = omega / g  # incident surface elevation of a unit surface potential

    def deflection(x, d=0):
        """d-th x derivative of the plate's deflection, per metre of incident amplitude."""
        x = np.atleast_1d(np.asarray(x, float))[:, None]
        terms = wt * ((1j * kap) ** d * a * np.exp(1j * kap * x)
                      + (-1j * kap) ** d * b * np.exp(-1j * kap * (x - L)))
        return 1j * terms.sum(axis=1) / omega / amplitude  # w = i phi_z / omega

    return {"R": R[0], "T": T[0], "deflection": deflection, "EI": EI, "k_open": k[0].real,
            "k_plate": kap[0].real, "complex_root": kap[1]}


def bending_envelope(case, modes=40, samples=801):
    """The case's floe in its incident wave: surface stress amplitude along the floe."""
    L, h, th = case["L"], case["h"], case["th"]
    sol = solve(L, h, th, case["E"], case["nu"], case["rho_i"], case["omega"], modes, g=case["g"])
    x = np.linspace(0.0, L, samples)
    curvature = sol["deflection"](x, 2) * case["A"]
    stress = sol["EI"] * np.abs(curvature) * 6.0 / th**2
    i = int(np.argmax(stress))
    return x, stress, sol, i


def _stress_pa(value, key):
    """'138.65 MPa', '29.5 kPa', '12 Pa' or a bare number of pascals."""
    scale = {"MPa": 1e6, "kPa": 1e3, "Pa": 1.0}
    try:
        if isinstance(value, str):
            number, _, unit = value.strip().partition(" ")
            return float(number) * scale[unit.strip() or "Pa"]
        return float(value)
    except (KeyError, ValueError):
        sys.exit(f"hydroelastic_floe: {key} = {value!r}: expected a stress, 'N MPa', 'N kPa' or pascals")


def case_from_yaml(path):
    """The floe and wave of a regular-wave case file, in SI units."""
    tool = "hydroelastic_floe"
    doc = _load_yaml(path, tool)
    D, g = depth_and_gravity(doc, tool, path)
    try:
        wm, mat, floe = doc["fluid"]["wavemaker"], doc["ice"]["material"], doc["ice"]["floe"]
        if wm.get("type") != "regular":
            sys.exit(f"{tool}: {path}: fluid.wavemaker.type is {wm.get('type')!r}; expected regular")
        return {"name": doc["run"]["name"], "D": D, "g": g,
                "L": length_m(floe["length"], D, "ice.floe.length", tool),
                "th": length_m(floe["thickness"], D, "ice.floe.thickness", tool),
                "h": length_m(doc["fluid"]["water"]["depth"], D, "fluid.water.depth", tool),
                "E": _stress_pa(mat["youngs_modulus"], "ice.material.youngs_modulus"),
                "nu": float(mat["poisson_ratio"]), "rho_i": float(mat["density"]),
                "sigma_f": _stress_pa(mat["flexural_strength"], "ice.material.flexural_strength"),
                "A": 0.5 * length_m(wm["height"], D, "fluid.wavemaker.height", tool),
                "omega": 2.0 * math.pi / time_s(wm["period"], D, g, "fluid.wavemaker.period", tool)}
    except (KeyError, TypeError) as e:
        sys.exit(f"{tool}: {path} lacks {e}; expected a regular-wave case (fluid.wavemaker, ice.floe, ice.material)")


def _load_yaml(path, tool):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        sys.exit(f"{tool}: {e}; expected a case file")
    if not isinstance(doc, dict):
        sys.exit(f"{tool}: {path} is not a case file (expected a YAML mapping)")
    return doc


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a regular-wave case file, e.g. cases/paper/case_b.yaml")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    args = p.parse_args(argv)
    case = case_from_yaml(args.case)
    x, stress, sol, i = bending_envelope(case, args.modes)
    D = case["D"]
    out = {"case": case["name"], "peak_along_m": float(x[i]), "peak_along_over_D": float(x[i] / D),
           "peak_surface_stress_Pa": float(stress[i]),
           "peak_over_flexural_strength": float(stress[i] / case["sigma_f"]),
           "middle_surface_stress_Pa": float(stress[len(x) // 2]),
           "reflection": abs(sol["R"]), "transmission": abs(sol["T"]),
           "energy_balance": abs(sol["R"]) ** 2 + abs(sol["T"]) ** 2}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{case['name']}: largest surface stress {stress[i] / 1e3:.2f} kPa "
              f"({stress[i] / case['sigma_f']:.2f} sigma_f) at {x[i]:.3f} m ({x[i] / D:.3f} D) "
              f"from the up-wave edge; at the middle {stress[len(x) // 2] / 1e3:.2f} kPa. "
              f"|R| = {abs(sol['R']):.3f}, |T| = {abs(sol['T']):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
