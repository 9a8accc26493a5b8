"""A run's digest: every number the validation report shows of a run, taken from its output
folder into one JSON object, so that the report can be written again once the folder is gone."""
import datetime
import json
import math
import os
import platform

import h5py
import numpy as np
import yaml

from floe_post import cracks, reflection, solitary
from floe_post.report.reference_runs import reference_curves
from floe_post.report.runs import REFERENCE_RUNS, SEPARATION

SUMMARY_KEYS = ("status", "depth_m", "fracture_length_over_D", "pieces", "piece_lengths_m",
                "fracture_events", "t_end_nd", "wall_seconds", "fragments", "max_plastic_strain",
                "breaking_point_over_D", "t_end_s", "cracks", "through_cracks", "pieces_by_cracks",
                "piece_lengths_by_cracks_m", "floe_length_m")


def load(runs, name):
    path = os.path.join(runs, name, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None



def progress(runs, name):
    """How far the run's timeseries.csv got: {"t", "unit", "macro_step", "max_plastic_strain"}, or None."""
    try:
        with open(os.path.join(runs, name, "timeseries.csv")) as f:
            header = f.readline().strip().split(",")
            last = None
            for line in f:
                if line.strip():
                    last = line
    except OSError:
        return None
    if not last:
        return None
    row = dict(zip(header, last.strip().split(",")))
    t = row.get("t_nd") or row.get("t_s")
    return {"t": float(t), "unit": " sqrt(D/g)" if "t_nd" in row else " s",
            "macro_step": row.get("macro_step"),
            "max_plastic_strain": float(row.get("max_plastic_strain", "nan"))}



def wall_seconds(runs, name, summary):
    try:
        with open(os.path.join(runs, name + ".legs")) as f:
            legs = [float(x) for x in f.read().split()]
        if legs:
            return sum(legs), len(legs)
    except (OSError, ValueError):
        pass
    return (summary or {}).get("wall_seconds"), 1



def started(runs, name):
    """When tools/run_paper_validation.sh started the run (RUNS/NAME.started, UTC), or None."""
    try:
        with open(os.path.join(runs, name + ".started")) as f:
            return f.read().strip() or None
    except OSError:
        return None



def first_plastic(runs, name, depth):
    """(t / sqrt(D/g), x / D) of the first step with any plastic strain, x being where the floe's
    largest principal stress was on the step before (along the floe from its up-wave edge as it
    lay at t = 0): where the stress reached the yield surface first. From timeseries.csv; None
    without a yield, a depth or the columns (runs older than ice_max_principal_stress_along_m)."""
    if not depth:
        return None
    try:
        with open(os.path.join(runs, name, "timeseries.csv")) as f:
            header = f.readline().strip().split(",")
            t_col, e_col, x_col = (header.index(k) for k in ("t_s", "max_plastic_strain", "ice_max_principal_stress_along_m"))
            before = None
            for line in f:
                row = line.strip().split(",")
                if len(row) != len(header):
                    continue
                if float(row[e_col]) > 0:
                    x = float((before or row)[x_col])
                    return float(row[t_col]) / (depth / 9.81) ** 0.5, x / depth
                before = row
    except (OSError, ValueError):
        return None
    return None



def incident_wave(runs, name, before_nd=None):
    """The wave that reached the floe, from the two probes up-wave of it (floe_post.reflection):
    {"periods", "from_nd", "height_ratio": [mean, min, max], "reflection"} over the whole periods
    after the full-height wave passed the farther probe and before `before_nd` (the first yield),
    or None (not a regular wave, probes or periods missing)."""
    try:
        w, start, _, rows = reflection.periods(os.path.join(runs, name))
    except SystemExit:
        return None
    unit = (w["depth"] / w["gravity"]) ** 0.5
    rows = [r for r in rows if before_nd is None or (r[0] + w["period"]) / unit <= before_nd]
    if not rows:
        return None
    ratios = [r[1] / w["height"] for r in rows]
    return {"periods": len(rows), "from_nd": start / unit,
            "height_ratio": [sum(ratios) / len(ratios), min(ratios), max(ratios)],
            "reflection": sum(r[2] for r in rows) / len(rows)}



def ice_snapshots(runs, name):
    """Yields (time_s, x, plastic strain, sxx) of each ice snapshot in order."""
    folder = os.path.join(runs, name, "snapshots")
    try:
        files = sorted(f for f in os.listdir(folder) if f.startswith("ice_") and f.endswith(".h5"))
    except OSError:
        return
    for f in files:
        with h5py.File(os.path.join(folder, f), "r") as h:
            sxx = h["sxx"][:] if "sxx" in h else None
            yield float(h.attrs.get("time", "nan")), h["x"][:], h["plastic_strain"][:], sxx


SITE_GAP = 0.1  # D: yield places further apart than this along the floe are separate sites



def yield_sites(x, e, strain, gap):
    """The strain-weighted centre of each group of particles with e >= strain, a group ending
    where the next such particle is more than `gap` further along x. In order of x."""
    hot = np.flatnonzero(e >= strain)
    hot = hot[np.argsort(x[hot])]
    groups = np.split(hot, np.flatnonzero(np.diff(x[hot]) > gap) + 1)
    return [float((x[g] * e[g]).sum() / e[g].sum()) for g in groups]



def first_yield(runs, name, depth, strain=0.1):
    """The first ice snapshot whose accumulated plastic strain reaches `strain` (the paper's
    breaking indicator, Section 5.1.2), the largest tensile sxx in the snapshots before it, and
    where the strain ended up largest (the crack, when the yield spread over several places first).
    Returns {"yield": (t / sqrt(D/g), [x / D of each yield site]) or None,
    "peak": (t / sqrt(D/g), x / D, sxx Pa) or None,
    "crack": (t / sqrt(D/g), x / D, eps_p) of the last snapshot past `strain`, or None};
    x is from the floe's up-wave edge in that snapshot (for the yield: the strain-weighted centre
    of each site, a site being particles past `strain` less than SITE_GAP apart along the floe;
    for the crack: the particle with the largest strain)."""
    result = {"yield": None, "peak": None, "crack": None}
    if not depth:
        return result
    unit = (depth / 9.81) ** 0.5
    for t, x, e, sxx in ice_snapshots(runs, name):
        if e.max() >= strain:
            k = int(e.argmax())
            result["crack"] = (t / unit, float(x[k] - x.min()) / depth, float(e[k]))
            if result["yield"] is None:
                result["yield"] = (t / unit, [c / depth for c in yield_sites(x - x.min(), e, strain, SITE_GAP * depth)])
        elif sxx is not None and (result["peak"] is None or sxx.max() > result["peak"][2]):
            k = int(sxx.argmax())
            result["peak"] = (t / unit, float(x[k] - x.min()) / depth, float(sxx[k]))
    return result



def run_case(runs, name):
    """The run's own case.yaml (the case with its --set overrides) as a dict, or None."""
    try:
        with open(os.path.join(runs, name, "case.yaml")) as f:
            return yaml.safe_load(f)
    except (OSError, ValueError):
        return None



def depth_of(case):
    """units: D of a case dict, or None."""
    return float(((case or {}).get("units") or {}).get("D", 0) or 0) or None



def case_depth(runs, name):
    return depth_of(run_case(runs, name))



def length_over_d(value, depth):
    """A case file's length ("12 D" or metres) in units of D; None when it cannot be read."""
    text = str(value).strip()
    try:
        if text.endswith("D"):
            return float(text[:-1])
        return float(text) / depth if depth else None
    except ValueError:
        return None



def geometry(runs, name):
    """(dx / D, tank length / D) from the run's own case.yaml."""
    case = run_case(runs, name)
    if case is None:
        return None, None
    depth = depth_of(case)
    fluid = case.get("fluid") or {}
    return length_over_d(fluid.get("dx"), depth), length_over_d((fluid.get("tank") or {}).get("length"), depth)



def focus_along(runs, name):
    """Where a focused group's focus lies along the floe at the start, from its up-wave edge, / D
    (x_focus - ice.floe.left_edge of the run's case.yaml); None for other waves."""
    case = run_case(runs, name) or {}
    wavemaker = (case.get("fluid") or {}).get("wavemaker") or {}
    if wavemaker.get("type") != "focused":
        return None
    depth = depth_of(case)
    x_focus = length_over_d(wavemaker.get("x_focus"), depth)
    edge = length_over_d(((case.get("ice") or {}).get("floe") or {}).get("left_edge"), depth)
    return None if x_focus is None or edge is None else x_focus - edge



def crest_at_edge(runs, name):
    """When Goring's crest of a solitary run reaches its floe's up-wave edge, / sqrt(D/g), from
    the run's case.yaml (floe_post.solitary); None for other waves."""
    wavemaker = ((run_case(runs, name) or {}).get("fluid") or {}).get("wavemaker") or {}
    if wavemaker.get("type") != "solitary":
        return None
    try:
        case = solitary.case_from_yaml(os.path.join(runs, name, "case.yaml"))
    except (SystemExit, ValueError, TypeError, KeyError, AttributeError):
        return None
    return solitary.crest_at_edge_time(case) / math.sqrt(case["D"] / case["g"])



def opening_last(runs, name):
    """The last snapshot's crack opening (floe_post.cracks) at the first fracture event of
    the pair's run with separation when that run is in RUNS too (both runs of a pair at one
    place), else at the run's own first fracture event or breaking point: {place_over_D, t,
    smallest_over_dx, largest_over_dx, fluid (None: no fluid snapshot)}; None for a run outside
    SEPARATION, or without snapshots or a place, or with a snapshot being written."""
    if not any(name in pair for pair in SEPARATION):
        return None
    try:
        with_sep = cracks.crack_place(os.path.join(runs, name.replace("_no_separation", "")))
        place = with_sep[0] if with_sep and with_sep[1] == "first fracture event" else None
        place, _, dx, rows = cracks.opening_series(os.path.join(runs, name), place, last_only=True)
    except (SystemExit, OSError, KeyError, ValueError):
        return None
    t, lo, hi, wet = rows[-1]
    return {"place_over_D": place, "t": t, "smallest_over_dx": lo / dx, "largest_over_dx": hi / dx, "fluid": wet}



def paper_run_fields(runs, name, summary):
    """What the report shows of a paper case's run beside its summary: its resolution and tank,
    the first yield and the peak tension before it, the crack, the incident wave, the crack
    opening of a separation pair and where the focus or the solitary crest met the floe."""
    depth = (summary or {}).get("depth_m") or case_depth(runs, name)
    dx, tank = geometry(runs, name)
    fy = first_yield(runs, name, depth)
    fp = first_plastic(runs, name, depth)
    return {"dx_over_D": dx, "tank_over_D": tank, "first_plastic": fp,
            "first_yield": fy["yield"], "peak_tension": fy["peak"],
            "crack": fy["crack"], "incident_wave": incident_wave(runs, name, fp[0] if fp else None),
            "opening": opening_last(runs, name), "focus_along_over_D": focus_along(runs, name),
            "crest_at_edge_nd": crest_at_edge(runs, name)}


def digest(runs, name):
    """Everything the report shows of the run folder RUNS/NAME, or None when it has neither a
    summary nor a time series. It names the run and the machine, never the folder's path."""
    summary = load(runs, name)
    prog = progress(runs, name)
    if summary is None and prog is None:
        return None
    wall, legs = wall_seconds(runs, name, summary)
    d = {"name": name, "host": platform.node(), "machine": platform.machine(), "cores": os.cpu_count(),
         "digested": datetime.date.today().isoformat(),
         "summary": {k: summary.get(k) for k in SUMMARY_KEYS} if summary else None,
         "progress": None if summary else prog, "wall_seconds": wall, "legs": legs, "started": started(runs, name)}
    d["code"] = code_versions(summary)
    d.update(reference_curves(runs, name) if name in REFERENCE_RUNS else paper_run_fields(runs, name, summary))
    return d


def code_versions(summary):
    """The builds that made the run, from its summary.json (the last leg's, for a resumed run):
    {"floecoupler", "fluid", "ice"} versions, "0.1.0+g<commit>" since the builds name their commit;
    None without a summary."""
    if not summary:
        return None
    solvers = summary.get("solvers") or {}
    return {"floecoupler": summary.get("floecoupler_version"),
            "fluid": (solvers.get("fluid") or {}).get("version"),
            "ice": (solvers.get("ice") or {}).get("version")}
