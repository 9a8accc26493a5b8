"""What the interface looked like when the floe yielded, from a run's per-step time series.

  tools/research.py yield_events RUN_DIR [--window 0.2] [--jump 0.05] [--from T]

For the first plastic strain, the first step past 0.1 (the paper's breakup indicator) and every
later rise of the largest accumulated plastic strain by more than --jump within --window (the
step where the rise is complete; the next is looked for a window later): the
time, and over the --window before it the closest fluid-ice approach (in dx), the largest
near-ice fluid and dummy pressures, each with its time, and the rms of the fast part of the
fluid force on the floe (oscillations quicker than 0.05 sqrt(D/g), where water stranded on the
floe shows first, docs/coupling.md). The same quantities over the run before the first yield
(from --from, default the wavemaker's start, to a window before it) give the baseline: if the
yield follows an approach, a pressure or a fast force far outside it, a local event, not the
wave's bending, started it. Also the largest principal stress of the floe before the first
yield, where it was (along the floe from its up-wave edge as it lay at t = 0) and when.
Times in sqrt(D/g), lengths in D; D from the run's case.yaml. Needs the per-step columns
fluid_ice_gap_min_over_dx, fluid_near_ice_fluid_pressure_max_Pa, fluid_dummy_pressure_max_Pa,
ice_max_principal_stress_Pa and ice_max_principal_stress_x_m (runs from before they were added
lack them). Where the run also wrote fluid_near_ice_fluid_pressure_max_x_m, the
largest near-ice pressure is placed: x / D in the tank, of the ice particle whose support held it
(a droplet on the floe's top shows as a spike at one end, docs/coupling.md).
Run with Debian's /usr/bin/python3 (numpy, yaml).
"""
import argparse
import sys

import numpy as np

from floe_post import run_folder

NEEDED = ["t_s", "max_plastic_strain", "force_x_N", "force_y_N", "fluid_ice_gap_min_over_dx", "fluid_near_ice_fluid_pressure_max_Pa",
          "fluid_dummy_pressure_max_Pa", "ice_max_principal_stress_Pa", "ice_max_principal_stress_x_m"]


FAST_SPAN = 0.05  # sqrt(D/g): force oscillations faster than about 20 per sqrt(D/g) are "fast"


def read_case(run):
    """(D, g, floe's up-wave edge in m, wavemaker start in s) from the run's case.yaml."""
    case = run_folder.load_case(run, "yield_events")
    where = f"{run}/case.yaml"
    if "left_edge" not in ((case.get("ice") or {}).get("floe") or {}):  # the depth: depth_and_gravity
        sys.exit(f"yield_events: {where} lacks the depth (units: D or run.depth) or ice.floe.left_edge; "
                 "expected the folder of a coupled run")
    depth, gravity = run_folder.depth_and_gravity(case, "yield_events", where)
    edge = run_folder.length_m(case["ice"]["floe"]["left_edge"], depth, "ice.floe.left_edge", "yield_events")
    start = ((case.get("fluid") or {}).get("wavemaker") or {}).get("start_time", 0.0)
    start_s = run_folder.time_s(start, depth, gravity, "fluid.wavemaker.start_time", "yield_events")
    return depth, gravity, edge, start_s


def read_series(run):
    return run_folder.read_series(run, NEEDED, "yield_events", "the time series of a coupled run with the per-step "
                                  "interface and stress diagnostics")


def high_pass(values, t, span):
    """values minus their mean over the rows within span/2 of each row's time (macro steps
    shrink in impacts, so the window is in time, not in rows)."""
    c = np.concatenate([[0.0], np.cumsum(values)])
    lo = np.searchsorted(t, t - 0.5 * span, side="left")
    hi = np.searchsorted(t, t + 0.5 * span, side="right")
    return values - (c[hi] - c[lo]) / (hi - lo)


def pressure_place(s, k, depth):
    """', x.xx D' (tank x of the largest near-ice pressure at row k) where the run wrote it."""
    x = s.get("fluid_near_ice_fluid_pressure_max_x_m")
    return "" if x is None or np.isnan(x[k]) else f", {x[k] / depth:.2f} D"


def window_stats(s, mask):
    """Closest approach, largest pressures (with their row index) and the rms of the force's
    fast part over the rows in mask."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return None
    # NaN: no fluid near the ice at that step (a floe out of the water), not a contact.
    gap = s["fluid_ice_gap_min_over_dx"][idx]
    pf = s["fluid_near_ice_fluid_pressure_max_Pa"][idx]
    pd = s["fluid_dummy_pressure_max_Pa"][idx]
    if np.isnan(gap).all():
        return None
    return {"gap": (np.nanmin(gap), idx[np.nanargmin(gap)]), "p_fluid": (np.nanmax(pf), idx[np.nanargmax(pf)]),
            "p_dummy": (np.nanmax(pd), idx[np.nanargmax(pd)]), "p_fluid_median": float(np.nanmedian(pf)),
            "fast": float(np.sqrt(np.mean(s["fast_force"][idx] ** 2)))}


def events(s, window, jump):
    """Row indices of the first strain, the first past 0.1, and each later rise by > jump."""
    eps, t = s["max_plastic_strain"], s["t"]
    out = []
    first = np.flatnonzero(eps > 0)
    if first.size:
        out.append(("first plastic strain", first[0]))
    past = np.flatnonzero(eps >= 0.1)
    if past.size:
        out.append(("strain past 0.1", past[0]))
        # The rise over the window ending at each row; after an event the next is looked for
        # a window later, so one rise is one event.
        rise = eps - eps[np.searchsorted(t, t - window, side="left")]
        last = t[past[0]]
        while True:
            later = np.flatnonzero((t >= last + window) & (rise > jump))
            if not later.size:
                break
            k = later[0]
            out.append((f"strain rose by > {jump}", k))
            last = t[k]
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--window", type=float, default=0.2, help="sqrt(D/g) looked at before each event")
    p.add_argument("--jump", type=float, default=0.05, help="rise of the largest plastic strain that counts")
    p.add_argument("--from", dest="t0", type=float, default=None, help="baseline start, sqrt(D/g)")
    a = p.parse_args(argv)
    depth, gravity, edge, start_s = read_case(a.run)
    s = read_series(a.run)
    unit = (depth / gravity) ** 0.5
    s["t"] = s["t_s"] / unit
    t0 = a.t0 if a.t0 is not None else start_s / unit
    t = s["t"]
    # The coupling's flexural instability shows first as a fast oscillation of the fluid force
    # on the floe; slower than FAST_SPAN it is the wave's own load.
    s["fast_force"] = np.hypot(high_pass(s["force_x_N"], t, FAST_SPAN), high_pass(s["force_y_N"], t, FAST_SPAN))
    print(f"{a.run}: {len(t)} macro steps to t = {t[-1]:.2f} sqrt(D/g); floe edge at {edge / depth:.3g} D")
    found = events(s, a.window, a.jump)
    first_yield_t = t[found[0][1]] if found else np.inf
    base = window_stats(s, (t >= t0) & (t < first_yield_t - a.window))
    if base is None and np.any((t >= t0) & (t < first_yield_t - a.window)):
        print("baseline: no fluid near the ice")
    if base:
        print(f"baseline t = {t0:.2f} to {min(first_yield_t - a.window, t[-1]):.2f}: closest approach "
              f"{base['gap'][0]:.3f} dx at t = {t[base['gap'][1]]:.3f}; near-ice fluid pressure median "
              f"{base['p_fluid_median']:.0f} Pa, largest {base['p_fluid'][0]:.0f} Pa at t = {t[base['p_fluid'][1]]:.3f}"
              f"{pressure_place(s, base['p_fluid'][1], depth)}; "
              f"largest dummy pressure {base['p_dummy'][0]:.0f} Pa at t = {t[base['p_dummy'][1]]:.3f}; "
              f"fast force rms {base['fast']:.3g} N/m")
    sig = s["ice_max_principal_stress_Pa"]
    # Along the floe as it lay at t = 0 where the run wrote it; else the tank x from the initial edge.
    along = s["ice_max_principal_stress_along_m"] if "ice_max_principal_stress_along_m" in s \
        else s["ice_max_principal_stress_x_m"] - edge
    pre = np.flatnonzero((t >= t0) & (t < first_yield_t))
    if pre.size:
        k = pre[sig[pre].argmax()]
        print(f"largest principal stress before the first yield: {sig[k] / 1e3:.1f} kPa at "
              f"{along[k] / depth:.2f} D from the edge, t = {t[k]:.3f}")
    if not found:
        print("no plastic strain yet")
        return 0
    print("event                      t      eps_p | window before it: closest dx (t)   p_fluid Pa (t, x)    "
          "p_dummy Pa (t)   fast force N/m | sigma_1 kPa at x/D")
    for name, k in found:
        w = window_stats(s, (t >= t[k] - a.window) & (t <= t[k]))
        if w is None:
            print(f"{name:24s} {t[k]:8.3f} {s['max_plastic_strain'][k]:7.3g} | no fluid near the ice in the window")
            continue
        print(f"{name:24s} {t[k]:8.3f} {s['max_plastic_strain'][k]:7.3g} | {w['gap'][0]:6.3f} ({t[w['gap'][1]]:.3f})  "
              f"{w['p_fluid'][0]:8.0f} ({t[w['p_fluid'][1]]:.3f}{pressure_place(s, w['p_fluid'][1], depth)})  "
              f"{w['p_dummy'][0]:8.0f} ({t[w['p_dummy'][1]]:.3f})  "
              f"{w['fast']:9.3g} | "
              f"{sig[k] / 1e3:5.1f} at {along[k] / depth:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
