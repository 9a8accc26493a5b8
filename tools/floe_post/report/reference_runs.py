"""The curves of two validation cases that hold a solver to a published or closed-form answer,
taken from a run's snapshots into its digest: the dam break's surge front
(cases/validation/dam_break.yaml, against Martin & Moyce 1952 and Koshizuka & Oka 1996) and
the oscillating plate's tip (cases/validation/oscillating_plate.yaml, against thin-plate
theory; docs/physics.md, "Reference solutions the tests use")."""
import glob
import math
import os

import h5py
import numpy as np
import yaml

from floe_post.run_folder import stress_pa

CANTILEVER_KL = 1.875  # the first clamped-free bending mode


def snapshot_files(runs, name, solver):
    return sorted(glob.glob(os.path.join(runs, name, "snapshots", f"{solver}_*.h5")))


def short(v):
    return float(f"{v:.6g}")


def run_case(runs, name):
    try:
        with open(os.path.join(runs, name, "case.yaml")) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        return {}


def dam_break_front(runs, name):
    """{"column_width_m", "dx_m", "front": [[T, Z], ...]}: Z = the front's distance from the back
    wall / a (the rightmost particle's centre plus dx / 2, as FluidValidation.DamBreak measures it),
    T = t sqrt(2 g / a), a the column's width; {} without fluid snapshots or the case's sizes."""
    fluid = run_case(runs, name).get("fluid") or {}
    water = fluid.get("water") or {}
    try:
        a, dx = float(water["length"]), float(fluid["dx"])
        x0, g = float(water.get("x0", 0.0)), float(fluid.get("gravity", 9.81))
    except (KeyError, TypeError, ValueError):
        return {}
    front = []
    for path in snapshot_files(runs, name, "fluid"):
        with h5py.File(path, "r") as h:
            t, x = float(h.attrs["time"]), h["x"][:]
        front.append([short(t * math.sqrt(2.0 * g / a)), short((x.max() + 0.5 * dx - x0) / a)])
    return {"column_width_m": a, "dx_m": dx, "front": front} if front else {}


def plate_theory(ice):
    """(period [s], tip amplitude [m]) of thin-plate theory for the case's cantilever: plane
    strain, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875; the initial tip speed is
    V_f c0, c0 = sqrt(K / rho) with K = E / (3 (1 - 2 nu)), so the tip swings V_f c0 / omega."""
    m, iv = ice["material"], ice["initial_velocity"]
    E, nu, rho = stress_pa(m["youngs_modulus"], "ice.material.youngs_modulus", "validation_report"), \
        float(m["poisson_ratio"]), float(m["density"])
    H, k = float(ice["floe"]["thickness"]), CANTILEVER_KL / float(iv["length"])
    omega = math.sqrt(E * H * H * k**4 / (12.0 * rho * (1.0 - nu * nu)))
    c0 = math.sqrt(E / (3.0 * (1.0 - 2.0 * nu)) / rho)
    return 2.0 * math.pi / omega, float(iv["amplitude"]) * c0 / omega


def plate_tip(runs, name):
    """{"tip": [[t_s, deflection_m], ...], "theory_period_s", "theory_amplitude_m"}: the mean
    vertical displacement of the particles within dx of the free end (as IceValidation's
    oscillating plate takes it), matched by id to the first snapshot; {} without ice snapshots or
    the case's plate."""
    ice = run_case(runs, name).get("ice") or {}
    files = snapshot_files(runs, name, "ice")
    try:
        period, amplitude = plate_theory(ice)
        tip_x = float(ice["initial_velocity"].get("clamp_x", 0.0)) + float(ice["initial_velocity"]["length"])
        dx = float(ice["dx"])
    except (KeyError, TypeError, ValueError, ZeroDivisionError, SystemExit):
        return {}
    if not files:
        return {}
    tip, y0, curve = None, None, []
    for path in files:
        with h5py.File(path, "r") as h:
            order = np.argsort(h["id"][:])
            t, x, y = float(h.attrs["time"]), h["x"][:][order], h["y"][:][order]
        if tip is None:
            tip = x > tip_x - dx
            y0 = y[tip].mean()
        curve.append([short(t), short(y[tip].mean() - y0)])
    return {"tip": curve, "theory_period_s": short(period), "theory_amplitude_m": short(amplitude)}


def reference_curves(runs, name):
    return {"dam_break": dam_break_front, "oscillating_plate": plate_tip}[name](runs, name)
