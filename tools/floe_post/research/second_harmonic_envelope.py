"""Where the second harmonic of a piston's regular wave puts a floe's largest bending stress:
the wave, its bound (Stokes) harmonic and the piston's free harmonic, for every phase of their
beat.

A piston driven by first-order theory sends out, beside the wave and its bound second harmonic
at (2 omega, 2 k), a free second harmonic at (2 omega, k_2), k_2 from the dispersion relation at
2 omega. The two harmonics beat over 2 pi / (k_2 - 2 k), so the wave's shape over a floe depends
on the floe's distance from the paddle. This tool asks how far that moves the largest tensile
fibre stress along the floe. Each component bends the floe on its own, and the fibre stresses
are summed in time; the largest tension over a period is taken at each x, for the top fibre
(hogging) and the bottom (sagging).
- The wave and the free harmonic are free waves: by default the floe answers them as linear
  hydroelastic theory says (floe_post.plate: a free plate that reflects and
  radiates; at 2 omega case B's floe is about one free wavelength long and reflects 61%).
- The bound harmonic is no free wave, so that theory has no answer for it. It loads a free
  Euler-Bernoulli beam (plane strain, E' = E / (1 - nu^2), the floe's inertia, the hydrostatic
  spring) with rho g times its elevation, without diffraction: `floecoupler check`'s free beam.
  --model beam puts all three on that beam.

    tools/research.py second_harmonic_envelope cases/paper/case_b.yaml [--free-ratio 0.035]
        [--phases 24] [--edges 8,9.3,29] [--model hydroelastic|beam] [--json]

--free-ratio is the free harmonic's amplitude over the wave's, a_2f / a. First-order piston
theory leaves it of the order of the bound harmonic's; case B's probes in the SPH tank put it
near 0.035 (a_2 / a between 0.03 and 0.11 about the bound 0.071). The beat phase is the free harmonic's phase against the bound one at the floe's
up-wave edge; it turns once per beat length of distance from the paddle. --edges gives rows for
floes whose up-wave edge is that far from the paddle (in D), with the free harmonic opposite
to the bound one at the paddle, as first-order generation leaves it (an assumption: the
probes give its size, not its phase).
"""
import argparse
import json
import math
import sys

import numpy as np

from floe_post import plate
from floe_post.waves import stokes_bound_ratio, wavenumber

RHO_W = 1000.0
NEAR_PEAK = 0.01  # the band of x within 1% of the largest tension: how flat the top is


def free_beam_curvature(L, EI, m, kappa, omega, x, g):
    """Complex amplitude of the curvature w''(x) of a free-free beam,
    EI w'''' + (rho g - m omega^2) w = rho g e^{i kappa x}, per metre of incident elevation
    (time factor e^{-i omega t})."""
    spring = RHO_W * g - m * omega**2
    forced = EI * kappa**4 + spring
    if spring == 0.0 or forced == 0.0:
        raise ValueError(f"the free beam is at resonance (omega = {omega:g} rad/s)")
    lam = np.roots([EI, 0.0, 0.0, 0.0, spring]).astype(complex)  # homogeneous exponents
    ref = np.where(lam.real > 0.0, L, 0.0)  # each exponential is at most 1 on [0, L]
    wp = RHO_W * g / forced
    M = np.zeros((4, 4), complex)
    rhs = np.zeros(4, complex)
    for row, (xe, d) in enumerate(((0.0, 2), (0.0, 3), (L, 2), (L, 3))):  # no moment, no shear
        M[row] = lam**d * np.exp(lam * (xe - ref))
        rhs[row] = -wp * (1j * kappa) ** d * np.exp(1j * kappa * xe)
    c = np.linalg.solve(M, rhs)
    x = np.atleast_1d(np.asarray(x, float))
    free = (c * lam**2 * np.exp(lam * (x[:, None] - ref))).sum(axis=1)
    return free + wp * (1j * kappa) ** 2 * np.exp(1j * kappa * x)


def plate_curvature(case, omega, x):
    """Complex curvature amplitude per metre of incident elevation (e^{i k x - i omega t}) of the
    floe as a linear hydroelastic plate, for a free wave at omega."""
    sol = plate.solve(case["L"], case["h"], case["th"], case["E"], case["nu"],
                                  case["rho_i"], omega, g=case["g"])
    return sol["deflection"](x, 2) / 1j  # solve's deflection is i times the elevation's phase


def components(case):
    """The wavenumbers of the wave (k) and of the free second harmonic (k_2), the bound
    harmonic's a_2 / a and the beat length 2 pi / (k_2 - 2 k)."""
    w, h, g, a = case["omega"], case["h"], case["g"], case["A"]
    k = wavenumber(w, h, g)
    k2 = wavenumber(2.0 * w, h, g)
    return {"k": k, "k2": k2, "bound_ratio": stokes_bound_ratio(k, a, h),
            "beat_length": 2.0 * math.pi / (k2 - 2.0 * k)}


class Envelope:
    """The floe's three curvature responses, computed once; tension(free_ratio, phase) sums them.
    Elevation: a cos(k x - w t) + a_2b cos 2(k x - w t) + a_2f cos(k_2 x - 2 w t + phase)."""

    def __init__(self, case, model="hydroelastic", samples=401, times=720):
        L, th, g, w = case["L"], case["th"], case["g"], case["omega"]
        self.EI = case["E"] / (1.0 - case["nu"] ** 2) * th**3 / 12.0
        m = case["rho_i"] * th
        self.fibre = self.EI * 6.0 / th**2  # E' th / 2
        wave = components(case)
        self.x = np.linspace(0.0, L, samples)
        if model == "hydroelastic":
            self.c1 = plate_curvature(case, w, self.x)
            self.c2f = plate_curvature(case, 2.0 * w, self.x)
        elif model == "beam":
            self.c1 = free_beam_curvature(L, self.EI, m, wave["k"], w, self.x, g)
            self.c2f = free_beam_curvature(L, self.EI, m, wave["k2"], 2.0 * w, self.x, g)
        else:
            raise ValueError(f"model {model!r}: expected hydroelastic or beam")
        self.c2b = free_beam_curvature(L, self.EI, m, 2.0 * wave["k"], 2.0 * w, self.x, g)
        self.a, self.a2b, self.w = case["A"], case["A"] * wave["bound_ratio"], w
        self.t = np.linspace(0.0, 2.0 * math.pi / w, times, endpoint=False)[:, None]

    def tension(self, free_ratio, phase):
        """(x, largest top-fibre tension, largest bottom-fibre tension) over a period, in Pa."""
        c2 = self.a2b * self.c2b + self.a * free_ratio * np.exp(1j * phase) * self.c2f
        curvature = np.real(self.a * self.c1 * np.exp(-1j * self.w * self.t)
                            + c2 * np.exp(-2j * self.w * self.t))
        return self.x, self.fibre * (-curvature).max(axis=0), self.fibre * curvature.max(axis=0)


def peak(x, top, bottom):
    """(x of the largest tension, 'top' or 'bottom', that tension, (x_lo, x_hi) of the band of
    that fibre within NEAR_PEAK of it)."""
    i, j = int(np.argmax(top)), int(np.argmax(bottom))
    fibre, name, k = (top, "top", i) if top[i] >= bottom[j] else (bottom, "bottom", j)
    near = x[fibre >= (1.0 - NEAR_PEAK) * fibre[k]]
    return x[k], name, fibre[k], (near.min(), near.max())


def edge_phase(wave, edge_m):
    """The beat phase at a floe edge edge_m from the paddle, the free harmonic opposite to the
    bound one at the paddle."""
    return ((wave["k2"] - 2.0 * wave["k"]) * edge_m + math.pi) % (2.0 * math.pi)


def row(env, case, free_ratio, phase):
    xp, fibre, s, band = peak(*env.tension(free_ratio, phase))
    D = case["D"]
    return {"beat_phase_over_2pi": phase / (2.0 * math.pi), "peak_along_over_D": xp / D, "fibre": fibre,
            "peak_over_flexural_strength": s / case["sigma_f"],
            "within_1_percent_over_D": [band[0] / D, band[1] / D]}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a regular-wave case file, e.g. cases/paper/case_b.yaml")
    p.add_argument("--free-ratio", type=float, default=0.035,
                   help="free second harmonic amplitude over the wave's, a_2f / a (0.035)")
    p.add_argument("--phases", type=int, default=24, help="beat phases over one beat (24)")
    p.add_argument("--edges", default="", help="floe edges from the paddle / D, e.g. 8,9.3,29")
    p.add_argument("--model", default="hydroelastic", choices=("hydroelastic", "beam"),
                   help="the floe's answer to the free waves (hydroelastic)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    args = p.parse_args(argv)
    tool = "second_harmonic_envelope"
    if not (math.isfinite(args.free_ratio) and args.free_ratio >= 0.0):
        sys.exit(f"{tool}: --free-ratio {args.free_ratio:g}: expected a ratio >= 0")
    if args.phases < 1:
        sys.exit(f"{tool}: --phases {args.phases}: expected at least 1")
    try:
        edges = [float(v) for v in args.edges.split(",") if v.strip()]
    except ValueError:
        sys.exit(f"{tool}: --edges {args.edges!r}: expected distances in D separated by commas, e.g. 8,9.3,29")
    case = plate.case_from_yaml(args.case)
    D = case["D"]
    wave = components(case)
    try:
        env = Envelope(case, args.model)
    except (ValueError, RuntimeError, np.linalg.LinAlgError) as e:
        sys.exit(f"{tool}: {args.case}: {e}")
    rows = [row(env, case, args.free_ratio, 2.0 * math.pi * n / args.phases) for n in range(args.phases)]
    at_edges = [dict(row(env, case, args.free_ratio, edge_phase(wave, e * D)), edge_over_D=e) for e in edges]
    stokes = row(env, case, 0.0, 0.0)
    along = [r["peak_along_over_D"] for r in rows]
    size = [r["peak_over_flexural_strength"] for r in rows]
    out = {"case": case["name"], "model": args.model, "kD": wave["k"] * case["h"], "k2D": wave["k2"] * case["h"],
           "bound_ratio": wave["bound_ratio"], "free_ratio": args.free_ratio,
           "beat_length_over_D": wave["beat_length"] / D, "stokes_only": stokes,
           "peak_along_over_D_range": [min(along), max(along)],
           "peak_over_flexural_strength_range": [min(size), max(size)], "phases": rows, "edges": at_edges}
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"{case['name']} ({args.model}): k D = {out['kD']:.3f}, free k_2 D = {out['k2D']:.3f}, bound "
          f"a_2 / a = {out['bound_ratio']:.4f}, free a_2 / a = {args.free_ratio:g}, beat length "
          f"{out['beat_length_over_D']:.3f} D")
    band = stokes["within_1_percent_over_D"]
    print(f"  Stokes wave alone: largest tension at {stokes['peak_along_over_D']:.3f} D ({stokes['fibre']} "
          f"fibre), {stokes['peak_over_flexural_strength']:.3f} sigma_f; within 1% of it "
          f"{band[0]:.3f}-{band[1]:.3f} D")
    print("  edge from the paddle / D | beat phase / 2 pi | largest tension at x / D | within 1% / D | fibre  | / sigma_f")
    for r in at_edges + rows:
        edge = f"{r['edge_over_D']:g}" if "edge_over_D" in r else "-"
        lo, hi = r["within_1_percent_over_D"]
        print(f"  {edge:>24} | {r['beat_phase_over_2pi']:17.3f} | {r['peak_along_over_D']:24.3f} | "
              f"{lo:.3f}-{hi:.3f} | {r['fibre']:6} | {r['peak_over_flexural_strength']:.3f}")
    print(f"  over the beat: largest tension at {min(along):.3f}-{max(along):.3f} D from the up-wave edge, "
          f"{min(size):.3f}-{max(size):.3f} sigma_f")
    return 0


if __name__ == "__main__":
    sys.exit(main())
