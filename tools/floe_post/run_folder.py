"""A run's output folder and a case file: its case.yaml and the case's quantities (lengths
written as 'N D' or metres, times as 'N sqrt(D/g)', 'N s' or seconds, stresses as 'N MPa', D and
g from the case's units: section), and columns of its timeseries.csv. Errors are SystemExit
messages that name the tool, the file, the key or column and what was expected."""
import math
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


def stress_pa(value, key, tool):
    """'138.65 MPa', '29.5 kPa', '12 Pa' or a bare number of pascals."""
    scale = {"MPa": 1e6, "kPa": 1e3, "Pa": 1.0}
    try:
        if isinstance(value, str):
            number, _, unit = value.strip().partition(" ")
            return float(number) * scale[unit.strip() or "Pa"]
        return float(value)
    except (KeyError, ValueError):
        sys.exit(f"{tool}: {key} = {value!r}: expected a stress, 'N MPa', 'N kPa' or pascals")


class CaseReader:
    """Reads a case file's values in SI units for a wavemaker of type `kind`; every failure exits
    naming the key that is missing, unreadable or out of range."""

    def __init__(self, path, tool, kind):
        self.path, self.tool, self.kind = path, tool, kind
        self.doc = load_case_file(path, tool)
        self.D, self.g = depth_and_gravity(self.doc, tool, path)
        found = self.get("fluid.wavemaker.type")
        if found != kind:
            sys.exit(f"{tool}: {path}: fluid.wavemaker.type is {found!r}; expected {kind}")

    def get(self, dotted):
        node = self.doc
        for part in dotted.split("."):
            if not isinstance(node, dict) or node.get(part) is None:
                sys.exit(f"{self.tool}: {self.path} lacks {dotted}; expected a {self.kind}-wave case")
            node = node[part]
        return node

    def number(self, dotted, low=0.0, high=math.inf):
        try:
            v = float(self.get(dotted))
        except (TypeError, ValueError):
            sys.exit(f"{self.tool}: {self.path}: {dotted} = {self.get(dotted)!r}: expected a number")
        if not (low < v < high):
            sys.exit(f"{self.tool}: {self.path}: {dotted} = {v:g}: expected a value in ({low:g}, {high:g})")
        return v

    def positive(self, key, v):
        if not v > 0:
            sys.exit(f"{self.tool}: {self.path}: {key} = {self.get(key)!r}: expected a positive value")
        return v

    def length(self, key):
        return self.positive(key, length_m(self.get(key), self.D, key, self.tool))

    def time(self, key):
        return self.positive(key, time_s(self.get(key), self.D, self.g, key, self.tool))

    def stress(self, key):
        return self.positive(key, stress_pa(self.get(key), key, self.tool))

    def floe(self):
        """The floe, its material and the water depth."""
        name = (self.doc.get("run") or {}).get("name") or os.path.splitext(os.path.basename(self.path))[0]
        return {"name": str(name), "D": self.D, "g": self.g, "L": self.length("ice.floe.length"),
                "th": self.length("ice.floe.thickness"), "h": self.length("fluid.water.depth"),
                "E": self.stress("ice.material.youngs_modulus"),
                "sigma_f": self.stress("ice.material.flexural_strength"),
                "nu": self.number("ice.material.poisson_ratio", 0.0, 0.5),
                "rho_i": self.number("ice.material.density")}
