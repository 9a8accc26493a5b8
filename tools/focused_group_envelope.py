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

A piece count, under stated assumptions: the floe breaks where and when a piece first reaches
the strength, and each part goes on as a free plate of its own in the same incident group. The
neighbours' scattering is left out, and each new piece takes its steady (frequency-domain)
answer at once, with no transient. A break closer than 4 dx to a piece's end would cut off a
chip (floe::ice::kChipMarginSpacings) and is not looked for.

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
from second_harmonic_envelope import wavenumber  # noqa: E402

TOOL = "focused_group_envelope"
CHIP_MARGIN_SPACINGS = 4.0  # floe::ice::kChipMarginSpacings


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
    at = ((r.doc.get("ice") or {}).get("material") or {}).get("flexural_strength_at", "particles")
    if at not in ("particles", "surface"):
        sys.exit(f"{TOOL}: {path}: ice.material.flexural_strength_at = {at!r}: expected particles or surface")
    # The ice's own spacing where the case gives one, as the ice service builds the floe.
    dx = r.length("ice.dx") if (r.doc.get("ice") or {}).get("dx") is not None else r.length("fluid.dx")
    case.update({"A_f": r.length(w + "amplitude"), "components": int(components), "f_min": f_min,
                 "f_max": f_max, "focus_along": r.length(w + "x_focus") - r.length("ice.floe.left_edge"),
                 "dx": dx, "rows": max(1, math.floor(case["th"] / dx + 0.5)), "strength_at": at})
    return case


def piece_case(case, start, length):
    """The part [start, start + length] of the floe [m from its up-wave edge] as a floe of its own."""
    return dict(case, L=length, focus_along=case["focus_along"] - start)


def frequencies(case):
    """The components' frequencies [Hz], as the piston makes them."""
    n = case["components"]
    if n == 1:
        return np.array([0.5 * (case["f_min"] + case["f_max"])])
    return np.linspace(case["f_min"], case["f_max"], n)


class GroupResponse:
    """The floe's curvature under the group, from each component's plate solution; x from the
    floe's up-wave edge, tau = t - t_f."""

    def __init__(self, case, samples=401, modes=40):
        self.case = case
        self.x = np.linspace(0.0, case["L"], samples)
        self.omega = 2.0 * np.pi * frequencies(case)
        g, h = case["g"], case["h"]
        self.k = np.array([wavenumber(w, h, g) for w in self.omega])
        a = case["A_f"] / case["components"]
        rows = []
        for w, k in zip(self.omega, self.k):
            sol = hydroelastic_floe.solve(case["L"], h, case["th"], case["E"], case["nu"], case["rho_i"], w,
                                          modes, g=g)
            # Per metre of incident elevation e^{i k x - i w t}; the component's elevation at the
            # edge is a cos(-k focus_along - w tau).
            rows.append(a * np.exp(-1j * k * case["focus_along"]) * sol["deflection"](self.x, 2) / 1j)
        self.curvature_amplitudes = np.array(rows)  # components x samples
        self.stress_per_curvature = sol["EI"] * 6.0 / case["th"] ** 2  # E' th / 2

    def curvature(self, tau):
        """w''(x, tau) for each tau [s]: times x samples."""
        phase = np.exp(-1j * np.outer(np.atleast_1d(tau), self.omega))
        return (phase @ self.curvature_amplitudes).real

    def curvature_in_time(self, tau_from, tau_to, steps_per_period=40):
        """(taus, w'' at them: times x samples) over [tau_from, tau_to] [s], in chunks of about
        200 times, steps_per_period samples to the shortest component's period."""
        dt = 2.0 * np.pi / self.omega.max() / steps_per_period
        taus = np.arange(tau_from, tau_to + 0.5 * dt, dt)
        for chunk in np.array_split(taus, max(1, len(taus) // 200)):
            yield chunk, self.curvature(chunk)

    def tension_envelope(self, window_s, steps_per_period=40):
        """The largest surface tension at each x over tau in [-window, window] [Pa], and the
        tau [s] and fibre ('top' when hogging) of each."""
        best = np.zeros_like(self.x)
        when = np.zeros_like(self.x)
        top = np.zeros(self.x.shape, bool)
        for chunk, kappa in self.curvature_in_time(-window_s, window_s, steps_per_period):
            i = np.abs(kappa).argmax(axis=0)
            value = self.stress_per_curvature * np.abs(kappa[i, np.arange(len(self.x))])
            better = value > best
            best[better] = value[better]
            when[better] = chunk[i][better]
            top[better] = kappa[i, np.arange(len(self.x))][better] < 0.0
        return best, when, top


def first_exceedance(case, start, length, threshold, tau_from, tau_to, margin, samples=201, modes=40):
    """When and where the piece [start, start + length] of the floe (from its up-wave edge [m])
    first reaches `threshold` [Pa] of surface tension farther than `margin` [m] from its ends,
    for tau in [tau_from, tau_to] [s]: (tau, x along the whole floe) or None."""
    resp = GroupResponse(piece_case(case, start, length), samples, modes)
    inner = (resp.x >= margin) & (resp.x <= length - margin)
    if not inner.any():
        return None
    for chunk, kappa in resp.curvature_in_time(tau_from, tau_to):
        stress = resp.stress_per_curvature * np.abs(kappa) * inner
        hit = np.nonzero(stress.max(axis=1) >= threshold)[0]
        if len(hit):
            j = hit[0]
            return float(chunk[j]), float(start + resp.x[int(np.argmax(stress[j]))])
    return None


def cascade(case, threshold, window_s, min_piece_m, most=24, modes=40):
    """Breaks the floe where and when a piece first reaches the threshold, then treats each part
    as a free plate of its own in the same incident group (its neighbours' scattering left out)
    from that time on, until no piece reaches it. Returns the breaks [(tau [s], x [m])], in time;
    raises RuntimeError past `most` breaks."""
    pieces = [(0.0, case["L"], -window_s)]  # start, length, the time it came to be
    breaks = []
    cache = {}
    while True:
        best = None
        for start, length, born in pieces:
            key = (start, length, born)
            if key not in cache:
                cache[key] = first_exceedance(case, start, length, threshold, born, window_s, min_piece_m,
                                              modes=modes)
            hit = cache[key]
            if hit and (best is None or hit[0] < best[0][0]):
                best = (hit, key)
        if best is None:
            break
        if len(breaks) == most:
            raise RuntimeError(f"the cascade passed {most} breaks: a strength or an amplitude far from the paper's?")
        (tau, x), (start, length, born) = best
        breaks.append((tau, x))
        pieces.remove((start, length, born))
        pieces += [(start, x - start, tau), (x, start + length - x, tau)]
    return sorted(breaks)


def zones(x, stress, threshold):
    """[(begin, end, peak x)] of the stretches where stress >= threshold [m]."""
    out, begin = [], None
    for j, above in enumerate(stress >= threshold):
        if above and begin is None:
            begin = j
        if begin is not None and (not above or j == len(x) - 1):
            end = j if above else j - 1
            peak = begin + int(np.argmax(stress[begin:end + 1]))
            out.append((float(x[begin]), float(x[end]), float(x[peak])))
            begin = None
    return out


def estimate(case, window_nd=20.0, samples=401, modes=40):
    D = case["D"]
    unit = math.sqrt(D / case["g"])
    resp = GroupResponse(case, samples, modes)
    stress, when, top = resp.tension_envelope(window_nd * unit)
    i = int(np.argmax(stress))
    sigma_f = case["sigma_f"]
    # The outer particle row's centre lies half a spacing inside the built floe's surface.
    particles = sigma_f / (1.0 - 1.0 / case["rows"]) if case["rows"] > 1 else math.inf
    thresholds = {"surface": sigma_f, "particles": particles}

    def in_d(z):
        return [[round(b / D, 4), round(e / D, 4), round(p / D, 4)] for b, e, p in z]

    chip = CHIP_MARGIN_SPACINGS * case["dx"]
    broken = {k: cascade(case, v, window_nd * unit, chip, modes=modes) for k, v in thresholds.items()}

    def pieces(breaks):
        xs = sorted(x for _, x in breaks)
        edges = [0.0] + xs + [case["L"]]
        return {"pieces": len(xs) + 1, "breaks": [[round(t / unit, 3), round(x / D, 4)] for t, x in breaks],
                "piece_lengths_over_D": [round((b - a) / D, 4) for a, b in zip(edges, edges[1:])]}

    return {"case": case["name"], "A_f_over_D": case["A_f"] / D, "focus_along_over_D": case["focus_along"] / D,
            "cascade": {k: pieces(v) for k, v in broken.items()},
            "peak_along_over_D": float(resp.x[i] / D), "peak_tau_nd": float(when[i] / unit),
            "peak_fibre": "top" if top[i] else "bottom", "peak_over_sigma_f": float(stress[i] / sigma_f),
            "particle_reading_over_sigma_f": particles / sigma_f, "strength_at": case["strength_at"],
            "zones_over_D": {k: in_d(zones(resp.x, stress, v)) for k, v in thresholds.items()},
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
    for key, label in (("surface", "sigma_f at the surface"),
                       ("particles", f"the particle reading ({out['particle_reading_over_sigma_f']:.2f} sigma_f at the surface)")):
        z = out["zones_over_D"][key]
        used = " (this case's reading)" if key == out["strength_at"] else ""
        spans = ", ".join(f"{b:.3f}-{e:.3f} D (peak {pk:.3f})" for b, e, pk in z) or "none"
        print(f"  reaching {label}{used}: {len(z)} place(s): {spans}")
        c = out["cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at {t:+.2f}" for t, x in c["breaks"]) or "none"
        print(f"    breaking in turn, each piece a free plate from its break on: {c['pieces']} piece(s); "
              f"breaks (x, t - t_f): {breaks}; lengths {c['piece_lengths_over_D']} D")
    return 0


if __name__ == "__main__":
    sys.exit(main())
