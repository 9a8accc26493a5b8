#!/usr/bin/python3
"""Linear hydroelastic estimate for a floe under a focused wave group: where does it bend most?

The group of a focused case (N equal components a_n = A_f / N, frequencies evenly over
[f_min, f_max], phased to focus at (x_f, t_f), as fluid_service/src/focused_wave.cpp makes it)
meets the case's floe as a free thin elastic plate (tools/hydroelastic_floe.py). Each component
is solved on its own, with the waves the floe reflects and radiates, and the curvatures are
summed in time. It prints where and when the intact floe's surface tension over the group's
passage peaks, and the stretches of the floe where it reaches the strength (--json adds the
whole envelope): sigma_f at the surface, and the paper's reading at the particles (A.9), under
which the outer particle row, dx / 2 inside the surface, must reach sigma_f (about sigma_f /
(1 - dx / th) at the surface; docs/ice-model.md).

A piece count by tools/linear_floe_response.py's cascades: the floe breaks where and when a piece
first reaches the strength, and each part goes on as a free plate of its own in the same group;
or each break is a hinge that carries shear and the floe stays one plate.

    tools/focused_group_envelope.py cases/paper/focused_a010.yaml [--focus-along 2] [--json]

--focus-along: the focus's distance from the floe's up-wave edge in D (default: the case's
x_focus - left_edge; the reduced profile of tools/run_paper_validation.sh puts it at 2 D).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hydroelastic_floe  # noqa: E402
import linear_floe_response as lfr  # noqa: E402

TOOL = "focused_group_envelope"


def case_from_yaml(path):
    """The floe and the group of a focused case file, in SI units."""
    r = hydroelastic_floe.CaseReader(path, TOOL, "focused")
    case = r.floe()
    w = "fluid.wavemaker."
    components = r.number(w + "components", 0.0)
    if components != int(components):
        sys.exit(f"{TOOL}: {path}: {w}components = {components:g}: expected a whole number")
    f_min, f_max = r.number(w + "f_min"), r.number(w + "f_max")
    if f_max < f_min:
        sys.exit(f"{TOOL}: {path}: {w}f_max = {f_max:g} below f_min = {f_min:g}: expected f_min <= f_max")
    case.update(lfr.particle_rows(r))
    case.update({"A_f": r.length(w + "amplitude"), "components": int(components), "f_min": f_min,
                 "f_max": f_max, "focus_along": r.length(w + "x_focus") - r.length("ice.floe.left_edge")})
    return case


def frequencies(case):
    """The components' frequencies [Hz], as the piston makes them."""
    n = case["components"]
    if n == 1:
        return np.array([0.5 * (case["f_min"] + case["f_max"])])
    return np.linspace(case["f_min"], case["f_max"], n)


def spectrum(case):
    """The group's components, each of amplitude A_f / N at the focus x_f: at the floe's up-wave
    edge a e^{-i k x_f}, with tau = t - t_f."""
    omega = 2.0 * np.pi * frequencies(case)
    group = lfr.Spectrum(omega, np.full(len(omega), case["A_f"] / case["components"]), case["h"], case["g"])
    group.amplitude *= np.exp(-1j * group.k * case["focus_along"])
    return group


class GroupResponse(lfr.PlateResponse):
    """The floe's curvature under the group; x from the floe's up-wave edge, tau = t - t_f."""

    def __init__(self, case, samples=401, modes=40):
        super().__init__(case, spectrum(case), samples=samples, modes=modes)

    def tension_envelope(self, window_s, steps_per_period=40):
        """The largest surface tension at each x over tau in [-window, window] [Pa], and the
        tau [s] and fibre ('top' when hogging) of each."""
        return super().tension_envelope(-window_s, window_s, steps_per_period)


def cascade(case, threshold, window_s, min_piece_m, most=24, modes=40):
    """tools/linear_floe_response.py's cascade under the group, tau in [-window, window]."""
    return lfr.cascade(case, spectrum(case), threshold, -window_s, window_s, min_piece_m, most, modes)


def estimate(case, window_nd=20.0, samples=401, modes=40):
    D = case["D"]
    unit = math.sqrt(D / case["g"])
    resp = GroupResponse(case, samples, modes)
    stress, when, top = resp.tension_envelope(window_nd * unit)
    i = int(np.argmax(stress))
    sigma_f = case["sigma_f"]
    particles = lfr.particle_threshold(case)
    thresholds = {"surface": sigma_f * case.get("tension_over_sigma_f", 1.0), "particles": particles}

    def in_d(z):
        return [[round(b / D, 4), round(e / D, 4), round(p / D, 4)] for b, e, p in z]

    chip = lfr.CHIP_MARGIN_SPACINGS * case["dx"]
    broken = {k: cascade(case, v, window_nd * unit, chip, modes=modes) for k, v in thresholds.items()}
    group = spectrum(case)
    hinged = {k: lfr.hinged_cascade(case, group, v, -window_nd * unit, window_nd * unit, chip,
                                    modes=modes) for k, v in thresholds.items()}

    return {"case": case["name"], "A_f_over_D": case["A_f"] / D, "focus_along_over_D": case["focus_along"] / D,
            "cascade": {k: lfr.breaks_summary(case, v) for k, v in broken.items()},
            "hinged_cascade": {k: lfr.breaks_summary(case, v) for k, v in hinged.items()},
            "peak_along_over_D": float(resp.x[i] / D), "peak_tau_nd": float(when[i] / unit),
            "peak_fibre": "top" if top[i] else "bottom", "peak_over_sigma_f": float(stress[i] / sigma_f),
            "particle_reading_over_sigma_f": particles / sigma_f, "strength_at": case["strength_at"],
            "zones_over_D": {k: in_d(lfr.zones(resp.x, stress, v)) for k, v in thresholds.items()},
            "envelope": {"x_over_D": (resp.x / D).tolist(), "over_sigma_f": (stress / sigma_f).tolist()}}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a focused-wave case file, e.g. cases/paper/focused_a010.yaml")
    p.add_argument("--focus-along", type=float, help="the focus from the floe's up-wave edge, in D")
    p.add_argument("--window", type=float, default=20.0, help="t - t_f from -W to W, in sqrt(D/g) (20)")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON, the envelope included")
    args = p.parse_args(argv)
    case = case_from_yaml(args.case)
    if args.focus_along is not None:
        case["focus_along"] = args.focus_along * case["D"]
    if not args.window > 0:
        sys.exit(f"{TOOL}: --window {args.window:g}: expected a positive time in sqrt(D/g)")
    try:
        out = estimate(case, args.window, modes=args.modes)
    except (ValueError, RuntimeError, np.linalg.LinAlgError) as e:
        sys.exit(f"{TOOL}: {args.case}: {e}")
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"{out['case']}: A_f = {out['A_f_over_D']:g} D, focus {out['focus_along_over_D']:.3f} D from the "
          f"up-wave edge. Largest surface tension {out['peak_over_sigma_f']:.2f} sigma_f at "
          f"{out['peak_along_over_D']:.3f} D ({out['peak_fibre']} fibre), t - t_f = {out['peak_tau_nd']:+.2f} sqrt(D/g).")
    for key, label in (("surface", "the tensile yield at the surface"),
                       ("particles", f"the particle reading ({out['particle_reading_over_sigma_f']:.2f} sigma_f at the surface)")):
        z = out["zones_over_D"][key]
        used = " (this case's reading)" if key == out["strength_at"] else ""
        spans = ", ".join(f"{b:.3f}-{e:.3f} D (peak {pk:.3f})" for b, e, pk in z) or "none"
        print(f"  reaching {label}{used}: {len(z)} place(s): {spans}")
        c = out["cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at {t:+.2f}" for t, x in c["breaks"]) or "none"
        print(f"    breaking in turn, each piece a free plate from its break on: {c['pieces']} piece(s); "
              f"breaks (x, t - t_f): {breaks}; lengths {c['piece_lengths_over_D']} D")
        c = out["hinged_cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at {t:+.2f}" for t, x in c["breaks"]) or "none"
        print(f"    the breaks as hinges (shear carried across): {c['pieces']} piece(s); breaks (x, t - t_f): {breaks}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
