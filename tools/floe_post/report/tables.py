"""The report's tables of the SPH runs, from their digests."""
from floe_post.report.cells import (crack_text, first_fracture_time, first_piece_length, fmt, focused_cells,
                                    fracture_length, incident_text, pieces_text, progress_text, size_text,
                                    status_text, yield_text)
from floe_post.report.runs import (ABLATIONS, EXPERIMENT, FOCUSED, FROZEN, PAPER, REGULAR, SEPARATION, SOLITARY,
                                   VARIANTS, base_case, paper_value)


def regular_lines(best):
    """Section 5.1.2, Table 2: each regular run's fracture length against the experiment and the
    paper, its first yield, the peak tension before it, the crack, the incident wave."""
    lines = ["", "## Fracture length, regular waves (Section 5.1.2, Table 2)", "",
             "| case | dx | tank | fracture length / D (crack: to the breaking point, pieces not apart yet) | experiment | error vs exp. | paper | error vs paper "
             "| first fracture t / sqrt(D/g) | first yield (eps_p > 0): x / D (error vs exp.) at t / sqrt(D/g); each site past eps_p 0.1 "
             "| peak tension before the yield: x / D (error vs exp.), sxx at t / sqrt(D/g) "
             "| largest plastic strain, last snapshot: x / D (error vs exp.), eps_p at t / sqrt(D/g) "
             "| incident wave before the yield: H / H of the case, mean (range), reflection K_R; periods from t / sqrt(D/g) "
             "| pieces | wall s (legs) | status |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    lines += [regular_row(name, best[name]) for name in REGULAR]
    return lines + ["", goal_line(best), "", f"Variants: {VARIANTS}", "",
                    "Incident wave: the right-going wave at the wavemaker's frequency, separated from the left-going "
                    "one at the run's two probes up-wave of the floe (Goda & Suzuki 1976, `tools/research.py "
                    "wave_reflection`), one value per whole period from when the full-height wave passed the farther "
                    "probe to the first yield. The piston reflects: what the floe sends back returns as incident wave, "
                    "so a height ratio away from 1 says the floe did not see the case's wave."]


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
            if name.endswith(ABLATIONS) or base_case(name) != base:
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
             "n (docs/coupling.md); fracture lengths as in the first table.", "",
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


def solitary_lines(best):
    lines = ["", "## Solitary waves: first piece length (Section 5.2, Fig. 19)", "",
             "| H / D | dx, tank | pieces (by cracks through the thickness) | first piece length / D (through crack: cut off by a "
             "crack through the thickness, pieces not apart yet) | largest plastic strain, last snapshot: x / D, eps_p at t / sqrt(D/g) | status |",
             "|---|---|---|---|---|---|"]
    for name, h in SOLITARY:
        d = best[name] or {}
        s = d.get("summary")
        if s is None:
            lines.append(f"| {h} | {size_text(d)} | missing | | | {progress_text(best[name]) or 'not run'} |")
            continue
        lf, kind = first_piece_length(s)
        lines.append(f"| {h} | {size_text(d)} | {pieces_text(s)} | {fmt(lf)}{kind} | {crack_text(d)} | {status_text(s)} |")
    return lines


def separation_lines(best):
    lines = ["", "## Separation model (Section 5.1.6, Fig. 17)", "",
             "Each pair is one case with the separation model (Eq. 40 breaks a stretched bond) and without it "
             "(ice.separation=false). The opening is measured at the first fracture event of the run with the "
             "model, for both, where the two folders were digested together (else at each run's own first "
             "fracture event or breaking point; the place is in the table) (`tools/research.py crack_opening`): per "
             "row of the floe the largest stretch, beyond dx, of the start lattice's neighbour pairs within dx of "
             "that place; the smallest row's is the opening through the thickness. The fluid particles are those "
             "inside the opening.", "",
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
    return lines


def focused_lines(best):
    lines = ["", "## Focused wave groups: piece count (Section 5.3, Fig. 22)", "",
             "The paper: the pieces grow in number with A_f, and there is always a crack near the focal point. Places "
             "are from the floe's up-wave edge; the focus's is where it lay at the start. The reduced profile's tank is "
             "14.75 D long, the floe 4 D from the paddle and the focus at its middle at t = 38 sqrt(D/g); a run in "
             "the 21 D tank had its floe 8 D from the paddle and the focus 2 D along it at t = 46, a group whose "
             "slow components the paddle's ramp had cut (`tools/research.py focused_tank_geometry` compares the "
             "two tanks' linear groups with the paper's).", "",
             "| A_f / D | dx, tank | pieces (by cracks through the thickness) | piece lengths / D (by cracks where none parted) "
             "| cracks through the thickness at x / D | focus at x / D | nearest crack to the focus / D (+: down-wave of it) | status |",
             "|---|---|---|---|---|---|---|---|"]
    for name, af in FOCUSED:
        d = best[name] or {}
        s = d.get("summary")
        status = status_text(s) if s else progress_text(best[name]) or "not run"
        if not s:
            lines.append(f"| {af} | {size_text(d)} | missing | | | | | {status} |")
            continue
        lines.append(f"| {af} | {size_text(d)} | {pieces_text(s)} | {focused_cells(s, d.get('focus_along_over_D'))} | {status} |")
    return lines


def code_text(d):
    """The build of the ice solver that made the run: "0.1.0+g<commit>", or why it is not known."""
    code = d.get("code")
    if not code:
        return "not recorded (digested before builds named their commit)" if "code" not in d else "no summary yet"
    ice = code.get("ice") or code.get("floecoupler")
    return ice if ice and "+g" in ice else f"{ice or '?'} (no commit: built before builds named it)"


def runs_lines(best):
    """Which machine digested each run, when the runner started it, and which build ran it."""
    shown = [d for d in best.values() if d]
    if not shown:
        return []
    return ["", "## Runs", "", "| run | machine | started | digested | ice solver build |", "|---|---|---|---|---|"] + [
        f"| {d['name']} | {d['host']} ({d['machine']}, {d['cores']} cores) | {d.get('started') or '-'} | {d['digested']} "
        f"| {code_text(d)} |"
        for d in shown]
