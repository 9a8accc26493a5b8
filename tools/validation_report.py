#!/usr/bin/python3
"""Writes docs/validation.md from the output folders of the paper's runs (never typed by hand).

  /usr/bin/python3 tools/validation_report.py RUNS_DIR [--out docs/validation.md]

RUNS_DIR holds one output folder per run, named after the case file (case_a, case_b,
case_a_no_treatment, case_b_no_separation, solitary_h015, ..., focused_a010), as written by
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a_no_treatment --set run.schedule=per_substep_force
  floecoupler run cases/paper/case_b.yaml --out RUNS_DIR/case_b_no_separation --set ice.separation=false
Missing runs are listed as missing, not guessed; a run still going (or stopped without a
summary) is listed with how far its timeseries.csv got. The wall time is the sum of the run's
legs when tools/run_paper_validation.sh left RUNS_DIR/NAME.legs (one line of seconds per leg: a
resumed run has several), else the summary's wall_seconds.
"""
import argparse
import json
import os
import platform
import sys

EXPERIMENT = {"case_a": 1.625, "case_b": 0.875}          # Wang et al. (2000), Table 2 (by D)
PAPER = {"case_a": 1.5675, "case_b": 0.9125, "case_a_no_treatment": 1.462}  # Table 2, Section 5.1.5


def load(runs, name):
    path = os.path.join(runs, name, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def progress(runs, name):
    """'in progress: t = ...' from the last row of the run's timeseries.csv, or None."""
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
    unit = " sqrt(D/g)" if "t_nd" in row else " s"
    return (f"in progress: t = {float(t):.3g}{unit}, macro step {row.get('macro_step')}, "
            f"max plastic strain {float(row.get('max_plastic_strain', 'nan')):.3g}")


def wall_seconds(runs, name, summary):
    try:
        with open(os.path.join(runs, name + ".legs")) as f:
            legs = [float(x) for x in f.read().split()]
        if legs:
            return sum(legs), len(legs)
    except (OSError, ValueError):
        pass
    return (summary or {}).get("wall_seconds"), 1


def first_fracture_time(summary):
    events = summary.get("fracture_events") or []
    if not events:
        return None
    t = min(e["t_s"] for e in events)
    d = summary.get("depth_m")
    return t / (d / 9.81) ** 0.5 if d else None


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


def first_yield(runs, name, depth, strain=0.1):
    """The first ice snapshot whose accumulated plastic strain reaches `strain` (the paper's
    breaking indicator, Section 5.1.2), and the largest tensile sxx in the snapshots before it.
    Returns {"yield": (t / sqrt(D/g), x / D) or None, "peak": (t / sqrt(D/g), x / D, sxx Pa) or None};
    x is from the floe's up-wave edge in that snapshot (for the yield: the strain-weighted centre
    of the particles past `strain`)."""
    result = {"yield": None, "peak": None}
    if not depth:
        return result
    unit = (depth / 9.81) ** 0.5
    for t, x, e, sxx in ice_snapshots(runs, name):
        if e.max() >= strain:
            hot = e >= strain
            centre = float((x[hot] * e[hot]).sum() / e[hot].sum() - x.min())
            result["yield"] = (t / unit, centre / depth)
            break
        if sxx is not None and (result["peak"] is None or sxx.max() > result["peak"][2]):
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


def geometry(runs, name):
    """(dx / D, tank length / D) from the run's own case.yaml."""
    case = run_case(runs, name)
    if case is None:
        return None, None
    depth = depth_of(case)
    fluid = case.get("fluid") or {}

    def over_d(v):
        text = str(v).strip()
        if text.endswith("D"):
            return float(text[:-1])
        return float(text) / depth if depth else None

    try:
        return over_d(fluid.get("dx")), over_d((fluid.get("tank") or {}).get("length"))
    except (TypeError, ValueError):
        return None, None


def yield_text(runs, name, depth, experiment):
    """'first yield | peak tension before it' cells."""
    r = first_yield(runs, name, depth)

    def err(x):
        return f" ({abs(x - experiment) / experiment:.0%})" if experiment else ""
    cells = []
    if r["yield"]:
        t, x = r["yield"]
        cells.append(f"{x:.3g}{err(x)} at {fmt(t, 3)}")
    else:
        cells.append("-")
    if r["peak"]:
        t, x, sxx = r["peak"]
        cells.append(f"{x:.3g}{err(x)}, {sxx / 1e3:.3g} kPa at {fmt(t, 3)}")
    else:
        cells.append("-")
    return " | ".join(cells)


def status_text(summary):
    """The summary's status, with how far a run got when it ended with no piece boundary."""
    status = summary.get("status") or "?"
    if summary.get("fracture_length_over_D") is None and summary.get("t_end_nd") is not None:
        status += f" to t = {summary['t_end_nd']:.3g} sqrt(D/g), no piece boundary"
    return status


def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}g}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs")
    p.add_argument("--out", default="docs/validation.md")
    a = p.parse_args()
    lines = ["# Validation report", "",
             f"Generated by `tools/validation_report.py {a.runs}` from the runs' summary.json files "
             f"on {platform.node()} ({platform.machine()}, {os.cpu_count()} cores). Do not edit by hand.", "",
             "Goal: both fracture lengths within 5% of the experiment at the paper's resolution (D/80). The "
             "tank column tells the paper's 60 D tank from the reduced profile of tools/run_paper_validation.sh. "
             "What the runs show, and what to run next: docs/validation-notes.md.", "",
             "## Fracture length, regular waves (Section 5.1.2, Table 2)", "",
             "| case | dx | tank | fracture length / D | experiment | error vs exp. | paper | error vs paper "
             "| first fracture t / sqrt(D/g) | first yield x / D (error vs exp.) at t / sqrt(D/g) "
             "| peak tension before the yield: x / D (error vs exp.), sxx at t / sqrt(D/g) "
             "| pieces | wall s (legs) | status |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name in ("case_a", "case_b", "case_a_no_treatment", "case_b_no_separation"):
        s = load(a.runs, name)
        base = name.split("_no_")[0]
        if s is None:
            y = yield_text(a.runs, name, case_depth(a.runs, name), EXPERIMENT.get(base))
            lines.append(f"| {name} | | | missing | {fmt(EXPERIMENT.get(base))} | | {fmt(PAPER.get(name))} | | | {y} | | | "
                         f"{progress(a.runs, name) or 'not run'} |")
            continue
        fl = s.get("fracture_length_over_D")
        exp = EXPERIMENT.get(base)
        pap = PAPER.get(name)
        e1 = f"{abs(fl - exp) / exp:.1%}" if fl is not None and exp else "-"
        e2 = f"{abs(fl - pap) / pap:.1%}" if fl is not None and pap else "-"
        dx, tank = geometry(a.runs, name)
        dx_text = f"D/{1 / dx:.0f}" if dx else "?"
        tank_text = f"{tank:g} D" if tank else "?"
        wall, legs = wall_seconds(a.runs, name, s)
        lines.append(f"| {name} | {dx_text} | {tank_text} | {fmt(fl)} | {fmt(exp)} | {e1} | {fmt(pap)} | {e2} | "
                     f"{fmt(first_fracture_time(s))} | {yield_text(a.runs, name, s.get('depth_m'), exp)} | "
                     f"{s.get('pieces')} | {fmt(wall, 6)} ({legs}) | {status_text(s)} |")
    lines += ["", "## Solitary waves: first piece length (Section 5.2, Fig. 19)", "",
              "| H / D | pieces | first piece length / D | status |", "|---|---|---|---|"]
    for tag, h in (("h015", 0.15), ("h0225", 0.225), ("h030", 0.3)):
        s = load(a.runs, "solitary_" + tag)
        if s is None:
            lines.append(f"| {h} | | missing | {progress(a.runs, 'solitary_' + tag) or 'not run'} |")
            continue
        lengths = s.get("piece_lengths_m") or []
        d = s.get("depth_m") or 0.4
        lines.append(f"| {h} | {s.get('pieces')} | {fmt(lengths[0] / d if lengths else None)} | {s.get('status')} |")
    lines += ["", "## Focused wave groups: piece count (Section 5.3, Fig. 22)", "",
              "| A_f / D | pieces | status |", "|---|---|---|"]
    for tag, af in (("a005", 0.05), ("a0075", 0.075), ("a010", 0.1)):
        s = load(a.runs, "focused_" + tag)
        status = s.get("status") if s else progress(a.runs, "focused_" + tag) or "not run"
        lines.append(f"| {af} | {s.get('pieces') if s else 'missing'} | {status} |")
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"validation_report: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
