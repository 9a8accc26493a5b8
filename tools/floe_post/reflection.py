"""The incident and reflected regular wave at two probes of a run (the two-probe method of
Goda & Suzuki 1976), period by period.

The wave at the probes is A_I cos(omega t - k x) + A_R cos(omega t + k x) at the wavemaker's
frequency, k from the linear dispersion relation (floe_post.waves). Over each whole period from
a start (default: when the full-height wave reaches the farther probe at the linear group
velocity, after the ramp) the fundamental's complex amplitude at each probe gives A_I and A_R:
the incident height 2 |A_I| against the case's height H, and the reflection coefficient
K_R = |A_R| / |A_I|. In a tank whose piston reflects, what the floe reflects comes back as a
second incident wave: the incident height drifts from H once that has happened.
"""
import math
import sys

import numpy as np

from floe_post import run_folder
from floe_post.waves import group_velocity, harmonic, wavenumber

TOOL = "wave_reflection"
MIN_SIN = 0.2  # |sin(k dl)| below this the two equations are nearly one (dl near a half wavelength)


def separate(b1, b2, x1, x2, k):
    """(A_I, A_R) from B_p = A_I exp(-i k x_p) + A_R exp(i k x_p) at the two probes."""
    det = 2j * math.sin(k * (x2 - x1))
    a_inc = (b1 * np.exp(1j * k * x2) - b2 * np.exp(1j * k * x1)) / det
    a_ref = (b2 * np.exp(-1j * k * x1) - b1 * np.exp(-1j * k * x2)) / det
    return a_inc, a_ref


def read_wave(run, probes):
    """The case's regular wave and the two probes: a dict of SI values."""
    where, depth, gravity, fluid, wm = run_folder.regular_wave_case(
        run, TOOL, " (the two-probe separation works at one frequency)")
    xs = fluid.get("probes") or []
    i, j = probes
    if not (0 <= i < len(xs) and 0 <= j < len(xs) and i != j):
        sys.exit(f"{TOOL}: {where} has {len(xs)} probe(s) in fluid.probes; --probes {i},{j} needs two different "
                 "ones of them")
    w = {"depth": depth, "gravity": gravity,
         "height": run_folder.length_m(wm.get("height"), depth, "fluid.wavemaker.height", TOOL),
         "period": run_folder.time_s(wm.get("period"), depth, gravity, "fluid.wavemaker.period", TOOL),
         "start": run_folder.time_s(wm.get("start_time", 0.0), depth, gravity, "fluid.wavemaker.start_time", TOOL),
         "ramp": float(wm.get("ramp_periods", 0.0)),
         "x": (run_folder.length_m(xs[i], depth, f"fluid.probes[{i}]", TOOL),
               run_folder.length_m(xs[j], depth, f"fluid.probes[{j}]", TOOL)),
         "columns": (f"fluid_eta_{i}_m", f"fluid_eta_{j}_m")}
    omega = 2.0 * math.pi / w["period"]
    w["k"] = wavenumber(omega, depth, gravity)
    w["cg"] = group_velocity(omega, depth, gravity)
    return w


def read_series(run, columns):
    s = run_folder.read_series(run, ("t_s",) + tuple(columns), TOOL, "the time series of a run with those probes")
    return s["t_s"], s[columns[0]], s[columns[1]]


def periods(run, probes=(0, 1), t_from=None, t_to=None):
    """The wave and [(t0_s, H_I_m, K_R)] for each whole period of the window."""
    w = read_wave(run, probes)
    x1, x2 = w["x"]
    s = math.sin(w["k"] * (x2 - x1))
    if abs(s) < MIN_SIN:
        sys.exit(f"{TOOL}: the probes at {x1 / w['depth']:.4g} D and {x2 / w['depth']:.4g} D are "
                 f"{abs(x2 - x1) * w['k'] / (2 * math.pi):.3g} wavelengths apart (|sin k dl| = {abs(s):.2f}); the "
                 f"separation needs a spacing away from a whole number of half wavelengths (|sin k dl| >= {MIN_SIN})")
    t, e1, e2 = read_series(run, w["columns"])
    unit = math.sqrt(w["depth"] / w["gravity"])
    T = w["period"]
    start = w["start"] + w["ramp"] * T + max(x1, x2) / w["cg"] if t_from is None else t_from * unit
    stop = t[-1] if t_to is None else min(t_to * unit, t[-1])
    rows = []
    t0 = start
    while t0 + T <= stop + 1e-12 * T:
        a_inc, a_ref = separate(harmonic(t, e1, t0, T), harmonic(t, e2, t0, T), x1, x2, w["k"])
        rows.append((t0, 2.0 * abs(a_inc), abs(a_ref) / abs(a_inc) if abs(a_inc) > 0 else float("nan")))
        t0 += T
    return w, start, stop, rows
