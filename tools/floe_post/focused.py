"""A floe under a focused wave group by linear hydroelastic theory: where and when it bends
most, and how many pieces it breaks into (Fig. 22).

The group of a focused case (N equal components a_n = A_f / N, frequencies evenly over
[f_min, f_max], phased to focus at (x_f, t_f), as fluid_service/src/focused_wave.cpp makes it)
meets the case's floe as a free thin elastic plate (floe_post.plate). Each component is solved
on its own, with the waves the floe reflects and radiates, and the curvatures are summed in
time. The surface tension over the group's passage, and where it reaches the strength: sigma_f
at the surface, and the paper's reading at the particles (A.9), under which the outer particle
row, dx / 2 inside the surface, must reach sigma_f (about sigma_f / (1 - dx / th) at the
surface; docs/ice-model.md). A piece count by floe_post.floe_response's cascades: the floe
breaks where and when a piece first reaches the strength, and each part goes on as a free plate
of its own in the same group; or each break is a hinge that carries shear and the floe stays one
plate.
"""
import math
import sys

import numpy as np

from floe_post import floe_response as lfr
from floe_post.run_folder import CaseReader

TOOL = "focused_group_envelope"


def case_from_yaml(path):
    """The floe and the group of a focused case file, in SI units."""
    r = CaseReader(path, TOOL, "focused")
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
    """floe_response's cascade under the group, tau in [-window, window]."""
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
