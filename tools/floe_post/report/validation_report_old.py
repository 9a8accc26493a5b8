#!/usr/bin/python3
"""Writes docs/validation.md from the output folders of the paper's runs (never typed by hand).

  /usr/bin/python3 tools/validation_report.py [RUNS_DIR ...] [--archive docs/validation-runs]
                                              [--out docs/validation.md]

Each RUNS_DIR holds one output folder per run, named after the case file (case_a, case_b,
case_a_no_treatment, case_b_no_separation, solitary_h015, ..., focused_a010), as written by
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a_no_treatment --set run.schedule=per_substep_force
  floecoupler run cases/paper/case_b.yaml --out RUNS_DIR/case_b_no_separation --set ice.separation=false
Every number the report shows of a run is first taken from its folder into a digest (one JSON
object per run). With --archive, the digests are also kept in that folder, one NAME.json per run,
and the report is written from the most advanced digest of each run: a finished run beats one in
progress, interrupted or failed, then the later simulated time; between two tanks (a profile
that moved the floe) the finished run, else the newer one (RUNS/NAME.started, written by
tools/run_paper_validation.sh). Run folders do not outlive a session on this machine,
so the archive, committed with the report, is what lets runs made in different sessions stand
in one report. Missing runs are listed as missing, not guessed; a run still going (or stopped
without a summary) is listed with how far its timeseries.csv got. The wall time is the sum of
the run's legs when tools/run_paper_validation.sh left RUNS_DIR/NAME.legs (one line of seconds
per leg: a resumed run has several), else the summary's wall_seconds.
"""
import argparse
import datetime
import json
import math
import os
import platform
import sys

EXPERIMENT = {"case_a": 1.625, "case_b": 0.875}          # Wang et al. (2000), Table 2 (by D)
PAPER = {"case_a": 1.5675, "case_b": 0.9125, "case_a_no_treatment": 1.462}  # Table 2, Section 5.1.5
# Variants of how this code models the paper's run (the strength's reading, the floe's place in a
# shorter tank, the piston's 2-omega stroke) compare with the paper's value for that run; the
# paper gives none for its run without separation.
MODELLING_VARIANTS = ("_surface_strength", "_beat_phase", "_second_order")
REGULAR = ("case_a", "case_b", "case_a_surface_strength", "case_b_surface_strength", "case_a_no_treatment",
           "case_a_surface_strength_no_treatment", "case_b_no_separation", "case_b_surface_strength_beat_phase",
           "case_b_surface_strength_second_order")
VARIANTS = ("_no_treatment: run.schedule=per_substep_force (Section 5.1.5); _no_separation: ice.separation=false "
            "(Section 5.1.6); _surface_strength: ice.material.flexural_strength_at=surface, the particles' "
            "strengths scaled by 1 - dx/th so that the floe fails when its surface fibre reaches sigma_f "
            "(docs/ice-model.md); _beat_phase (case B): the floe 2.75 D from the paddle, at the paper's steady phase "
            "of the beat between the wave's bound and free second harmonics (0.42 of the 6.56 D beat, as at the "
            "paper's 29 D), in a 13.75 D tank; the free harmonic (c_g 0.30 sqrt(g D)) is fully there when this "
            "floe breaks and never reaches the paper's before its t_end, so the run measures how far it moves "
            "the break (docs/notes/validation-notebook.md, sessions 13 and 19); _second_order (case B): the same tank and "
            "floe, the piston with the 2-omega stroke that cancels the free harmonic (calibrated in "
            "cases/validation/second_order_wave.yaml), so that the floe sees the paper's Stokes wave (session 20).")

SOLITARY = (("solitary_h015", 0.15), ("solitary_h0225", 0.225), ("solitary_h030", 0.3))
MIN_HEIGHT_CASES = ("case_c", "case_d", "case_e", "case_f", "case_g", "case_h", "case_i")
FOCUSED = (("focused_a005", 0.05), ("focused_a0075", 0.075), ("focused_a010", 0.1))
# Section 5.1.6: runs with the separation model and without it. The paper's pair is case B; our
# reduced case B does not part by Eq. 40, the solitary H = 0.3 D does, so it is the second pair.
FROZEN = (("case_a", "case_a_no_treatment"), ("case_a_surface_strength", "case_a_surface_strength_no_treatment"))
SEPARATION = (("case_b", "case_b_no_separation"), ("solitary_h030", "solitary_h030_no_separation"))
SUMMARY_KEYS = ("status", "depth_m", "fracture_length_over_D", "pieces", "piece_lengths_m",
                "fracture_events", "t_end_nd", "wall_seconds", "fragments", "max_plastic_strain",
                "breaking_point_over_D", "t_end_s", "cracks", "through_cracks", "pieces_by_cracks",
                "piece_lengths_by_cracks_m", "floe_length_m")


def without(name, variants):
    """The run name with each of the variants' suffixes taken out."""
    for variant in variants:
        name = name.replace(variant, "")
    return name


def base_case(name):
    """case_b_no_separation, case_b_surface_strength_beat_phase -> case_b."""
    return without(name, ("_no_treatment", "_no_separation") + MODELLING_VARIANTS)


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


def progress_text(digest):
    p = digest.get("progress") if digest else None
    if not p:
        return None
    return (f"in progress ({digest['digested']}): t = {p['t']:.3g}{p['unit']}, macro step {p['macro_step']}, "
            f"max plastic strain {p['max_plastic_strain']:.3g}")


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
    """The wave that reached the floe, from the two probes up-wave of it (tools/wave_reflection.py):
    {"periods", "from_nd", "height_ratio": [mean, min, max], "reflection"} over the whole periods
    after the full-height wave passed the farther probe and before `before_nd` (the first yield),
    or None (not a regular wave, probes or periods missing)."""
    try:
        import wave_reflection
        w, start, _, rows = wave_reflection.periods(os.path.join(runs, name))
    except (ImportError, SystemExit):
        return None
    unit = (w["depth"] / w["gravity"]) ** 0.5
    rows = [r for r in rows if before_nd is None or (r[0] + w["period"]) / unit <= before_nd]
    if not rows:
        return None
    ratios = [r[1] / w["height"] for r in rows]
    return {"periods": len(rows), "from_nd": start / unit,
            "height_ratio": [sum(ratios) / len(ratios), min(ratios), max(ratios)],
            "reflection": sum(r[2] for r in rows) / len(rows)}


def incident_text(digest):
    iw = (digest or {}).get("incident_wave")
    if not iw:
        return "-"
    mean, lo, hi = iw["height_ratio"]
    return f"{mean:.3f} ({lo:.3f}-{hi:.3f}), {iw['reflection']:.3f}; {iw['periods']} from {fmt(iw['from_nd'], 3)}"


def first_fracture_time(summary):
    events = summary.get("fracture_events") or []
    if not events:
        return None
    t = min(e["t_s"] for e in events)
    if summary.get("t_end_nd") and summary.get("t_end_s"):  # the case's own sqrt(D/g), units.g included
        return t * summary["t_end_nd"] / summary["t_end_s"]
    d = summary.get("depth_m")
    return t / (d / 9.81) ** 0.5 if d else None


def pieces_text(summary):
    """The pieces the separation test (Eq. 40) has parted, and, where the run wrote them, the
    pieces its cracks through the thickness make by the paper's strain indicator (0.1)."""
    by_cracks = summary.get("pieces_by_cracks")
    return f"{summary.get('pieces')}" + (f" ({by_cracks} by cracks)" if by_cracks is not None else "")


def parted_lengths(summary):
    """The lengths (m) of the pieces the separation test parted, along the floe as it lay at t = 0.
    A summary without floe_length_m was written before the coordinator's lengths partitioned the
    floe (session 22): each piece's span plus a spacing, which counts a slanted crack's overlap
    twice. Those are recomputed from the piece boundaries (fracture events) and the floe's length
    (the sum of the lengths by cracks, which always partitioned it)."""
    lengths = summary.get("piece_lengths_m") or []
    if summary.get("floe_length_m") is not None or len(lengths) < 2:
        return lengths
    bounds = sorted(e.get("along_m") for e in summary.get("fracture_events") or [] if e.get("along_m") is not None)
    floe = sum(summary.get("piece_lengths_by_cracks_m") or [])
    if len(bounds) != len(lengths) - 1 or not bounds or not floe > bounds[-1]:
        return lengths  # boundaries merged or not recorded: the lengths as written
    edges = [0.0] + bounds + [floe]
    return [b - a for a, b in zip(edges, edges[1:])]


def size_text(d):
    """A run's resolution and tank, e.g. "D/80, 16 D"; "" when the digest has neither."""
    parts = []
    if d.get("dx_over_D"):
        parts.append(f"D/{1 / d['dx_over_D']:.0f}")
    if d.get("tank_over_D"):
        parts.append(f"{fmt(d['tank_over_D'])} D")
    return ", ".join(parts)


def focused_cells(summary, focus):
    """Piece lengths, the cracks through the thickness and the focus's place, all / D, and the
    crack nearest the focus (its distance, + down-wave), as the focused table's middle cells."""
    depth = summary.get("depth_m") or 0.4
    parted = parted_lengths(summary)
    lengths = parted if len(parted) >= 2 else summary.get("piece_lengths_by_cracks_m") or parted
    # As the coordinator counts them (CrackTracker::counts): dated through the thickness, not a
    # chip at the floe's ends.
    through = sorted(c["along_over_D"] for c in summary.get("cracks") or []
                     if c.get("through_t_s") is not None and not c.get("at_edge")
                     and c.get("along_over_D") is not None)
    nearest = min(through, key=lambda x: abs(x - focus)) if through and focus is not None else None
    return " | ".join([", ".join(f"{v / depth:.3g}" for v in lengths) or "-",
                       ", ".join(f"{x:.3g}" for x in through) or "-",
                       "-" if focus is None else f"{focus:.4g}",
                       "-" if nearest is None else f"{nearest - focus:+.3g}"])


def first_piece_length(summary):
    """(length / D of the up-wave piece, its kind): parted by the separation test, else cut off
    by the first crack through the thickness (" (through crack)"); (None, "") while the floe is whole."""
    depth = summary.get("depth_m") or 0.4
    parted = parted_lengths(summary)
    if len(parted) >= 2:
        return parted[0] / depth, ""
    by_cracks = summary.get("piece_lengths_by_cracks_m") or []
    if len(by_cracks) >= 2:
        return by_cracks[0] / depth, " (through crack)"
    return None, ""


def ice_snapshots(runs, name):
    """Yields (time_s, x, plastic strain, sxx) of each ice snapshot in order; nothing without h5py."""
    folder = os.path.join(runs, name, "snapshots")
    try:
        import h5py
        files = sorted(f for f in os.listdir(folder) if f.startswith("ice_") and f.endswith(".h5"))
    except (OSError, ImportError):
        return
    for f in files:
        with h5py.File(os.path.join(folder, f), "r") as h:
            sxx = h["sxx"][:] if "sxx" in h else None
            yield float(h.attrs.get("time", "nan")), h["x"][:], h["plastic_strain"][:], sxx


SITE_GAP = 0.1  # D: yield places further apart than this along the floe are separate sites


def yield_sites(x, e, strain, gap):
    """The strain-weighted centre of each group of particles with e >= strain, a group ending
    where the next such particle is more than `gap` further along x. In order of x."""
    import numpy as np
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
        import yaml
        with open(os.path.join(runs, name, "case.yaml")) as f:
            return yaml.safe_load(f)
    except (OSError, ImportError, ValueError):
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
    the run's case.yaml (tools/solitary_wave_envelope.py); None for other waves."""
    wavemaker = ((run_case(runs, name) or {}).get("fluid") or {}).get("wavemaker") or {}
    if wavemaker.get("type") != "solitary":
        return None
    import solitary_wave_envelope as swe
    try:
        case = swe.case_from_yaml(os.path.join(runs, name, "case.yaml"))
    except (SystemExit, ValueError, TypeError, KeyError, AttributeError):
        return None
    return swe.crest_at_edge_time(case) / math.sqrt(case["D"] / case["g"])


def yield_text(digest, experiment):
    """'first yield | peak tension before it | crack' cells."""
    def err(x):
        return f" ({abs(x - experiment) / experiment:.0%})" if experiment else ""
    cells = []
    parts = []
    if digest and digest.get("first_plastic"):
        t, x = digest["first_plastic"]
        parts.append(f"{x:.3g}{err(x)} at {fmt(t, 3)}")
    if digest and digest.get("first_yield"):
        t, sites = digest["first_yield"]
        sites = sites if isinstance(sites, list) else [sites]  # archives before the sites: one centre
        parts.append(f"past 0.1 at {fmt(t, 3)}: " + ", ".join(f"{x:.3g}{err(x)}" for x in sites))
    cells.append("; ".join(parts) or "-")
    if digest and digest.get("peak_tension"):
        t, x, sxx = digest["peak_tension"]
        cells.append(f"{x:.3g}{err(x)}, {sxx / 1e3:.3g} kPa at {fmt(t, 3)}")
    else:
        cells.append("-")
    cells.append(crack_text(digest, experiment))
    return " | ".join(cells)


def crack_text(digest, experiment=None):
    """Where the last snapshot's plastic strain is largest, once past 0.1: 'x / D (error), eps_p at t'."""
    if not (digest and digest.get("crack")):
        return "-"
    t, x, e = digest["crack"]
    err = f" ({abs(x - experiment) / experiment:.0%})" if experiment else ""
    return f"{x:.3g}{err}, {e:.3g} at {fmt(t, 3)}"


def opening_last(runs, name):
    """The last snapshot's crack opening (tools/crack_opening.py) at the first fracture event of
    the pair's run with separation when that run is in RUNS too (both runs of a pair at one
    place), else at the run's own first fracture event or breaking point: {place_over_D, t,
    smallest_over_dx, largest_over_dx, fluid (None: no fluid snapshot)}; None for a run outside
    SEPARATION, or without snapshots, a place or h5py, or with a snapshot being written."""
    if not any(name in pair for pair in SEPARATION):
        return None
    try:
        import crack_opening  # beside this script, so on its sys.path
        with_sep = crack_opening.crack_place(os.path.join(runs, name.replace("_no_separation", "")))
        place = with_sep[0] if with_sep and with_sep[1] == "first fracture event" else None
        place, _, dx, rows = crack_opening.opening_series(os.path.join(runs, name), place, last_only=True)
    except (ImportError, SystemExit, OSError, KeyError, ValueError):
        return None
    t, lo, hi, wet = rows[-1]
    return {"place_over_D": place, "t": t, "smallest_over_dx": lo / dx, "largest_over_dx": hi / dx, "fluid": wet}


def digest(runs, name):
    """Everything the report shows of the run folder RUNS/NAME, or None when it has neither a
    summary nor a time series."""
    summary = load(runs, name)
    prog = progress(runs, name)
    if summary is None and prog is None:
        return None
    depth = (summary or {}).get("depth_m") or case_depth(runs, name)
    dx, tank = geometry(runs, name)
    wall, legs = wall_seconds(runs, name, summary)
    fy = first_yield(runs, name, depth)
    fp = first_plastic(runs, name, depth)
    return {"name": name, "folder": os.path.abspath(os.path.join(runs, name)),
            "host": platform.node(), "machine": platform.machine(), "cores": os.cpu_count(),
            "digested": datetime.date.today().isoformat(),
            "summary": {k: summary.get(k) for k in SUMMARY_KEYS} if summary else None,
            "progress": None if summary else prog, "dx_over_D": dx, "tank_over_D": tank,
            "wall_seconds": wall, "legs": legs, "started": started(runs, name), "first_plastic": fp,
            "first_yield": fy["yield"], "peak_tension": fy["peak"],
            "crack": fy["crack"], "incident_wave": incident_wave(runs, name, fp[0] if fp else None),
            "opening": opening_last(runs, name), "focus_along_over_D": focus_along(runs, name),
            "crest_at_edge_nd": crest_at_edge(runs, name)}


def advancement(d):
    """Orders two digests of one run: a finished run (completed, or stopped by
    run.stop_after_fracture) beats one in progress, interrupted or failed, then the later time."""
    if d is None:
        return (-1, 0.0)
    s = d.get("summary")
    if s:
        return (1 if s.get("status") in ("completed", "stopped") else 0, s.get("t_end_nd") or 0.0)
    return (0, (d.get("progress") or {}).get("t") or 0.0)


def same_tank(a, b):
    """Whether two digests of a run come from the same resolution, tank and floe: a runner's
    profile that moved a run's floe (session 19's focused tank) makes another run of the same
    name. A value a digest lacks counts as the same."""
    return all(a.get(k) is None or b.get(k) is None or abs(a[k] - b[k]) < 1e-9
               for k in ("dx_over_D", "tank_over_D", "focus_along_over_D"))


def supersedes(fresh, chosen):
    """Whether a fresh digest replaces the one chosen so far. Within one tank, the more advanced
    (a fresh one wins a tie). From two tanks, the finished one if only one is; else the newer run
    (by its .started; one without counts as older), so that a finished run of the old tank stands
    until the new tank's run is finished too, in whatever order the folders come."""
    if chosen is None:
        return True
    if same_tank(fresh, chosen):
        return advancement(fresh) >= advancement(chosen)
    done_fresh, done_chosen = advancement(fresh)[0] == 1, advancement(chosen)[0] == 1
    if done_fresh != done_chosen:
        return done_fresh
    return (fresh.get("started") or "") >= (chosen.get("started") or "")


def load_archived(archive, name):
    try:
        with open(os.path.join(archive, name + ".json")) as f:
            return json.load(f)
    except OSError:
        return None
    except ValueError as e:
        sys.exit(f"validation_report: {os.path.join(archive, name + '.json')}: not a digest ({e})")


def best_digests(runs_dirs, archive):
    """name -> the most advanced digest among the run folders and the archive (a fresh one wins a
    tie); with an archive, the fresh winners are written into it."""
    names = REGULAR + tuple(n for n, _ in SOLITARY + FOCUSED)
    names += tuple(n for pair in SEPARATION for n in pair if n not in names)
    best = {}
    for name in names:
        chosen = load_archived(archive, name) if archive else None
        fresh = False
        for runs in runs_dirs:
            d = digest(runs, name)
            if d is not None and supersedes(d, chosen):
                chosen, fresh = d, True
        if archive and fresh:
            os.makedirs(archive, exist_ok=True)
            with open(os.path.join(archive, name + ".json"), "w") as f:
                json.dump(chosen, f, indent=1, sort_keys=True)
                f.write("\n")
        best[name] = chosen
    return best


def status_text(summary):
    """The summary's status, with how far a run got when it ended with no piece boundary."""
    status = summary.get("status") or "?"
    if summary.get("fracture_length_over_D") is None and summary.get("t_end_nd") is not None:
        status += f" to t = {summary['t_end_nd']:.3g} sqrt(D/g), no piece boundary"
    return status


def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}g}"


def fracture_length(summary, d):
    """(fracture length / D, its kind): to the first piece boundary, else to the breaking point
    (the largest accumulated plastic strain once past 0.1), which is what the paper measures to
    (Section 5.1.2: the strain 'is a good indicator for the breaking point'). The summary's
    breaking point where the run wrote one, else the last snapshot's (runs before it)."""
    fl = summary.get("fracture_length_over_D")
    if fl is not None:
        return fl, ""
    bp = summary.get("breaking_point_over_D")
    if bp is None and d.get("crack"):
        bp = d["crack"][1]
    return (bp, " (crack)") if bp is not None else (None, "")


def paper_value(name):
    """The paper's fracture length / D for this run, or None."""
    return PAPER.get(without(name, MODELLING_VARIANTS))


def regular_row(name, d):
    base = base_case(name)
    exp, pap = EXPERIMENT.get(base), paper_value(name)
    s = (d or {}).get("summary")
    if s is None:
        return (f"| {name} | | | missing | {fmt(exp)} | | {fmt(pap)} | | | {yield_text(d, exp)} | "
                f"{incident_text(d)} | | | {progress_text(d) or 'not run'} |")
    fl, kind = fracture_length(s, d)
    e1 = f"{abs(fl - exp) / exp:.1%}" if fl is not None and exp else "-"
    e2 = f"{abs(fl - pap) / pap:.1%}" if fl is not None and pap else "-"
    dx_text = f"D/{1 / d['dx_over_D']:.0f}" if d.get("dx_over_D") else "?"
    tank_text = f"{d['tank_over_D']:g} D" if d.get("tank_over_D") else "?"
    return (f"| {name} | {dx_text} | {tank_text} | {fmt(fl)}{kind} | {fmt(exp)} | {e1} | {fmt(pap)} | {e2} | "
            f"{fmt(first_fracture_time(s))} | {yield_text(d, exp)} | {incident_text(d)} | "
            f"{pieces_text(s)} | {fmt(d.get('wall_seconds'), 6)} ({d.get('legs')}) | {status_text(s)} |")


def goal_line(best):
    """The goal, case by case: each run of case A or B at D/80 that has a fracture length, its
    error against the experiment, within 5% or not. The ablations (_no_treatment,
    _no_separation) are not the method, so they do not count."""
    parts = []
    for base in ("case_a", "case_b"):
        runs, without = [], []
        for name in REGULAR:
            if name.endswith(("_no_treatment", "_no_separation")) or base_case(name) != base:
                continue
            d = best.get(name) or {}
            s = d.get("summary")
            if not s or not d.get("dx_over_D") or round(1 / d["dx_over_D"]) != 80:
                continue
            fl, kind = fracture_length(s, d)
            if fl is None:
                without.append(name)
                continue
            err = abs(fl - EXPERIMENT[base]) / EXPERIMENT[base]
            runs.append(f"{name} {fmt(fl)}{kind}, {err:.1%} ({'within' if err <= 0.05 else 'not within'} 5%; "
                        f"{status_text(s)})")
        text = "; ".join(runs) if runs else "no fracture length at D/80 yet"
        if without:
            text += f" (no fracture length: {', '.join(without)})"
        parts.append(f"{base}: {text}")
    return "Goal (within 5% of the experiment at D/80): " + ". ".join(parts) + "."


def frozen_force_lines(best):
    """Section 5.1.5: each case A run with the frozen-force treatment against the same run
    without it (run.schedule=per_substep_force), beside the paper's pair."""
    paper_with, paper_without = PAPER["case_a"], PAPER["case_a_no_treatment"]
    lines = ["", "## Frozen-force treatment (Section 5.1.5)", "",
             f"The paper: case A's fracture length is {paper_with} with the treatment (Eq. 39) and {paper_without} "
             f"without it ({(paper_without - paper_with) / paper_with:+.1%}). Both schedules of a pair run at the same "
             "n (the case file caps it at 12: docs/coupling.md); fracture lengths as in the first table.", "",
             "| pair | with the treatment / D | without / D | change | status with / without |",
             "|---|---|---|---|---|"]
    for with_name, without_name in FROZEN:
        cells = []
        for name in (with_name, without_name):
            d = best.get(name) or {}
            s = d.get("summary")
            fl, kind = fracture_length(s, d) if s else (None, "")
            cells.append((fl, kind, status_text(s) if s else progress_text(d) or "not run"))
        (fw, kw, sw), (fo, ko, so) = cells
        change = f"{(fo - fw) / fw:+.1%}" if fw is not None and fo is not None else "-"
        if change != "-" and not (sw.startswith("completed") and so.startswith("completed")):
            change += " (not both completed: the lengths may be from different times)"
        lines.append(f"| {with_name} / {without_name} | {fmt(fw)}{kw} | {fmt(fo)}{ko} | {change} | {sw} / {so} |")
    return lines


def linear_theory_lines(cases_dir):
    """The table of linear hydroelastic theory (tools/hydroelastic_floe.py) for cases A and B as
    their case files give them, beside the experiment: where the floe's bending envelope peaks."""
    import hydroelastic_floe  # beside this script, so on its sys.path
    import numpy as np
    lines = ["", "## Linear hydroelastic theory for the same floes (tools/hydroelastic_floe.py)", "",
             "A free thin elastic plate (plane strain, draft neglected) in the case's incident wave, with the "
             "waves it reflects and radiates (eigenfunction matching, 40 evanescent modes). It gives where the "
             "surface stress amplitude peaks along the floe and how large it is at the case's wave height, and how "
             "flat the peak is: the stress at the experiment's breaking point against the peak, and the stretch of "
             "the floe within 2% of the peak. "
             "Computed from cases/paper/ when this report is written.", "",
             "| case file | peak surface stress: x / D (error vs exp.) | experiment | peak / sigma_f | middle / sigma_f "
             "| at the experiment's point / peak | within 2% of the peak: x / D | reflection R | transmission T |",
             "|---|---|---|---|---|---|---|---|---|"]
    for base in ("case_a", "case_b"):
        case = hydroelastic_floe.case_from_yaml(os.path.join(cases_dir, base + ".yaml"))
        x, stress, sol, i = hydroelastic_floe.bending_envelope(case)
        D, exp = case["D"], EXPERIMENT[base]
        xd = x[i] / D
        at_exp = float(np.interp(exp * D, x, stress)) / stress[i]
        near = stress >= 0.98 * stress[i]
        edges = np.flatnonzero(np.diff(np.concatenate(([0], near.astype(int), [0]))))  # starts, ends
        band = ", ".join(f"{x[a] / D:.2f}-{x[b - 1] / D:.2f}" for a, b in zip(edges[::2], edges[1::2]))
        lines.append(f"| cases/paper/{base}.yaml | {xd:.3f} ({abs(xd - exp) / exp:.1%}) | {exp} | "
                     f"{stress[i] / case['sigma_f']:.2f} | {stress[len(x) // 2] / case['sigma_f']:.2f} | "
                     f"{at_exp:.3f} | {band} | {abs(sol['R']):.3f} | {abs(sol['T']):.3f} |")
    return lines


def min_height_lines(cases_dir):
    """Fig. 13 by linear hydroelastic theory: for cases C-I (Table 3) the height at which the
    floe's peak surface stress reaches sigma_f, as rho g H_min / sigma_f against L_i / L."""
    import hydroelastic_floe
    rows = []
    for base in MIN_HEIGHT_CASES:
        path = os.path.join(cases_dir, base + ".yaml")
        if not os.path.exists(path):
            continue
        case = hydroelastic_floe.case_from_yaml(path)
        x, stress, sol, i = hydroelastic_floe.bending_envelope(case)
        h_min = 2.0 * case["A"] * case["sigma_f"] / stress[i]  # the stress grows as H
        k = hydroelastic_floe.open_water_roots(case["omega"] ** 2 / case["g"], case["h"], 0)[0]
        wavelength = 2.0 * math.pi / float(k.real)
        miche = 0.142 * wavelength * math.tanh(float(k.real) * case["h"])  # the steepest wave of that length
        rows.append((case["L"] / wavelength, base, case["th"] / wavelength,
                     1000.0 * case["g"] * h_min / case["sigma_f"], h_min / case["D"], h_min / miche,
                     x[i] / case["L"]))
    if not rows:
        return []
    lines = ["", "## Minimum breaking wave height by linear theory (Table 3, Fig. 13)", "",
             "The paper sweeps rho g H / sigma_f in steps of 0.0025 for cases C-I and takes the smallest "
             "height that brings the accumulated plastic strain to about 0.1 (`floecoupler sweep`); its text "
             "gives no numbers, only the trends: H_min falls as L_i / L grows and, near L_i / L = 0.8, rises "
             "with th_i / L. Here the linear plate's answer (tools/hydroelastic_floe.py): the height at which its "
             "peak surface stress reaches sigma_f, rho the water's. Computed from cases/paper/ when this report "
             "is written. Above 1 in the Miche column, the wave would break before it reached that height "
             "(H = 0.142 L tanh k D): linear theory says no regular wave breaks that floe.", "",
             "| case | L_i / L | th_i / L | rho g H_min / sigma_f | H_min / D | H_min / Miche's limit | peak at x / L_i |",
             "|---|---|---|---|---|---|---|"]
    for ratio, base, th_ratio, rgh, hd, miche, at in sorted(rows):
        lines.append(f"| {base} | {ratio:.3f} | {th_ratio:.4f} | {rgh:.4f} | {hd:.4f} | {miche:.2f} | {at:.2f} |")
    return lines


def focused_linear_lines(cases_dir):
    """Fig. 22 by linear hydroelastic theory: each group of cases/paper/ breaks the floe where and
    when a piece first reaches the strength, and each part goes on as a free plate of its own
    (tools/focused_group_envelope.py)."""
    import focused_group_envelope as fge
    rows, readings = [], set()
    for name, af in FOCUSED:
        path = os.path.join(cases_dir, name + ".yaml")
        if not os.path.exists(path):
            continue
        case = fge.case_from_yaml(path)
        out = fge.estimate(case, samples=201, modes=20)
        readings.add(f"{out['particle_reading_over_sigma_f']:.2f}")
        cells = []
        for key in ("particles", "surface"):
            c = out["cascade"][key]
            breaks = ", ".join(f"{x:.2f} ({t:+.1f})" for t, x in c["breaks"]) or "-"
            cells += [str(c["pieces"]), breaks]
        hinged = out["hinged_cascade"]["particles"]["breaks"]
        cells.append(", ".join(f"{x:.2f} ({t:+.1f})" for t, x in hinged) or "-")
        rows.append(f"| {af} | {out['focus_along_over_D']:.3f} | {out['peak_over_sigma_f']:.2f} | "
                    f"{out['peak_along_over_D']:.2f} ({out['peak_tau_nd']:+.1f}) | " + " | ".join(cells) + " |")
    if not rows:
        return []
    return ["", "## Focused wave groups by linear theory (Fig. 22)", "",
            "The intact floe as a free thin elastic plate under the case's 29 linear components "
            "(tools/focused_group_envelope.py). It breaks where and when a piece first reaches the strength; each "
            "part then goes on as a free plate of its own in the same incident group, with its steady answer from "
            "the break on (the neighbours' scattering and the transient left out); in the last column the breaks are "
            "hinges instead, which carry shear and no moment. The particle reading (A.9, the "
            "case files' default) needs about sigma_f / (1 - dx / th) = " + " or ".join(sorted(readings)) +
            " sigma_f at the surface; the surface reading sigma_f. Places from the floe's up-wave edge "
            "in D, times t - t_f in sqrt(D/g). Computed from cases/paper/ (focus at the floe's middle; the "
            "reduced profile's runs have it at 2 D) when this report is written.", "",
            "| A_f / D | focus at x / D | intact floe's peak tension / sigma_f | at x / D (t - t_f) "
            "| pieces, particle reading | breaks at x / D (t - t_f) | pieces, surface reading | breaks at x / D (t - t_f) "
            "| breaks as hinges, particle reading: x / D (t - t_f) |",
            "|---|---|---|---|---|---|---|---|---|"] + rows


def solitary_linear_lines(cases_dir, best):
    """Fig. 19 by linear hydroelastic theory: each solitary case's floe under the wave's linear
    components breaks where and when a piece first reaches the strength, and each part goes on as
    a free plate of its own (tools/solitary_wave_envelope.py); beside it the SPH run's first
    plastic strain and first piece."""
    import solitary_wave_envelope as swe
    rows, readings = [], set()
    for name, h in SOLITARY:
        path = os.path.join(cases_dir, name + ".yaml")
        if not os.path.exists(path):
            continue
        out = swe.estimate(swe.case_from_yaml(path), samples=201, modes=20)
        readings.add(f"{out['particle_reading_over_sigma_f']:.2f}")
        cells = []
        for key in ("particles", "surface"):
            c = out["cascade"][key]
            tau, x = c["breaks"][0] if c["breaks"] else (None, None)
            cells += [f"{x:.3f} ({tau:+.2f})" if c["breaks"] else "-", str(c["pieces"]), fmt(c["first_piece_over_D"])]
        hinged = out["hinged_cascade"]["particles"]["breaks"]
        cells.append(", ".join(f"{x:.3f} ({tau:+.2f})" for tau, x in hinged) or "-")
        d = best.get(name) or {}
        sph = "-"
        if d.get("first_plastic"):
            t, x = d["first_plastic"]
            t0 = d.get("crest_at_edge_nd")
            sph = f"{x:.3f} ({t - t0:+.2f})" if t0 is not None else f"{x:.3f} (t = {t:.2f})"
            if d.get("dx_over_D"):
                sph += f", D/{1.0 / d['dx_over_D']:.0f}"
        s = d.get("summary")
        lf, kind = first_piece_length(s) if s else (None, "")
        rows.append(f"| {h} | {out['T_nd']:.2f} | {out['peak_over_sigma_f']:.2f} | {out['peak_along_over_D']:.2f} "
                    f"({out['peak_tau_nd']:+.2f}, {out['peak_fibre']}) | " + " | ".join(cells) +
                    f" | {out['crest_at_far_end_over_H']:.2f} | {sph} | {fmt(lf)}{kind} |")
    if not rows:
        return []
    return ["", "## Solitary waves by linear theory (Fig. 19)", "",
            "The case's floe as a free thin elastic plate under its solitary wave, the record H sech^2(tau / T) at "
            "the floe's up-wave edge written as linear components (tools/solitary_wave_envelope.py). It breaks where "
            "and when a piece first reaches the strength; each part then goes on as a free plate of its own "
            "(tools/linear_floe_response.py); in the hinged column the breaks are hinges instead, which carry "
            "shear and no moment, and the floe stays one plate. Linear theory lets the crest disperse (its height at the floe's far "
            "end is a column) and leaves out the overwash. The particle reading (A.9, the case files' default) needs "
            "about " + " or ".join(sorted(readings)) + " sigma_f at the surface; the surface reading sigma_f. "
            "Places from the floe's up-wave edge in D; times (in brackets) t - t_c in sqrt(D/g), t_c when "
            "Goring's crest reaches the up-wave edge. The fibre is that of the intact floe's peak; a break before the "
            "crest reaches the floe's middle is on the wave's front face. The SPH columns are the runs' (their "
            "resolution given; the reduced profile's floe 8 D from the paddle, t_c from each run's own case): where "
            "and when the plastic strain first passed 0, and the first piece. The linear columns are computed from "
            "cases/paper/ when this report is written; they do not depend on the floe's distance from the paddle.", "",
            "| H / D | T / sqrt(D/g) | intact floe's peak tension / sigma_f | at x / D (t - t_c, fibre) "
            "| first break, particle reading: x / D (t - t_c) | pieces | first piece / D "
            "| first break, surface reading: x / D (t - t_c) | pieces | first piece / D "
            "| breaks as hinges, particle reading: x / D (t - t_c) | linear crest at the far end / H | SPH first plastic strain: x / D (t - t_c) | SPH first piece / D |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"] + rows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="*", help="folders of run output folders")
    p.add_argument("--archive", help="folder of the runs' digests, read and updated")
    p.add_argument("--out", default="docs/validation.md")
    p.add_argument("--cases", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cases", "paper"),
                   help="the paper's case files, for the linear-theory table (cases/paper)")
    a = p.parse_args()
    if not a.runs and not a.archive:
        p.error("give a RUNS_DIR, an --archive, or both")
    best = best_digests(a.runs, a.archive)
    sources = " ".join(a.runs + ([f"--archive {a.archive}"] if a.archive else []))
    lines = ["# Validation report", "",
             f"Generated by `tools/validation_report.py {sources}` from the runs' summary.json files "
             "and snapshots (the machine of each run is under Runs). Do not edit by hand.", "",
             "Goal: both fracture lengths within 5% of the experiment at the paper's resolution (D/80). The "
             "tank column tells the paper's 60 D tank from the reduced profile of tools/run_paper_validation.sh. "
             "What the runs show, and what to run next: docs/notes/validation-notebook.md.", "",
             "## Fracture length, regular waves (Section 5.1.2, Table 2)", "",
             "| case | dx | tank | fracture length / D (crack: to the breaking point, pieces not apart yet) | experiment | error vs exp. | paper | error vs paper "
             "| first fracture t / sqrt(D/g) | first yield (eps_p > 0): x / D (error vs exp.) at t / sqrt(D/g); each site past eps_p 0.1 "
             "| peak tension before the yield: x / D (error vs exp.), sxx at t / sqrt(D/g) "
             "| largest plastic strain, last snapshot: x / D (error vs exp.), eps_p at t / sqrt(D/g) "
             "| incident wave before the yield: H / H of the case, mean (range), reflection K_R; periods from t / sqrt(D/g) "
             "| pieces | wall s (legs) | status |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    lines += [regular_row(name, best[name]) for name in REGULAR]
    lines += ["", goal_line(best), "", f"Variants: {VARIANTS}", "",
              "Incident wave: the right-going wave at the wavemaker's frequency, separated from the left-going "
              "one at the run's two probes up-wave of the floe (tools/wave_reflection.py, Goda & Suzuki 1976), "
              "one value per whole period from when the full-height wave passed the farther probe to the first "
              "yield. The piston reflects: what the floe sends back returns as incident wave, so a height ratio "
              "away from 1 says the floe did not see the case's wave."]
    lines += frozen_force_lines(best)
    lines += linear_theory_lines(a.cases)
    lines += min_height_lines(a.cases)
    lines += ["", "## Solitary waves: first piece length (Section 5.2, Fig. 19)", "",
              "| H / D | dx, tank | pieces (by cracks through the thickness) | first piece length / D (through crack: cut off by a "
              "crack through the thickness, pieces not apart yet) | largest plastic strain, last snapshot: x / D, eps_p at t / sqrt(D/g) | status |",
              "|---|---|---|---|---|---|"]
    for name, h in SOLITARY:
        s = (best[name] or {}).get("summary")
        if s is None:
            lines.append(f"| {h} | {size_text(best[name] or {})} | missing | | | {progress_text(best[name]) or 'not run'} |")
            continue
        lf, kind = first_piece_length(s)
        lines.append(f"| {h} | {size_text(best[name])} | {pieces_text(s)} | {fmt(lf)}{kind} | {crack_text(best[name])} | "
                     f"{status_text(s)} |")
    lines += solitary_linear_lines(a.cases, best)
    lines += ["", "## Separation model (Section 5.1.6, Fig. 17)", "",
              "Each pair is one case with the separation model (Eq. 40 breaks a stretched bond) and without it "
              "(ice.separation=false). The opening is measured at the first fracture event of the run with the "
              "model, for both, where the two folders were digested together (else at each run's own first "
              "fracture event or breaking point; the place is in the table) (tools/crack_opening.py): per row of the floe the largest stretch, beyond dx, of "
              "the start lattice's neighbour pairs within dx of that place; the smallest row's is the opening "
              "through the thickness. The fluid particles are those inside the opening.", "",
              "| run | separation | pieces (by cracks through the thickness) | crack at, from the up-wave edge / D | last snapshot t / sqrt(D/g) "
              "| opening through the thickness / dx | largest row opening / dx | fluid particles in the opening | status |",
              "|---|---|---|---|---|---|---|---|---|"]
    for pair in SEPARATION:
        for name in pair:
            d = best.get(name) or {}
            s = d.get("summary")
            o = d.get("opening")
            sep = "no" if name.endswith("_no_separation") else "yes"
            status = status_text(s) if s else progress_text(d) or "not run"
            if o is None:
                lines.append(f"| {name} | {sep} | {pieces_text(s) if s else 'missing'} | | | | | | {status} |")
                continue
            lines.append(f"| {name} | {sep} | {pieces_text(s) if s else '-'} | {fmt(o['place_over_D'])} | "
                         f"{fmt(o['t'], 4)} | {o['smallest_over_dx']:.2f} | {o['largest_over_dx']:.2f} | "
                         f"{'-' if o['fluid'] is None else o['fluid']} | {status} |")
    lines += ["", "## Focused wave groups: piece count (Section 5.3, Fig. 22)", "",
              "The paper: the pieces grow in number with A_f, and there is always a crack near the focal "
              "point. Places are from the floe's up-wave edge; the focus's is where it lay at the start. The tank: "
              "the reduced profile's 14.75 D (the floe 4 D from the paddle, the focus at its middle at t = 38) since session 19, "
              "21 D before it (the floe at 8 D, the focus at t = 46, its group cut by the paddle's ramp; "
              "tools/focused_tank_geometry.py, docs/notes/validation-notebook.md, session 19).", "",
              "| A_f / D | dx, tank | pieces (by cracks through the thickness) | piece lengths / D (by cracks where none parted) "
              "| cracks through the thickness at x / D | focus at x / D | nearest crack to the focus / D (+: down-wave of it) | status |",
              "|---|---|---|---|---|---|---|---|"]
    for name, af in FOCUSED:
        d = best[name] or {}
        s = d.get("summary")
        status = status_text(s) if s else progress_text(best[name]) or "not run"
        size = size_text(d)
        if not s:
            lines.append(f"| {af} | {size} | missing | | | | | {status} |")
            continue
        lines.append(f"| {af} | {size} | {pieces_text(s)} | {focused_cells(s, d.get('focus_along_over_D'))} | {status} |")
    lines += focused_linear_lines(a.cases)
    shown = [d for d in best.values() if d]
    if shown:
        lines += ["", "## Runs", "", "| run | folder | machine | digested |", "|---|---|---|---|"]
        lines += [f"| {d['name']} | {d['folder']} | {d['host']} ({d['machine']}, {d['cores']} cores) | {d['digested']} |"
                  for d in shown]
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"validation_report: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
