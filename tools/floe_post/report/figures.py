"""The report's figures, drawn from the digests and the linear theory into PNG files: the
fracture lengths of cases A and B, Fig. 19's first piece, Fig. 22's piece count, the dam
break's front and the oscillating plate's tip. Each function returns (figure, caption), or None
when the digests hold nothing to draw."""
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

from floe_post.report.cells import first_piece_length, fracture_length  # noqa: E402
from floe_post.report.runs import (ABLATIONS, DAM_BREAK_DATA, EXPERIMENT, FOCUSED, REGULAR, SOLITARY,  # noqa: E402
                                   base_case, paper_value)

DPI = 100


def save(fig, path):
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)


def fracture_lengths(best, envelopes):
    """Each regular run's fracture length (to its first piece boundary, else to its breaking
    point) against the experiment (with its 5% band), the paper's value for that run and the
    linear plate's peak surface stress."""
    bases = ("case_a", "case_b")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, base in zip(axes, bases):
        names = [n for n in REGULAR if base_case(n) == base]
        exp = EXPERIMENT[base]
        ax.axhspan(0.95 * exp, 1.05 * exp, color="0.88", label="experiment +-5%")
        ax.axhline(exp, color="k", lw=1.2, label=f"experiment (Wang et al.), {exp} D")
        if base in envelopes:
            case, x, _, _, i = envelopes[base]
            ax.axhline(x[i] / case["D"], color="tab:blue", ls=":", lw=1.2, label="linear plate: peak surface stress")
        labels = []
        for k, name in enumerate(names):
            d = best.get(name) or {}
            s = d.get("summary")
            fl, kind = fracture_length(s, d) if s else (None, "")
            pap = paper_value(name)
            if pap is not None:
                ax.plot(k, pap, marker="_", ms=22, mew=2, color="tab:red", ls="none",
                        label="paper (Zhang et al.)" if k == 0 else None)
            short = name[len(base) + 1:] or "as the case file"
            if fl is None:
                labels.append(f"{short}\n({'not run' if not d else 'no length yet'})")
                continue
            labels.append(short)
            face = "tab:green" if not kind else "white"
            ax.plot(k, fl, marker="s" if name.endswith(ABLATIONS) else "o", ms=8, mec="tab:green", mfc=face,
                    ls="none")
        ax.plot([], [], "o", mec="tab:green", mfc="tab:green", label="SPH: to the first piece boundary")
        ax.plot([], [], "o", mec="tab:green", mfc="white", label="SPH: to the breaking point (pieces not apart)")
        ax.plot([], [], "s", mec="tab:green", mfc="white", label="SPH ablation (square)")
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(labels, rotation=35, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(names) - 0.4)
        ax.set_ylabel("fracture length / D")
        ax.set_title(f"{base.replace('_', ' ')}: fracture length")
        ax.grid(axis="y", alpha=0.3)
    handles, texts = axes[0].get_legend_handles_labels()
    fig.legend(handles, texts, loc="upper center", ncol=4, fontsize=8, bbox_to_anchor=(0.5, 1.08))
    return fig, ("Fracture length of cases A and B (Section 5.1.2, Table 2): each run of the table below, from "
                 "the floe's up-wave edge to its first piece boundary or, while the pieces have not parted, to "
                 "its breaking point (the largest plastic strain once past 0.1), against the experiment with "
                 "its 5% band, the paper's value for that run (red) and where the linear plate's surface "
                 "stress peaks (blue).")


def solitary_first_piece(best, estimates):
    """Fig. 19: the first piece's length against the wave height, SPH and linear theory."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    if estimates:
        h = [r[1] for r in estimates]
        for key, marker, label in (("particles", "^", "particle reading (the case files')"),
                                   ("surface", "v", "surface reading")):
            ax.plot(h, [r[2]["cascade"][key]["first_piece_over_D"] for r in estimates], marker=marker, ls="--",
                    color="tab:blue" if key == "particles" else "tab:purple", label=f"linear plate, {label}")
    drawn = False
    for name, h in SOLITARY:
        s = (best.get(name) or {}).get("summary")
        lf, kind = first_piece_length(s) if s else (None, "")
        if lf is not None:
            ax.plot(h, lf, "o", ms=9, mec="tab:green", mfc="white" if kind else "tab:green", ls="none")
            drawn = True
    if not (drawn or estimates):
        plt.close(fig)
        return None
    ax.plot([], [], "o", mec="tab:green", mfc="tab:green", label="SPH: parted")
    ax.plot([], [], "o", mec="tab:green", mfc="white", label="SPH: cut off by a crack through the thickness")
    ax.set_xlabel("solitary wave height H / D")
    ax.set_ylabel("first piece L_f / D")
    ax.set_xticks([h for _, h in SOLITARY])
    ax.set_title("Fig. 19: first piece from the up-wave edge")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, ("Fig. 19: the length of the first piece from the floe's up-wave edge against the solitary "
                 "wave's height, by the SPH runs and by the linear plate's breaking cascade (each part a free "
                 "plate of its own after its break). The paper's text gives no values for this figure, only "
                 "that L_f falls as H grows.")


def focused_pieces(best, estimates):
    """Fig. 22: the piece count against A_f, SPH and linear theory."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    # Counts are often equal: each series a little to the side, so that none hides another.
    if estimates:
        for shift, key, cascade, marker, colour, label in (
                (-0.003, "particles", "cascade", "^", "tab:blue", "linear plate, particle reading (the case files')"),
                (-0.0015, "surface", "cascade", "v", "tab:purple", "linear plate, surface reading"),
                (0.0, "particles", "hinged_cascade", "x", "tab:gray", "linear plate, breaks as hinges")):
            ax.plot([r[1] + shift for r in estimates], [r[2][cascade][key]["pieces"] for r in estimates],
                    marker=marker, ls="--", color=colour, label=label)
    drawn = False
    for name, af in FOCUSED:
        s = (best.get(name) or {}).get("summary")
        if not s:
            continue
        drawn = True
        ax.plot(af + 0.0015, s.get("pieces"), "o", ms=8, color="tab:green", ls="none")
        if s.get("pieces_by_cracks") is not None:
            ax.plot(af + 0.003, s["pieces_by_cracks"], "o", ms=8, mec="tab:green", mfc="white", ls="none")
    if not (drawn or estimates):
        plt.close(fig)
        return None
    ax.plot([], [], "o", color="tab:green", label="SPH: pieces parted")
    ax.plot([], [], "o", mec="tab:green", mfc="white", label="SPH: pieces by cracks through the thickness")
    ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.set_xticks([af for _, af in FOCUSED])
    ax.set_xlabel("focused group amplitude A_f / D")
    ax.set_ylabel("pieces across the floe")
    ax.set_title("Fig. 22: pieces after the focused group")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, ("Fig. 22: the pieces across the floe after the focused group has passed, against its "
                 "amplitude, by the SPH runs (parted by the separation test, and cut by cracks through the "
                 "thickness) and by the linear plate's breaking cascades. The paper's text gives no counts, "
                 "only that they grow with A_f and that there is always a crack near the focal point.")


def read_dam_break_data():
    """{set: (T, Z)} of tests/data/dam_break_front.csv."""
    sets = {}
    with open(DAM_BREAK_DATA) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            sets.setdefault(row["set"], []).append((float(row["T"]), float(row["Z"])))
    return {k: np.array(v).T for k, v in sets.items()}


def dam_break_front(digest):
    front = np.array((digest or {}).get("front") or [])
    if len(front) < 2:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(front[:, 0], front[:, 1], "-", color="tab:green", label="SPH front")
    for key, marker, label in (("MM", "o", "Martin & Moyce (1952)"), ("KO", "s", "Koshizuka & Oka (1996)")):
        t, z = read_dam_break_data()[key]
        ax.plot(t, z, marker, mfc="white", color="k", ls="none", label=label)
    t = np.linspace(0.0, front[-1, 0], 50)
    ax.plot(t, 1.0 + 2.0 * t, "--", color="0.5", label="Ritter's inviscid front, Z = 1 + 2T")
    ax.set_xlabel("T = t sqrt(2 g / a)")
    ax.set_ylabel("Z = front / a")
    ax.set_title(f"Dam break on a dry bed, a = {digest['column_width_m']:g} m, dx = a / "
                 f"{digest['column_width_m'] / digest['dx_m']:.0f}")
    ax.set_ylim(0.0, max(front[:, 1].max(), 14.0) * 1.05)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, ("The dam break's surge front (cases/validation/dam_break.yaml: a column a wide and 2a high "
                 "released at t = 0 against the back wall) against the experiments of Martin & Moyce and "
                 "Koshizuka & Oka (tests/data/dam_break_front.csv) and Ritter's shallow-water front, which "
                 "bounds it from above.")


def zero_crossing_period(t, d):
    """Twice the mean spacing of the displacement's zero crossings (linear interpolation), or None."""
    crossings = [t[k] - d[k] * (t[k + 1] - t[k]) / (d[k + 1] - d[k])
                 for k in range(1, len(d) - 1) if d[k] * d[k + 1] < 0.0]
    return 2.0 * (crossings[-1] - crossings[0]) / (len(crossings) - 1) if len(crossings) >= 2 else None


def plate_tip(digest):
    tip = np.array((digest or {}).get("tip") or [])
    if len(tip) < 2:
        return None
    period, amplitude = digest["theory_period_s"], digest["theory_amplitude_m"]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    t = np.linspace(0.0, tip[-1, 0], 400)
    ax.plot(t, 1e3 * amplitude * np.sin(2.0 * math.pi * t / period), "--", color="k",
            label=f"thin-plate theory, T = {period:.4g} s")
    measured = zero_crossing_period(tip[:, 0], tip[:, 1])
    label = "SPH tip" + (f", T = {measured:.4g} s ({measured / period - 1.0:+.1%})" if measured else "")
    ax.plot(tip[:, 0], 1e3 * tip[:, 1], "-", color="tab:green", label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip deflection [mm]")
    ax.set_title("Oscillating cantilever plate: the tip against theory")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, ("The oscillating plate's tip (cases/validation/oscillating_plate.yaml: a cantilever 0.2 m "
                 "long and 0.02 m thick started in its first bending mode) against thin-plate theory in plane "
                 "strain, its swing V_f c0 / omega from the initial tip speed V_f c0.")
