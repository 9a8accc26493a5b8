"""A run's output folder for the Python tools: its case.yaml and the case's quantities (lengths
written as 'N D' or metres, times as 'N sqrt(D/g)', 'N s' or seconds, D and g from the case's
units: section), and columns of its timeseries.csv. Errors are SystemExit messages that name the
tool, the file, the key or column and what was expected."""
import os
import sys

import numpy as np
import yaml


def read_series(run, needed, tool, expected):
    """{column: array} of every column of RUN/timeseries.csv; exits naming those of `needed` it
    lacks and what was `expected`."""
    path = os.path.join(run, "timeseries.csv")
    try:
        with open(path) as f:
            names = f.readline().strip().split(",")
    except OSError as e:
        sys.exit(f"{tool}: {e}; expected RUN_DIR/timeseries.csv")
    missing = [n for n in needed if n not in names]
    if missing:
        sys.exit(f"{tool}: {path} has no column {', '.join(missing)}; expected {expected}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def load_case(run, tool):
    return load_case_file(os.path.join(run, "case.yaml"), tool, "the folder of a run (its case.yaml)")


def load_case_file(path, tool, expected="a case file"):
    """The case file at PATH as a dict; exits naming the file when it cannot be read or parsed."""
    try:
        with open(path) as f:
            case = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        sys.exit(f"{tool}: {e}; expected {expected}")
    if not isinstance(case, dict):
        sys.exit(f"{tool}: {path} is not a case file (expected a YAML mapping)")
    return case


def depth_and_gravity(case, tool, where="case.yaml"):
    """(D in m, g in m/s^2): units.D (or run.depth) and units.g (9.81 if not given)."""
    units = case.get("units") or {}
    try:
        depth = float(units["D"] if "D" in units else case["run"]["depth"])
        gravity = float(units.get("g", 9.81))
    except (KeyError, TypeError, ValueError) as e:
        sys.exit(f"{tool}: {where} lacks the depth (units: D or run.depth) ({e}); expected the case of a run")
    if not (depth > 0 and gravity > 0):
        sys.exit(f"{tool}: {where}: depth {depth} m and g {gravity} m/s^2 must be positive")
    return depth, gravity


def regular_wave_case(run, tool, why=""):
    """(where, depth, gravity, fluid section, wavemaker section) of RUN's case; exits unless its
    wavemaker is a regular-wave piston (`why` says what needs one)."""
    case = load_case(run, tool)
    where = f"{run}/case.yaml"
    depth, gravity = depth_and_gravity(case, tool, where)
    fluid = case.get("fluid") or {}
    wm = fluid.get("wavemaker") or {}
    if wm.get("type") != "regular":
        sys.exit(f"{tool}: {where}: fluid.wavemaker.type is {wm.get('type')!r}; expected a regular-wave case{why}")
    return where, depth, gravity, fluid, wm


def length_m(value, depth, key, tool):
    """'8 D' -> 8 depth; '3 m' or a bare number -> metres."""
    try:
        if isinstance(value, str):
            v = value.strip()
            if v.endswith("D"):
                return float(v[:-1]) * depth
            if v.endswith(" m"):
                return float(v[:-2])
        return float(value)
    except (TypeError, ValueError):
        sys.exit(f"{tool}: {key} = {value!r}: expected a length, 'N D' or metres")


def time_s(value, depth, gravity, key, tool):
    """'5 sqrt(D/g)' -> 5 sqrt(D/g) seconds; '2 s' or a bare number -> seconds."""
    try:
        if isinstance(value, str):
            v = value.strip()
            if v.endswith("sqrt(D/g)"):
                return float(v[: -len("sqrt(D/g)")]) * (depth / gravity) ** 0.5
            if v.endswith(" s"):
                return float(v[:-2])
        return float(value)
    except (TypeError, ValueError):
        sys.exit(f"{tool}: {key} = {value!r}: expected a time, 'N sqrt(D/g)', 'N s' or seconds")
