"""Writes docs/validation.md and its figures from the output folders of the paper's runs and the
archive of their digests (never typed by hand).

  /usr/bin/python3 tools/validation_report.py [RUNS_DIR ...] [--archive docs/validation-runs]
                                              [--out docs/validation.md] [--figures DIR | --no-figures]

Each RUNS_DIR holds one output folder per run, named after the case file (case_a, case_b,
case_a_no_treatment, case_b_no_separation, solitary_h015, ..., focused_a010), as written by
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a
  floecoupler run cases/paper/case_a.yaml --out RUNS_DIR/case_a_no_treatment --set run.schedule=per_substep_force
  floecoupler run cases/paper/case_b.yaml --out RUNS_DIR/case_b_no_separation --set ice.separation=false
and the two validation cases whose curves the report draws, dam_break and oscillating_plate
(floe_post.report.runs.REFERENCE_RUNS gives their commands). Every number the report shows of a
run is first taken from its folder into a digest (one JSON object per run, naming the run and
the machine, not the folder). With --archive, the digests are also kept in that folder, one
NAME.json per run, and the report is written from the most advanced digest of each run: a
finished run beats one in progress, interrupted or failed, then the later simulated time;
between two tanks (a profile that moved the floe) the finished run, else the newer one
(RUNS/NAME.started, written by tools/run_paper_validation.sh). The archive, committed with the
report, lets runs made on different days and machines stand in one report, and the report be
written again from it alone (`--archive docs/validation-runs`). Missing runs are listed as
missing, not guessed; a run still going (or stopped without a summary) is listed with how far
its timeseries.csv got. The wall time is the sum of the run's legs when
tools/run_paper_validation.sh left RUNS_DIR/NAME.legs (one line of seconds per leg: a resumed
run has several), else the summary's wall_seconds. The figures go to DIR (default: the folder
validation-figures beside --out), the report links them.
"""
import argparse
import os
import sys

from floe_post.report import tables, theory, theory_tables
from floe_post.report.archive import best_digests
from floe_post.report.runs import PAPER_CASES, REFERENCE_RUNS, REPO

# The curves of cases/validation/ runs: the file, the figure and what it shows.
REFERENCE_FIGURES = {"dam_break": ("dam_break_front.png", "dam_break_front", "the dam break's front"),
                     "oscillating_plate": ("plate_tip.png", "plate_tip", "the oscillating plate's tip")}


def command_text(runs, archive):
    """The command that wrote the report, as a reader would type it: run folders as RUNS_DIR, the
    archive relative to the repository when it is in it."""
    words = ["tools/validation_report.py"] + ["RUNS_DIR"] * min(len(runs), 1) + (["..."] if len(runs) > 1 else [])
    if archive:
        path = os.path.abspath(archive)
        inside = os.path.commonpath([path, REPO]) == REPO
        words += ["--archive", os.path.relpath(path, REPO) if inside else "ARCHIVE"]
    return " ".join(words)


def figure_lines(folder, link, best, envelopes, focused, solitary):
    """Draws the figures into FOLDER; the report's lines that show them (LINK: FOLDER from the
    report's folder) and say which curve has no digest yet and what run makes it."""
    from floe_post.report import figures  # matplotlib takes a second to import: only when drawing
    drawn = [("fracture_lengths.png", figures.fracture_lengths(best, envelopes)),
             ("solitary_first_piece.png", figures.solitary_first_piece(best, solitary)),
             ("focused_pieces.png", figures.focused_pieces(best, focused))]
    missing = []
    for name, (filename, draw, what) in REFERENCE_FIGURES.items():
        drawn.append((filename, getattr(figures, draw)(best.get(name))))
        if drawn[-1][1] is None:
            missing.append(f"Not drawn yet, {what}: no digest of {name} with its curve. `{REFERENCE_RUNS[name]}`, "
                           "then this report's command with that RUNS_DIR, draws it.")
    os.makedirs(folder, exist_ok=True)
    lines = ["", "## Figures"]
    for filename, figure in drawn:
        if figure is not None:
            fig, caption = figure
            figures.save(fig, os.path.join(folder, filename))
            lines += ["", f"![{filename[:-4].replace('_', ' ')}]({link}/{filename})", "", caption]
    return lines + sum((["", m] for m in missing), [])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="*", help="folders of run output folders")
    p.add_argument("--archive", help="folder of the runs' digests, read and updated")
    p.add_argument("--out", default="docs/validation.md")
    p.add_argument("--cases", default=PAPER_CASES, help="the paper's case files, for the linear theory (cases/paper)")
    p.add_argument("--figures", help="folder of the figures (validation-figures beside --out)")
    p.add_argument("--no-figures", action="store_true", help="write the tables only")
    a = p.parse_args(argv)
    if not a.runs and not a.archive:
        p.error("give a RUNS_DIR, an --archive, or both")
    best = best_digests(a.runs, a.archive)
    envelopes = theory.regular_envelopes(a.cases)
    focused = theory.focused_estimates(a.cases)
    solitary = theory.solitary_estimates(a.cases)
    out_dir = os.path.dirname(os.path.abspath(a.out))
    lines = ["# Validation report", "",
             f"Generated by `{command_text(a.runs, a.archive)}` from the runs' digests (each run's numbers, taken "
             "from its summary.json, time series and snapshots) and the paper's case files. Do not edit by hand.", "",
             "Goal: both fracture lengths within 5% of the experiment at the paper's resolution (D/80). The tank "
             "column tells the paper's 60 D tank from the reduced profile of tools/run_paper_validation.sh."]
    if not a.no_figures:
        folder = a.figures or os.path.join(out_dir, "validation-figures")
        lines += figure_lines(folder, os.path.relpath(os.path.abspath(folder), out_dir), best, envelopes,
                              focused, solitary)
    lines += tables.regular_lines(best)
    lines += tables.frozen_force_lines(best)
    lines += theory_tables.linear_theory_lines(envelopes)
    lines += theory_tables.min_height_lines(a.cases)
    lines += tables.solitary_lines(best)
    lines += theory_tables.solitary_linear_lines(solitary, best)
    lines += tables.separation_lines(best)
    lines += tables.focused_lines(best)
    lines += theory_tables.focused_linear_lines(focused)
    lines += tables.runs_lines(best)
    os.makedirs(out_dir, exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"validation_report: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
