#!/usr/bin/python3
"""Linear hydroelastic estimate for a floe under a solitary wave: where does it break first?

The solitary wave of a solitary case (height H, Goring's piston: fluid_service/src/solitary_wave.cpp)
passes the floe's up-wave edge as eta(0, tau) = H sech^2(tau / T), T = D / (K c), K = sqrt(3 H /
4 D), c = sqrt(g (D + H)), tau = 0 when its crest is there. That record is written as a sum of
linear components (its Fourier transform, H T pi w T / sinh(pi w T / 2), sampled every
2 pi / period), and the floe, as tools/linear_floe_response.py's free plate, answers each.

What linear theory leaves out here: the wave's nonlinearity, which keeps a solitary wave's shape.
The components travel at their own linear speeds, so over the floe the crest falls and a tail of
short waves grows behind it (--json gives the crest's height at the floe's far end); and the
crest moves at the linear long-wave speed, not c. It also leaves out the overwash (the paper's
and our floe's freeboard is 0.44 dx).

It prints where and when the intact floe's surface tension peaks, and tools/linear_floe_response.py's
cascades of breaks (the strength at the surface, and the paper's reading at the particles, A.9),
with the parts free plates and with the breaks as hinges that carry shear: the first piece from
the up-wave edge is Fig. 19's L_f.

    tools/solitary_wave_envelope.py cases/paper/solitary_h015.yaml [--left-edge 8] [--json]

--left-edge: the floe's up-wave edge from the paddle in D, for the times t / sqrt(D/g) (default:
the case's; the reduced profile of tools/run_paper_validation.sh puts it at 8 D).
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

TOOL = "solitary_wave_envelope"
TANH_START = 3.8  # fluid::Config's default K lambda / D of Goring's trajectory


def case_from_yaml(path):
    """The floe and the solitary wave of a solitary case file, in SI units."""
    r = hydroelastic_floe.CaseReader(path, TOOL, "solitary")
    case = r.floe()
    case.update(lfr.particle_rows(r))
    w = "fluid.wavemaker."
    wavemaker = r.get("fluid.wavemaker")
    start = r.time(w + "start_time") if wavemaker.get("start_time") is not None else 0.0
    tanh_start = r.number(w + "tanh_start") if wavemaker.get("tanh_start") is not None else TANH_START
    case.update({"H": r.length(w + "height"), "start_time": start, "tanh_start": tanh_start,
                 "left_edge": r.length("ice.floe.left_edge")})
    return case


def crest(case):
    """(K, c [m/s], T [s]) of the case's solitary wave."""
    D, g, H = case["h"], case["g"], case["H"]
    K = math.sqrt(3.0 * H / (4.0 * D))
    c = math.sqrt(g * (D + H))
    return K, c, D / (K * c)


def crest_at_edge_time(case):
    """t [s] at which Goring's crest reaches the floe's up-wave edge: chi = (K / D)(c t - x -
    lambda) = 0 with lambda = tanh_start D / K, t counted from the paddle's start."""
    K, c, _ = crest(case)
    return case["start_time"] + (case["tanh_start"] * case["h"] / K + case["left_edge"]) / c


# Components above this fraction of the heave resonance w^2 = g / (rho_I th / rho_w) are left
# out: hydroelastic_floe.plate_roots refuses frequencies at or past it, and a solitary wave
# carries there (T w ~ 8 for H = 0.3 D) about 1e-4 of its spectrum's peak; 0.8 or 0.95 move the
# first break by at most 0.03 sqrt(D/g).
RESONANCE_FRACTION = 0.9


def spectrum(case, period_nd=100.0, tail=1e-5):
    """The record H sech^2(tau / T) at the floe's up-wave edge as linear components every
    2 pi / period, up to where the transform falls to `tail` of its value at w = 0 (or below
    the plate's heave resonance). The mean (w = 0: the floe's uniform rise) bends nothing and is
    left out."""
    _, _, T = crest(case)
    unit = math.sqrt(case["D"] / case["g"])
    dw = 2.0 * math.pi / (period_nd * unit)
    # pi q / 2 / sinh(pi q / 2) = tail, q = w T: bisect on q.
    lo, hi = 0.0, 100.0
    ratio = lambda q: (0.5 * math.pi * q) / math.sinh(0.5 * math.pi * q) if q > 0 else 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ratio(mid) > tail else (lo, mid)
    resonance = math.sqrt(case["g"] * 1000.0 / (case["rho_i"] * case["th"]))
    w_max = min(hi / T, RESONANCE_FRACTION * resonance)
    omega = dw * np.arange(1, int(w_max / dw) + 1)
    q = omega * T
    transform = case["H"] * T * math.pi * q / np.sinh(0.5 * math.pi * q)  # of H sech^2(tau / T)
    return lfr.Spectrum(omega, transform * dw / math.pi, case["h"], case["g"])


def estimate(case, samples=401, modes=40, period_nd=100.0):
    D, L = case["D"], case["L"]
    unit = math.sqrt(D / case["g"])
    _, c, T = crest(case)
    waves = spectrum(case, period_nd)
    # From the crest 5 T before the up-wave edge to 5 T after it passes the far end at c.
    tau_from, tau_to = -5.0 * T, L / c + 5.0 * T
    resp = lfr.PlateResponse(case, waves, samples=samples, modes=modes)
    stress, when, top = resp.tension_envelope(tau_from, tau_to)
    i = int(np.argmax(stress))
    sigma_f = case["sigma_f"]
    thresholds = {"surface": sigma_f * case.get("tension_over_sigma_f", 1.0), "particles": lfr.particle_threshold(case)}
    chip = lfr.CHIP_MARGIN_SPACINGS * case["dx"]
    t_edge = crest_at_edge_time(case)

    cascades = {k: lfr.breaks_summary(case, lfr.cascade(case, waves, v, tau_from, tau_to, chip, modes=modes))
                for k, v in thresholds.items()}
    hinged = {k: lfr.breaks_summary(case, lfr.hinged_cascade(case, waves, v, tau_from, tau_to, chip, modes=modes))
              for k, v in thresholds.items()}
    # The series leaves out the record's mean over its period, 2 H T / period: put back, the
    # crest's height where the floe ends.
    taus = np.linspace(tau_from, tau_to, 801)
    at_far_end = waves.elevation([L], taus)[:, 0] + 2.0 * case["H"] * T / (period_nd * unit)
    return {"case": case["name"], "H_over_D": case["H"] / D, "T_nd": T / unit,
            "components": len(waves.omega), "omega_max_nd": float(waves.omega.max() * unit),
            "crest_at_edge_t_nd": t_edge / unit, "left_edge_over_D": case["left_edge"] / D,
            "crest_at_far_end_over_H": float(at_far_end.max() / case["H"]),
            "peak_along_over_D": float(resp.x[i] / D), "peak_tau_nd": float(when[i] / unit),
            "peak_fibre": "top" if top[i] else "bottom", "peak_over_sigma_f": float(stress[i] / sigma_f),
            "particle_reading_over_sigma_f": thresholds["particles"] / sigma_f, "strength_at": case["strength_at"],
            "cascade": cascades, "hinged_cascade": hinged,
            "envelope": {"x_over_D": (resp.x / D).tolist(), "over_sigma_f": (stress / sigma_f).tolist()}}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a solitary-wave case file, e.g. cases/paper/solitary_h015.yaml")
    p.add_argument("--left-edge", type=float, help="the floe's up-wave edge from the paddle, in D")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON, the envelope included")
    args = p.parse_args(argv)
    case = case_from_yaml(args.case)
    if args.left_edge is not None:
        if not args.left_edge >= 0:
            sys.exit(f"{TOOL}: --left-edge {args.left_edge:g}: expected a distance from the paddle in D, 0 or more")
        case["left_edge"] = args.left_edge * case["D"]
    try:
        out = estimate(case, modes=args.modes)
    except (ValueError, RuntimeError, np.linalg.LinAlgError) as e:
        sys.exit(f"{TOOL}: {args.case}: {e}")
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    t0 = out["crest_at_edge_t_nd"]
    print(f"{out['case']}: H = {out['H_over_D']:g} D (T = {out['T_nd']:.2f} sqrt(D/g), {out['components']} components "
          f"up to w = {out['omega_max_nd']:.2f} sqrt(g/D)); Goring's crest at the up-wave edge "
          f"({out['left_edge_over_D']:g} D from the paddle) at t = {t0:.2f} sqrt(D/g); linear crest at the far "
          f"end {out['crest_at_far_end_over_H']:.3f} H.")
    print(f"  intact floe: largest surface tension {out['peak_over_sigma_f']:.2f} sigma_f at "
          f"{out['peak_along_over_D']:.3f} D ({out['peak_fibre']} fibre), t = {t0 + out['peak_tau_nd']:.2f}")
    for key, label in (("surface", "the tensile yield at the surface"),
                       ("particles", f"the particle reading ({out['particle_reading_over_sigma_f']:.2f} sigma_f at the surface)")):
        c = out["cascade"][key]
        used = " (this case's reading)" if key == out["strength_at"] else ""
        breaks = ", ".join(f"{x:.3f} D at t = {t0 + tau:.2f}" for tau, x in c["breaks"]) or "none"
        print(f"  breaking in turn at {label}{used}: {c['pieces']} piece(s), first piece {c['first_piece_over_D']:.3f} D; "
              f"breaks {breaks}; lengths {c['piece_lengths_over_D']} D")
        c = out["hinged_cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at t = {t0 + tau:.2f}" for tau, x in c["breaks"]) or "none"
        print(f"    the breaks as hinges (shear carried across): {c['pieces']} piece(s), first piece "
              f"{c['first_piece_over_D']:.3f} D; breaks {breaks}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
