"""A floe under a solitary wave by linear hydroelastic theory: where and when it breaks first,
and its first piece (Fig. 19's L_f).

The solitary wave of a solitary case (height H, Goring's piston: fluid_service/src/solitary_wave.cpp)
passes the floe's up-wave edge as eta(0, tau) = H sech^2(tau / T), T = D / (K c), K = sqrt(3 H /
4 D), c = sqrt(g (D + H)), tau = 0 when its crest is there. That record is written as a sum of
linear components (its Fourier transform, H T pi w T / sinh(pi w T / 2), sampled every
2 pi / period), and the floe, as floe_post.floe_response's free plate, answers each.

What linear theory leaves out here: the wave's nonlinearity, which keeps a solitary wave's shape.
The components travel at their own linear speeds, so over the floe the crest falls and a tail of
short waves grows behind it (estimate gives the crest's height at the floe's far end); and the
crest moves at the linear long-wave speed, not c. It also leaves out the overwash (the paper's
and our floe's freeboard is 0.44 dx).
"""
import math

import numpy as np

from floe_post import floe_response as lfr
from floe_post.run_folder import CaseReader

TOOL = "solitary_wave_envelope"
TANH_START = 3.8  # fluid::Config's default K lambda / D of Goring's trajectory


def case_from_yaml(path):
    """The floe and the solitary wave of a solitary case file, in SI units."""
    r = CaseReader(path, TOOL, "solitary")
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
# out: floe_post.plate.plate_roots refuses frequencies at or past it, and a solitary wave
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
