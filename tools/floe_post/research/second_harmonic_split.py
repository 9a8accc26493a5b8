"""How much free second harmonic a run's piston sent out: the regular wave's 2-omega elevation
at three or more probes, split into the Stokes bound harmonic (wavenumber 2 k) and the free one
(k_2, the dispersion relation's root at 2 omega).

  tools/research.py second_harmonic_split RUN_DIR [--from T] [--to T] [--json]
                                         [--calibrate OTHER_RUN_DIR]

A piston driven by first-order theory sends out a free harmonic beside the bound one; the two
beat along the tank over 2 pi / (k_2 - 2 k). With Madsen's second-order control
(fluid.wavemaker.second_order: true) the free one should be gone. Over whole periods of the
wave in the window, the fundamental at the probes gives the incident amplitude a
(B_1(x) = A_I exp(-i k x) + A_R exp(i k x)) and the second harmonic gives
B_2(x) = A_b exp(-i 2 k x) + A_f exp(-i k_2 x), both by least squares. The tool prints a,
|A_b| / a against Stokes' k a (3 - s^2) / (4 s^3) (s = tanh k D), |A_f| / a, and the fit's rms
residual. The default window starts when the free harmonic's full height, which travels at its
group velocity from the end of the paddle's ramp, has reached the farthest probe.
--calibrate: two runs of the same wave whose pistons differ only in the 2-omega stroke (first
order, Madsen's, or a measured fluid.wavemaker.second_order_stroke / second_order_phase_deg)
give the free harmonic's linear response to the stroke, and from it the stroke and phase that
cancel it: the values to write into the case. Whatever else sends out a free harmonic (the
evanescent modes Madsen leaves out, the SPH near the paddle) is cancelled with it, at the
resolution of the two runs.
Times in sqrt(D/g). Run with Debian's /usr/bin/python3 (numpy, yaml).
"""
import argparse
import cmath
import json
import math
import sys

import numpy as np

from floe_post import run_folder
from floe_post.waves import group_velocity, harmonic, stokes_bound_ratio, wavenumber

TOOL = "second_harmonic_split"
MIN_PROBES = 3
MIN_CONDITION = 0.15  # smallest singular value / largest of a fit's matrix: probes that tell its waves apart


def madsen_stroke(height, kd, depth):
    """Madsen's (1971) X_2 of X_2 sin(2 omega t); the C++ piston's madsen_second_order_stroke
    (fluid_service/src/regular_wave.cpp), needed here to know a run's stroke."""
    s = math.sinh(kd)
    biesel = 2.0 * (math.cosh(2.0 * kd) - 1.0) / (math.sinh(2.0 * kd) + 2.0 * kd)
    return height * height / (32.0 * depth) * (3.0 * math.cosh(kd) / s**3 - 2.0 / biesel)


def read_case(run):
    where, depth, gravity, fluid, wm = run_folder.regular_wave_case(run, TOOL)
    xs = fluid.get("probes") or []
    if len(xs) < MIN_PROBES:
        sys.exit(f"{TOOL}: {where} has {len(xs)} probe(s) in fluid.probes; the split needs at least {MIN_PROBES}")
    w = {"depth": depth, "gravity": gravity,
         "height": run_folder.length_m(wm.get("height"), depth, "fluid.wavemaker.height", TOOL),
         "period": run_folder.time_s(wm.get("period"), depth, gravity, "fluid.wavemaker.period", TOOL),
         "start": run_folder.time_s(wm.get("start_time", 0.0), depth, gravity, "fluid.wavemaker.start_time", TOOL),
         "ramp": float(wm.get("ramp_periods", 3.0)),
         "second_order": bool(wm.get("second_order", False)),
         "x": np.array([run_folder.length_m(v, depth, f"fluid.probes[{i}]", TOOL) for i, v in enumerate(xs)]),
         "columns": [f"fluid_eta_{i}_m" for i in range(len(xs))]}
    omega = 2.0 * math.pi / w["period"]
    w["k"] = wavenumber(omega, depth, gravity)
    # The 2-omega stroke as a complex number X_2 exp(i phi) of X_2 sin(2 omega t + phi).
    w["madsen"] = w["second_order"] and "second_order_stroke" not in wm
    if not w["second_order"]:
        w["stroke2"] = 0j
    else:
        x2 = (run_folder.length_m(wm["second_order_stroke"], depth, "fluid.wavemaker.second_order_stroke", TOOL)
              if "second_order_stroke" in wm else madsen_stroke(w["height"], w["k"] * depth, depth))
        w["stroke2"] = cmath.rect(x2, math.radians(float(wm.get("second_order_phase_deg", 0.0))))
    w["k2"] = wavenumber(2.0 * omega, depth, gravity)
    w["cg2"] = group_velocity(2.0 * omega, depth, gravity)
    return w


def least_squares(b, x, wavenumbers, what):
    """Complex amplitudes c_j of b(x) = sum_j c_j exp(-i kappa_j x), and the rms residual."""
    m = np.exp(-1j * np.outer(x, wavenumbers))
    sv = np.linalg.svd(m, compute_uv=False)
    if sv[-1] < MIN_CONDITION * sv[0]:
        sys.exit(f"{TOOL}: the probes at {', '.join(f'{v:.4g}' for v in x)} m cannot tell the {what} apart "
                 f"(condition {sv[-1] / sv[0]:.3f} < {MIN_CONDITION}); expected probes spread over a larger part "
                 "of the beat length")
    c, *_ = np.linalg.lstsq(m, b, rcond=None)
    return c, float(np.sqrt(np.mean(np.abs(m @ c - b) ** 2)))


def split(t, etas, w, t0, periods):
    """The fits over `periods` whole wave periods from t0 (s): a dict of SI amplitudes."""
    T = w["period"]
    b1 = np.array([harmonic(t, e, t0, T, 1, periods) for e in etas])
    b2 = np.array([harmonic(t, e, t0, T, 2, periods) for e in etas])
    (a_inc, a_ref), res1 = least_squares(b1, w["x"], [w["k"], -w["k"]], "incident and reflected waves")
    (a_b, a_f), res2 = least_squares(b2, w["x"], [2.0 * w["k"], w["k2"]], "bound and free harmonics")
    a = abs(a_inc)
    turn = (a / a_inc) ** 2  # the free harmonic's phase against the wave's (twice its phase)
    return {"a_m": a, "free": a_f * turn / a, "reflection": abs(a_ref) / a, "bound_ratio": abs(a_b) / a, "free_ratio": abs(a_f) / a,
            "stokes_ratio": stokes_bound_ratio(w["k"], a, w["depth"]),
            "residual_ratio": res2 / a, "fundamental_residual_ratio": res1 / a}


def analyse(run, t_from=None, t_to=None):
    w = read_case(run)
    s = run_folder.read_series(run, ["t_s"] + w["columns"], TOOL, "the time series of a run with those probes")
    t = s["t_s"]
    unit = math.sqrt(w["depth"] / w["gravity"])
    T = w["period"]
    start = (w["start"] + w["ramp"] * T + w["x"].max() / w["cg2"]) if t_from is None else t_from * unit
    stop = t[-1] if t_to is None else min(t_to * unit, t[-1])
    periods = int(math.floor((stop - start) / T + 1e-9))
    if periods < 1:
        sys.exit(f"{TOOL}: the window t = {start / unit:.2f} to {stop / unit:.2f} sqrt(D/g) holds no whole period "
                 f"({T / unit:.3g}); the run has not reached it (give --from/--to)")
    out = split(t, [s[c] for c in w["columns"]], w, start, periods)
    out.update({"from": start / unit, "to": (start + periods * T) / unit, "periods": periods,
                "second_order": w["second_order"], "k_D": w["k"] * w["depth"], "k2_D": w["k2"] * w["depth"],
                "beat_length_D": 2.0 * math.pi / (w["k2"] - 2.0 * w["k"]) / w["depth"],
                "stroke2": w["stroke2"], "unit_m": w["depth"], "madsen": w["madsen"],
                "probes_D": [float(v / w["depth"]) for v in w["x"]], "height_D": w["height"] / w["depth"], "height_m": w["height"]})
    return out


def calibrate(a, b):
    """The 2-omega stroke that cancels the free harmonic, from two analyses whose strokes differ:
    (X_2 m, phase in degrees, the response G per metre of stroke)."""
    if abs(a["stroke2"] - b["stroke2"]) < 1e-12:
        sys.exit(f"{TOOL}: --calibrate: both runs have the same 2-omega stroke; expected two runs whose "
                 "pistons differ in it (e.g. second_order: false and true)")
    if abs(a["k_D"] - b["k_D"]) > 1e-9 or abs(a["height_D"] - b["height_D"]) > 1e-12:
        sys.exit(f"{TOOL}: --calibrate: the runs have different waves (k D {a['k_D']:.6g} and {b['k_D']:.6g}, "
                 f"H {a['height_D']:.6g} D and {b['height_D']:.6g} D); expected the same wave")
    g = (b["free"] - a["free"]) / (b["stroke2"] - a["stroke2"])
    c = a["stroke2"] - a["free"] / g
    return abs(c), math.degrees(math.atan2(c.imag, c.real)), g


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--from", dest="t_from", type=float, default=None, help="window start, sqrt(D/g)")
    p.add_argument("--to", dest="t_to", type=float, default=None, help="window end, sqrt(D/g)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--calibrate", metavar="OTHER_RUN", default=None,
                   help="a run of the same wave with another 2-omega stroke: print the stroke that cancels the free harmonic")
    a = p.parse_args(argv)
    r = analyse(a.run, a.t_from, a.t_to)
    if a.calibrate:
        o = analyse(a.calibrate, a.t_from, a.t_to)
        x2, phase, g = calibrate(r, o)
        D = r["unit_m"]
        if a.json:
            print(json.dumps({"second_order_stroke_D": x2 / D, "second_order_phase_deg": phase,
                              "free_ratio": [r["free_ratio"], o["free_ratio"]]}, indent=1))
            return 0
        for run, x in ((a.run, r), (a.calibrate, o)):
            print(f"{run}: 2-omega stroke {abs(x['stroke2']) / D:.4g} D at "
                  f"{math.degrees(math.atan2(x['stroke2'].imag, x['stroke2'].real)):.1f} deg: free |A_f| / a = "
                  f"{x['free_ratio']:.4f}")
        print(f"the free harmonic's response: {abs(g) * D:.4g} a per D of stroke")
        print(f"cancelling stroke: second_order_stroke: {x2 / D:.4g} D, second_order_phase_deg: {phase:.1f}")
        return 0
    if a.json:
        r = {k: v for k, v in r.items() if not isinstance(v, complex)}
        print(json.dumps(r, indent=1))
        return 0
    x2, phase = abs(r["stroke2"]) / r["unit_m"], math.degrees(math.atan2(r["stroke2"].imag, r["stroke2"].real))
    control = (("second-order (Madsen 1971)" if r["madsen"] else "second-order (a measured stroke)") +
               f" piston, X_2 = {x2:.4g} D at {phase:.1f} deg" if r["second_order"] else "first-order piston")
    print(f"{a.run}: {control}, H = {r['height_D']:.4g} D, k D = {r['k_D']:.4g}, free k_2 D = "
          f"{r['k2_D']:.4g}, beat length {r['beat_length_D']:.3g} D; probes at "
          f"{', '.join(f'{v:.4g}' for v in r['probes_D'])} D")
    print(f"window t = {r['from']:.2f} to {r['to']:.2f} sqrt(D/g) ({r['periods']} period(s))")
    print(f"incident amplitude a = {r['a_m']:.5g} m, 2 a / H = {2.0 * r['a_m'] / r['height_m']:.3f} "
          f"(K_R {r['reflection']:.3f})")
    print(f"bound harmonic |A_b| / a = {r['bound_ratio']:.4f} (Stokes {r['stokes_ratio']:.4f})")
    print(f"free harmonic  |A_f| / a = {r['free_ratio']:.4f}")
    print(f"rms residual of the split / a = {r['residual_ratio']:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
