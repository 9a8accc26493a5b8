"""How closely does a shorter tank make a focused case's group at its floe? A linear estimate.

A focused case's piston makes N components phased to focus at (x_f, t_f), t from the paddle's
start (fluid_service/src/focused_wave.cpp). In linear theory the field near the focus is a
function of x - x_f and t - t_f alone, so a tank with the floe, and the focus, nearer the paddle
makes the same linear group at the floe, but for two things this tool puts numbers on:
- the paddle's cosine ramp: a component reaches x only r(t - x / c_g) of its height, so a focus
  too soon after the ramp lacks the slow, short components that had to leave the paddle first;
- the floe's reflection (floe_post.plate, per component), which the piston, a wall,
  sends back at the floe after a round trip of 2 e, e the floe's distance from the paddle
  (once: the second pass, R^2, is left out).
Each geometry's open-water field over the floe, tau = t - t_f from --from to --to, is held to
the case file's own geometry (the paper's tank) at the same points of the floe; the largest
difference over the floe and the window is given in units of A_f. Left out: the far end's
sponge, which reflects a little of what passes the floe, and the piston's spurious free
second-order waves, which travel slower than the group and so reach a floe near the paddle
sooner (a second-order effect of the group's steepness).

    tools/research.py focused_tank_geometry cases/paper/focused_a010.yaml \\
        --geometry "left_edge=4 x_focus=5.875 t_focus=33 ramp_periods=1" [--geometry ...] [--from -9 --to 2]

Lengths in D, times in sqrt(D/g), t_focus from the paddle's start as in the case file.
"""
import argparse
import copy
import math
import sys

import numpy as np

from floe_post import floe_response as lfr
from floe_post import focused as fge
from floe_post import plate
from floe_post.run_folder import CaseReader
from floe_post.waves import group_velocity

TOOL = "focused_tank_geometry"
KEYS = ("left_edge", "x_focus", "t_focus", "ramp_periods")
DEFAULT_RAMP_PERIODS = 3.0  # the fluid service's default (config.hpp)


def case_from_yaml(path):
    """The floe, the group and the case file's own geometry (SI units; the ramp in periods of the
    band's centre, as make_wavemaker reads it)."""
    case = fge.case_from_yaml(path)
    r = CaseReader(path, TOOL, "focused")
    w = "fluid.wavemaker."
    given = (r.get("fluid.wavemaker") or {}).get("ramp_periods") is not None
    ramp = r.number(w + "ramp_periods", -1e-12) if given else DEFAULT_RAMP_PERIODS
    case["geometry"] = {"left_edge": r.length("ice.floe.left_edge"), "x_focus": r.length(w + "x_focus"),
                        "t_focus": r.time(w + "t_focus"), "ramp_periods": ramp}
    return case


def parse_geometry(text, case):
    """'left_edge=4 x_focus=6 t_focus=33 ramp_periods=1' (D, sqrt(D/g)) -> SI, the case's own
    values for keys left out."""
    g = dict(case["geometry"])
    D, unit = case["D"], math.sqrt(case["D"] / case["g"])
    seen = set()
    for item in text.split():
        key, sep, value = item.partition("=")
        if not sep or key not in KEYS:
            raise ValueError(f"geometry item {item!r}: expected KEY=VALUE with KEY one of {', '.join(KEYS)}")
        if key in seen:
            raise ValueError(f"geometry item {item!r}: {key} given twice")
        seen.add(key)
        try:
            v = float(value)
        except ValueError:
            raise ValueError(f"geometry item {item!r}: {value!r} is not a number") from None
        if key == "ramp_periods":
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"geometry item {item!r}: expected a finite value >= 0")
        elif not (math.isfinite(v) and v > 0):
            raise ValueError(f"geometry item {item!r}: expected a finite positive value")
        g[key] = v * {"left_edge": D, "x_focus": D, "t_focus": unit, "ramp_periods": 1.0}[key]
    if not 0.0 <= g["x_focus"] - g["left_edge"] <= case["L"]:
        raise ValueError(f"the focus {g['x_focus'] / D:g} D lies off the floe "
                         f"({g['left_edge'] / D:g}-{(g['left_edge'] + case['L']) / D:g} D)")
    return g


class Group:
    """The case's components with their group velocities and the floe's reflection of each."""

    def __init__(self, case, modes=20):
        omega = 2.0 * np.pi * fge.frequencies(case)
        self.spec = lfr.Spectrum(omega, np.full(len(omega), case["A_f"] / case["components"]), case["h"], case["g"])
        h = case["h"]
        self.cg = np.array([group_velocity(w, h, case["g"]) for w in omega])
        self.R = np.array([plate.solve(case["L"], h, case["th"], case["E"], case["nu"],
                                                   case["rho_i"], w, modes)["R"] for w in omega])
        self.ramp_time = 2.0 / (case["f_min"] + case["f_max"])  # periods of the band's centre

    def only(self, indices):
        """A copy with only the components at `indices` (their k, c_g and R as computed here)."""
        i = np.atleast_1d(indices)
        part = copy.copy(self)
        part.spec = copy.copy(self.spec)
        part.spec.omega, part.spec.amplitude, part.spec.k = self.spec.omega[i], self.spec.amplitude[i], self.spec.k[i]
        part.cg, part.R = self.cg[i], self.R[i]
        return part

    def ramp(self, t_gen, periods):
        """The paddle's cosine ramp at each component's generation time [s]."""
        length = periods * self.ramp_time
        if length <= 0.0:
            return (t_gen > 0.0).astype(float)
        c = np.clip(t_gen / length, 0.0, 1.0)
        return np.where(t_gen <= 0.0, 0.0, 0.5 * (1.0 - np.cos(np.pi * c)))

    def field(self, s, tau, geometry, ramp=True, reflection=True):
        """eta [m] at s = x - x_f [m] (an array) and tau = t - t_f [s]."""
        g = geometry
        s = np.asarray(s, float)
        x, t = g["x_focus"] + s, g["t_focus"] + tau
        k, w, a = self.spec.k[:, None], self.spec.omega[:, None], self.spec.amplitude.real[:, None]
        cg = self.cg[:, None]
        phase = k * s[None, :] - w * tau
        r = self.ramp(t - x[None, :] / cg, g["ramp_periods"]) if ramp else 1.0
        eta = (a * r * np.cos(phase)).sum(0)
        if reflection:  # back from the floe's up-wave edge e to the wall and on: path 2 e + x
            e = g["left_edge"]
            back = self.R[:, None] * np.exp(1j * (phase + 2.0 * k * e))
            rb = self.ramp(t - (x[None, :] + 2.0 * e) / cg, g["ramp_periods"]) if ramp else 1.0
            eta = eta + (a * rb * back.real).sum(0)
        return eta


def deviation(case, group, geometry, reference, tau_from, tau_to, samples=61, steps=221):
    """The largest |eta - eta_reference| at the same points of the floe over tau in [from, to]
    [s] (so a focus moved along the floe counts), and the largest |eta - ideal| (no ramp, no
    reflection, the geometry's own focus), both in units of A_f."""
    along = np.linspace(0.0, case["L"], samples)
    s = along - (geometry["x_focus"] - geometry["left_edge"])
    s_ref = along - (reference["x_focus"] - reference["left_edge"])
    worst_ref = worst_ideal = 0.0
    for tau in np.linspace(tau_from, tau_to, steps):
        eta = group.field(s, tau, geometry)
        worst_ref = max(worst_ref, float(np.abs(eta - group.field(s_ref, tau, reference)).max()))
        worst_ideal = max(worst_ideal, float(np.abs(eta - group.field(s, tau, geometry, False, False)).max()))
    return worst_ref / case["A_f"], worst_ideal / case["A_f"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a focused-wave case file, e.g. cases/paper/focused_a010.yaml")
    p.add_argument("--geometry", action="append", default=[], help="'left_edge=.. x_focus=.. t_focus=.. ramp_periods=..'")
    p.add_argument("--from", dest="tau_from", type=float, default=-9.0, help="t - t_f, sqrt(D/g) (-9)")
    p.add_argument("--to", dest="tau_to", type=float, default=2.0, help="t - t_f, sqrt(D/g) (2)")
    args = p.parse_args(argv)
    if not args.tau_from < args.tau_to:
        sys.exit(f"{TOOL}: --from {args.tau_from:g} --to {args.tau_to:g}: expected from < to")
    case = case_from_yaml(args.case)
    D, unit = case["D"], math.sqrt(case["D"] / case["g"])
    try:
        geometries = [parse_geometry(text, case) for text in args.geometry]
    except ValueError as e:
        sys.exit(f"{TOOL}: --geometry: {e}")
    group = Group(case)
    ref = case["geometry"]
    print(f"{case['name']}: t - t_f from {args.tau_from:g} to {args.tau_to:g} sqrt(D/g); |R| of the floe "
          f"{abs(group.R).min():.2f}-{abs(group.R).max():.2f} over the band")
    print("  left edge / D | x_f / D | t_f / sqrt(D/g) | ramp / periods | reflection back after / sqrt(D/g) "
          "| vs the case file's tank / A_f | vs the ideal group / A_f")
    for g in [ref] + geometries:
        back = 2.0 * g["left_edge"] / group.cg / unit
        dev_ref, dev_ideal = deviation(case, group, g, ref, args.tau_from * unit, args.tau_to * unit)
        print(f"  {g['left_edge'] / D:13.3f} | {g['x_focus'] / D:7.3f} | {g['t_focus'] / unit:15.2f} | "
              f"{g['ramp_periods']:14.2f} | {back.min():11.1f}-{back.max():.1f} | {dev_ref:29.3f} | {dev_ideal:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
