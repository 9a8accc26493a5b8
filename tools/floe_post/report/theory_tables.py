"""The report's tables of linear hydroelastic theory, from the paper's case files: the floe of
cases A and B in its regular wave, Fig. 13's minimum breaking heights, and Figs. 19 and 22 by
the breaking cascades."""
import math
import os

import numpy as np

from floe_post import plate
from floe_post.report.cells import first_piece_length, fmt
from floe_post.report.runs import EXPERIMENT, MIN_HEIGHT_CASES
from floe_post.waves import wavenumber


def linear_theory_lines(envelopes):
    """The table of linear hydroelastic theory for cases A and B as their case files give them,
    beside the experiment: where the floe's bending envelope peaks."""
    lines = ["", "## Linear hydroelastic theory for the same floes (`tools/research.py hydroelastic_floe`)", "",
             "A free thin elastic plate (plane strain, draft neglected) in the case's incident wave, with the "
             "waves it reflects and radiates (eigenfunction matching, 40 evanescent modes). It gives where the "
             "surface stress amplitude peaks along the floe and how large it is at the case's wave height, and how "
             "flat the peak is: the stress at the experiment's breaking point against the peak, and the stretch of "
             "the floe within 2% of the peak. "
             "Computed from cases/paper/ when this report is written.", "",
             "| case file | peak surface stress: x / D (error vs exp.) | experiment | peak / sigma_f | middle / sigma_f "
             "| at the experiment's point / peak | within 2% of the peak: x / D | reflection R | transmission T |",
             "|---|---|---|---|---|---|---|---|---|"]
    for base, (case, x, stress, sol, i) in envelopes.items():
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
    rows = []
    for base in MIN_HEIGHT_CASES:
        path = os.path.join(cases_dir, base + ".yaml")
        if not os.path.exists(path):
            continue
        case = plate.case_from_yaml(path)
        x, stress, sol, i = plate.bending_envelope(case)
        h_min = 2.0 * case["A"] * case["sigma_f"] / stress[i]  # the stress grows as H
        k = wavenumber(case["omega"], case["h"], case["g"])
        wavelength = 2.0 * math.pi / k
        miche = 0.142 * wavelength * math.tanh(k * case["h"])  # the steepest wave of that length
        rows.append((case["L"] / wavelength, base, case["th"] / wavelength,
                     1000.0 * case["g"] * h_min / case["sigma_f"], h_min / case["D"], h_min / miche,
                     x[i] / case["L"]))
    if not rows:
        return []
    lines = ["", "## Minimum breaking wave height by linear theory (Table 3, Fig. 13)", "",
             "The paper sweeps rho g H / sigma_f in steps of 0.0025 for cases C-I and takes the smallest "
             "height that brings the accumulated plastic strain to about 0.1 (`floecoupler sweep`); its text "
             "gives no numbers, only the trends: H_min falls as L_i / L grows and, near L_i / L = 0.8, rises "
             "with th_i / L. Here the linear plate's answer: the height at which its "
             "peak surface stress reaches sigma_f, rho the water's. Computed from cases/paper/ when this report "
             "is written. Above 1 in the Miche column, the wave would break before it reached that height "
             "(H = 0.142 L tanh k D): linear theory says no regular wave breaks that floe.", "",
             "| case | L_i / L | th_i / L | rho g H_min / sigma_f | H_min / D | H_min / Miche's limit | peak at x / L_i |",
             "|---|---|---|---|---|---|---|"]
    for ratio, base, th_ratio, rgh, hd, miche, at in sorted(rows):
        lines.append(f"| {base} | {ratio:.3f} | {th_ratio:.4f} | {rgh:.4f} | {hd:.4f} | {miche:.2f} | {at:.2f} |")
    return lines


def focused_linear_lines(estimates):
    """Fig. 22 by linear hydroelastic theory: each group of cases/paper/ breaks the floe where and
    when a piece first reaches the strength, and each part goes on as a free plate of its own
    (floe_post.focused)."""
    rows, readings = [], set()
    for _, af, out in estimates:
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
            "(`tools/research.py focused_group_envelope`). It breaks where and when a piece first reaches the strength; each "
            "part then goes on as a free plate of its own in the same incident group, with its steady answer from "
            "the break on (the neighbours' scattering and the transient left out); in the last column the breaks are "
            "hinges instead, which carry shear and no moment. The particle reading (A.9, the "
            "case files' default) needs about sigma_f / (1 - dx / th) = " + " or ".join(sorted(readings)) +
            " sigma_f at the surface; the surface reading sigma_f. Places from the floe's up-wave edge "
            "in D, times t - t_f in sqrt(D/g). Computed from cases/paper/ (the focus at the floe's middle) when "
            "this report is written.", "",
            "| A_f / D | focus at x / D | intact floe's peak tension / sigma_f | at x / D (t - t_f) "
            "| pieces, particle reading | breaks at x / D (t - t_f) | pieces, surface reading | breaks at x / D (t - t_f) "
            "| breaks as hinges, particle reading: x / D (t - t_f) |",
            "|---|---|---|---|---|---|---|---|---|"] + rows


def solitary_linear_lines(estimates, best):
    """Fig. 19 by linear hydroelastic theory: each solitary case's floe under the wave's linear
    components breaks where and when a piece first reaches the strength, and each part goes on as
    a free plate of its own (floe_post.solitary); beside it the SPH run's first plastic strain and
    first piece."""
    rows, readings = [], set()
    for name, h, out in estimates:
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
            "the floe's up-wave edge written as linear components (`tools/research.py solitary_wave_envelope`). It "
            "breaks where and when a piece first reaches the strength; each part then goes on as a free plate of its "
            "own; in the hinged column the breaks are hinges instead, which carry "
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
