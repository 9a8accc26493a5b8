"""Plots of a floecoupler output folder, written into DIR/plots/.

  /usr/bin/python3 tools/plot_run.py OUT_DIR [--snapshots K]

- snapshot_NNNNNN.png: particles coloured by pressure (fluid) and accumulated plastic
  strain (ice), as in the paper's Figs. 8-11 and 17, for K snapshots spread over the run and
  the first after each breakup event (plastic strain 0.1, first crack through the thickness,
  first piece boundary): the whole tank and, with a floe, a second panel on the floe and a
  floe length either side of it (a 60 D tank is a thin strip at equal aspect);
- wave_elevation.png: free-surface elevation at the wave probes, each named by its x;
- heave.png: heave of the floe's middle; pieces.png: pieces across the floe, fragments
  (chips included) and, where the run has through_cracks, the pieces its cracks through
  the thickness make by the paper's strain indicator, over time.
Uses Debian's python3-h5py and python3-matplotlib (run with /usr/bin/python3).
"""
import argparse
import csv
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import h5py  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def read_timeseries(out):
    path = os.path.join(out, "timeseries.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def case_name(out):
    try:
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f).get("case_name", os.path.basename(out.rstrip("/")))
    except (OSError, ValueError):
        return os.path.basename(out.rstrip("/"))


def probe_labels(out):
    """fluid_eta_K_m -> "probe K at x = ...", fluid_p_probe_K_Pa -> "probe K at (x, y)", from the
    run's own case.yaml (as the case gives them, "10 D" or metres); the column name when the case
    cannot be read."""
    try:
        with open(os.path.join(out, "case.yaml")) as f:
            fluid = (yaml.safe_load(f) or {}).get("fluid") or {}
        probes = fluid.get("probes") or []
        pressure_probes = fluid.get("pressure_probes") or []
    except (OSError, ValueError, AttributeError, yaml.YAMLError):
        probes, pressure_probes = [], []

    def length(x):
        text = str(x).strip()
        try:
            return f"{float(text):g} m"  # a bare number is metres
        except ValueError:
            return text  # "10 D", "2.5 m"

    labels = {f"fluid_eta_{k}_m": f"probe {k} at x = {length(x)}" for k, x in enumerate(probes)}
    for k, point in enumerate(pressure_probes):
        if isinstance(point, (list, tuple)) and len(point) == 2:
            labels[f"fluid_p_probe_{k}_Pa"] = f"probe {k} at ({length(point[0])}, {length(point[1])})"
    return labels


def floe_window(x, y):
    """x and y limits of the zoom: the floe with a quarter of its length either side, and 0.15
    of its length (at least four of its thicknesses) above and below it, for the water on and
    under it."""
    x0, x1, y0, y1 = float(x.min()), float(x.max()), float(y.min()), float(y.max())
    length = max(x1 - x0, 1e-9)
    pad_y = max(0.15 * length, 4.0 * (y1 - y0))
    return (x0 - 0.25 * length, x1 + 0.25 * length), (y0 - pad_y, y1 + pad_y)


# Reds without its palest quarter: undamaged ice (strain 0) stays visibly red against the blue
# water, and the colour bar starts at 0 (plastic strain is never negative).
ICE_COLOURS = matplotlib.colors.LinearSegmentedColormap.from_list(
    "ice_plastic_strain", matplotlib.colormaps["Reds"](np.linspace(0.25, 1.0, 256)))


def scatter_particles(ax, fluid, ice, size):
    """Draws the fluid coloured by pressure and the ice by plastic strain; returns the two
    mappables (None where absent)."""
    fs = ics = None
    if fluid is not None:
        fs = ax.scatter(fluid["x"], fluid["y"], c=fluid["p"] / 1e3, s=size, cmap="Blues", linewidths=0)
    if ice is not None:
        top = max(0.1, float(ice["plastic_strain"].max()))
        ics = ax.scatter(ice["x"], ice["y"], c=ice["plastic_strain"], s=1.5 * size, cmap=ICE_COLOURS,
                         vmin=0.0, vmax=top, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return fs, ics


def read_snapshot(path, keys):
    with h5py.File(path, "r") as f:
        return float(f.attrs["time"]), {k: f[k][:] for k in keys}


BREAKUP_EVENTS = (("max_plastic_strain", 0.1, "plastic strain 0.1"),
                  ("through_cracks", 1, "first crack through the thickness"),
                  ("pieces", 2, "first piece boundary"))


def breakup_times(ts):
    """(t_s, what) of the breakup's first moments in the time series: the floe's plastic strain
    first reaching the paper's 0.1, its first crack through the thickness, its first piece."""
    events = []
    for column, level, what in BREAKUP_EVENTS:
        for t, v in zip(ts.get("t_s", []), ts.get(column, [])):
            if v >= level:
                events.append((t, what))
                break
    return events


def snapshot_times(files):
    times = []
    for path in files:
        with h5py.File(path, "r") as f:
            times.append(float(f.attrs["time"]))
    return times


def plot_snapshots(out, name, count, events=()):
    """count snapshots spread over the run, plus the first one at or after each breakup event
    (a long run's even spread can miss the breakup that Figs. 8-9 show)."""
    fluid = sorted(glob.glob(os.path.join(out, "snapshots", "fluid_*.h5")))
    ice = sorted(glob.glob(os.path.join(out, "snapshots", "ice_*.h5")))
    n = max(len(fluid), len(ice))
    if n == 0:
        return []
    picks = {round(k * (n - 1) / max(1, count - 1)): "" for k in range(count)} if count > 0 else {}
    if events and ice:
        times = snapshot_times(ice)
        for t, what in events:
            k = next((j for j, tj in enumerate(times) if tj >= t - 1e-9), None)
            if k is not None:
                picks[k] = ", ".join(filter(None, (picks.get(k), what)))
    written = []
    for k in sorted(picks):
        time, fl, ic = None, None, None
        if k < len(fluid):
            time, fl = read_snapshot(fluid[k], ("x", "y", "p"))
        if k < len(ice):
            time, ic = read_snapshot(ice[k], ("x", "y", "plastic_strain"))
        fig = snapshot_figure(name, time, fl, ic, picks[k])
        path = os.path.join(out, "plots", f"snapshot_{k:06d}.png")
        fig.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
    return written


def snapshot_figure(name, time, fl, ic, event=""):
    """The particles at one time: the whole tank, and with a floe (ic) a second panel on it,
    its title naming the breakup event the snapshot follows, if any."""
    if ic is None:
        fig, ax = plt.subplots(figsize=(10, 4))
        axes = [ax]
    else:
        # Panel heights in proportion to what they show at equal aspect.
        (xa, xb), (ya, yb) = floe_window(ic["x"], ic["y"])
        xs = [v for d in (fl, ic) if d is not None for v in (d["x"].min(), d["x"].max())]
        ys = [v for d in (fl, ic) if d is not None for v in (d["y"].min(), d["y"].max())]
        tank = max(0.04, (max(ys) - min(ys)) / max(max(xs) - min(xs), 1e-9))
        zoom = (yb - ya) / (xb - xa)
        fig, axes = plt.subplots(2, 1, figsize=(10, 10 * (tank + zoom) + 3.5),
                                 gridspec_kw={"height_ratios": [tank, zoom]})
    fs, ics = scatter_particles(axes[0], fl, ic, 2)
    axes[0].set_title(f"{name}: particles at t = {time:.3f} s")
    if ic is not None:
        scatter_particles(axes[1], fl, ic, 12)
        axes[1].set_xlim(xa, xb)
        axes[1].set_ylim(ya, yb)
        axes[1].set_title(f"{name}: the floe at t = {time:.3f} s" + (f" (first snapshot after: {event})" if event else ""))
    for mappable, label in ((fs, "fluid pressure p [kPa]"), (ics, "accumulated plastic strain [-]")):
        if mappable is not None:
            fig.colorbar(mappable, ax=axes[-1], label=label, orientation="horizontal", fraction=0.05, pad=0.12,
                         aspect=40)
    return fig


def series_figure(name, ts, columns, ylabel, title, labels=None, counts=False):
    """One panel of time series, titled with the case and the time span; None without the
    columns. counts: integer ticks, and each line dashed differently so that equal counts
    (pieces and fragments, often) stay visible on top of each other."""
    cols = [c for c in columns if c in ts]
    if not cols or "t_s" not in ts or not len(ts["t_s"]):
        return None
    fig, ax = plt.subplots(figsize=(8, 3.5))
    styles = ("-", "--", ":")
    for k, c in enumerate(cols):
        ax.plot(ts["t_s"], ts[c], label=(labels or {}).get(c, c), lw=1.5 if counts else 1,
                ls=styles[k % len(styles)] if counts else "-", drawstyle="steps-post" if counts else "default")
    if counts:
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    t = ts["t_s"]
    ax.set_title(f"{name}: {title}, t = {t[0]:.3g} to {t[-1]:.4g} s")
    if len(cols) > 1:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def plot_series(out, name, ts, columns, ylabel, title, filename, labels=None, counts=False):
    fig = series_figure(name, ts, columns, ylabel, title, labels, counts)
    if fig is None:
        return None
    path = os.path.join(out, "plots", filename)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", help="output folder of a floecoupler run")
    p.add_argument("--snapshots", type=int, default=4,
                   help="snapshot plots spread over the run (4), besides those after the breakup's first events")
    a = p.parse_args(argv)
    if not os.path.isdir(a.out):
        print(f"plot_run: {a.out}: not a folder; expected the --out folder of a run", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(a.out, "plots"), exist_ok=True)
    name = case_name(a.out)
    ts = read_timeseries(a.out)
    written = plot_snapshots(a.out, name, a.snapshots, breakup_times(ts))
    probes = sorted(c for c in ts if c.startswith("fluid_eta_"))
    pressure_probes = sorted((c for c in ts if c.startswith("fluid_p_probe_")), key=lambda c: int(c.split("_")[3]))
    pieces = {"pieces": "pieces across the floe", "fragments": "fragments (chips included)",
              "pieces_by_cracks": "pieces by cracks through the thickness (eps_p >= 0.1)"}
    if "through_cracks" in ts:
        ts["pieces_by_cracks"] = [n + 1 for n in ts["through_cracks"]]
    labels = probe_labels(a.out)
    for args in [(probes, "elevation eta [m]", "wave elevation at the probes", "wave_elevation.png", labels),
                 (pressure_probes, "pressure p [Pa]", "pressure at the probes", "pressure_probes.png", labels),
                 (["heave_m"], "heave [m]", "heave of the floe's middle", "heave.png"),
                 (["pieces", "fragments", "pieces_by_cracks"], "count [-]", "number of ice pieces", "pieces.png", pieces,
                  True)]:
        path = plot_series(a.out, name, ts, *args)
        if path:
            written.append(path)
    print(f"plot_run: wrote {len(written)} plots into {os.path.join(a.out, 'plots')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
