"""How far a crack in the floe has opened, and whether water has come into it, per ice snapshot
of a run: the separation model's effect (paper Section 5.1.6, Fig. 17) as numbers.

At a place ALONG the floe (from its up-wave edge), the pairs of ice particles that were
horizontal neighbours on the start lattice (one row, dx apart) within dx of the place are the
pairs across the crack; a crack need not run straight down, so each row's opening is the
largest of its pairs' (a pair's length now minus dx). Per snapshot: the smallest and the largest
row opening (the smallest is the opening through the whole thickness) and the fluid particles
in the openings: those inside a pair's segment, more than dx/2 from both of its ends and within
dx/2 of the segment's line.

The place defaults to the run's first fracture event (fracture_events.csv), else its breaking
point (summary.json). The first ice snapshot must be the start lattice (snapshot 0 at t = 0).
"""
import csv
import json
import os
import sys

import numpy as np

from floe_post import run_folder

TOOL = "crack_opening"


def crack_place(run):
    """(along / D, what it is) of the run's first fracture event, else its breaking point; None."""
    path = os.path.join(run, "fracture_events.csv")
    if os.path.exists(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if rows:
            return float(rows[0]["along_over_D"]), "first fracture event"
    try:
        with open(os.path.join(run, "summary.json")) as f:
            bp = json.load(f).get("breaking_point_over_D")
    except (OSError, ValueError):
        bp = None
    return (bp, "breaking point") if bp is not None else None


def snapshot_pairs(run):
    """The (ice, fluid) snapshot files of RUN in order."""
    folder = os.path.join(run, "snapshots")
    try:
        names = os.listdir(folder)
    except OSError as e:
        sys.exit(f"{TOOL}: {e}; expected RUN_DIR/snapshots with ice_*.h5 and fluid_*.h5")
    ice = sorted(n for n in names if n.startswith("ice_") and n.endswith(".h5"))
    if not ice:
        sys.exit(f"{TOOL}: {folder} has no ice_*.h5 snapshots")
    return [(os.path.join(folder, n), os.path.join(folder, "fluid_" + n[4:])) for n in ice]


def pairs_across(x0, y0, place_x, dx):
    """{row: [(i, j), ...]}: start-lattice horizontal neighbours (x0[j] = x0[i] + dx, one row)
    within dx of place_x, i.e. x0[i] < place_x + dx and x0[j] > place_x - dx."""
    rows = {}
    for i in np.flatnonzero((x0 < place_x + dx) & (x0 > place_x - 2.0 * dx)):
        j = np.flatnonzero((np.abs(y0 - y0[i]) < 0.1 * dx) & (np.abs(x0 - x0[i] - dx) < 0.1 * dx))
        if j.size:
            # Rows sit at half-integer multiples of dx: key them from the lowest row.
            rows.setdefault(int(np.rint((y0[i] - y0.min()) / dx)), []).append((int(i), int(j[0])))
    return rows


def opening_at(ice_x, ice_y, rows, dx, fx=None, fy=None):
    """(smallest row opening, largest row opening, fluid particles in the openings; None
    without the fluid's positions)."""
    row_open, inside = [], set()
    for pairs in rows.values():
        best = -np.inf
        for i, j in pairs:
            ex, ey = ice_x[j] - ice_x[i], ice_y[j] - ice_y[i]
            length = float(np.hypot(ex, ey))
            best = max(best, length - dx)
            if fx is None or length <= 2.0 * dx:  # no room for a fluid particle between the ends
                continue
            ux, uy = ex / length, ey / length
            along = (fx - ice_x[i]) * ux + (fy - ice_y[i]) * uy
            across = -(fx - ice_x[i]) * uy + (fy - ice_y[i]) * ux
            hit = (along > 0.5 * dx) & (along < length - 0.5 * dx) & (np.abs(across) < 0.5 * dx)
            inside.update(np.flatnonzero(hit).tolist())
        row_open.append(best)
    return min(row_open), max(row_open), (None if fx is None else len(inside))


def opening_series(run, along_over_d=None, every=1, last_only=False):
    """(place along / D, what it is, dx in m, [(t / sqrt(D/g), smallest, largest opening in m,
    fluid in it or None without a fluid snapshot), ...]) over the run's snapshots (the last one
    only, with last_only); exits naming what is missing. Particles are matched by id."""
    import h5py
    case = run_folder.load_case(run, TOOL)
    depth, gravity = run_folder.depth_and_gravity(case, TOOL)
    try:
        dx = run_folder.length_m(case["fluid"]["dx"], depth, "fluid.dx", TOOL)
        edge = run_folder.length_m(case["ice"]["floe"]["left_edge"], depth, "ice.floe.left_edge", TOOL)
    except (KeyError, TypeError):
        sys.exit(f"{TOOL}: {run}/case.yaml has no fluid.dx or ice.floe.left_edge; expected the case of a coupled run")
    what = "given"
    if along_over_d is None:
        found = crack_place(run)
        if found is None:
            sys.exit(f"{TOOL}: {run} has no fracture event and no breaking point; give the place with --at ALONG_OVER_D")
        along_over_d, what = found
    files = snapshot_pairs(run)
    with h5py.File(files[0][0], "r") as h:
        if float(h.attrs.get("time", 0.0)) != 0.0:
            sys.exit(f"{TOOL}: {files[0][0]} is not the start (t = {h.attrs['time']} s); expected snapshot 0 at t = 0")
        ids0 = h["id"][:]
        order = np.argsort(ids0)
        ids0, x0, y0 = ids0[order], h["x"][:][order], h["y"][:][order]
    pairs = pairs_across(x0, y0, edge + along_over_d * depth, dx)
    if not pairs:
        sys.exit(f"{TOOL}: no ice particles on both sides of {along_over_d:g} D from the up-wave edge; "
                 f"expected a place inside the floe")
    t_unit = np.sqrt(depth / gravity)
    rows = []
    for ice_file, fluid_file in (files[-1:] if last_only else files[::every]):
        with h5py.File(ice_file, "r") as h:
            ids = h["id"][:]
            order = np.argsort(ids)
            if not np.array_equal(ids[order], ids0):
                sys.exit(f"{TOOL}: {ice_file} holds other ice particles than {files[0][0]}; expected the same ids")
            t = float(h.attrs.get("time", "nan"))
            ix, iy = h["x"][:][order], h["y"][:][order]
        fx = fy = None
        if os.path.exists(fluid_file):
            with h5py.File(fluid_file, "r") as h:
                # The solvers sum their own steps, so their clocks differ in the last digits.
                if abs(float(h.attrs.get("time", t)) - t) > 1e-6 * max(1.0, abs(t)):
                    sys.exit(f"{TOOL}: {fluid_file} is at t = {h.attrs['time']} s, its ice snapshot at {t} s")
                fx, fy = h["x"][:], h["y"][:]
        lo, hi, wet = opening_at(ix, iy, pairs, dx, fx, fy)
        rows.append((t / t_unit, lo, hi, wet))
    return along_over_d, what, dx, rows
