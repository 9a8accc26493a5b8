"""Linear hydroelastic estimate for a floe under a focused wave group: where does it bend most?

    tools/research.py focused_group_envelope cases/paper/focused_a010.yaml [--focus-along 2] [--json]

Prints where and when the intact floe's surface tension over the group's passage peaks, the
stretches of the floe where it reaches the strength (--json adds the whole envelope), and the
piece counts of floe_post.focused's cascades. --focus-along: the focus's distance from the floe's
up-wave edge in D (default: the case's x_focus - left_edge; the reduced profile of
tools/run_paper_validation.sh puts it at the floe's middle, 1.875 D).
"""
import argparse
import json
import sys

import numpy as np

from floe_post.focused import TOOL, case_from_yaml, estimate


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a focused-wave case file, e.g. cases/paper/focused_a010.yaml")
    p.add_argument("--focus-along", type=float, help="the focus from the floe's up-wave edge, in D")
    p.add_argument("--window", type=float, default=20.0, help="t - t_f from -W to W, in sqrt(D/g) (20)")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON, the envelope included")
    args = p.parse_args(argv)
    case = case_from_yaml(args.case)
    if args.focus_along is not None:
        case["focus_along"] = args.focus_along * case["D"]
    if not args.window > 0:
        sys.exit(f"{TOOL}: --window {args.window:g}: expected a positive time in sqrt(D/g)")
    try:
        out = estimate(case, args.window, modes=args.modes)
    except (ValueError, RuntimeError, np.linalg.LinAlgError) as e:
        sys.exit(f"{TOOL}: {args.case}: {e}")
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"{out['case']}: A_f = {out['A_f_over_D']:g} D, focus {out['focus_along_over_D']:.3f} D from the "
          f"up-wave edge. Largest surface tension {out['peak_over_sigma_f']:.2f} sigma_f at "
          f"{out['peak_along_over_D']:.3f} D ({out['peak_fibre']} fibre), t - t_f = {out['peak_tau_nd']:+.2f} sqrt(D/g).")
    for key, label in (("surface", "the tensile yield at the surface"),
                       ("particles", f"the particle reading ({out['particle_reading_over_sigma_f']:.2f} sigma_f at the surface)")):
        z = out["zones_over_D"][key]
        used = " (this case's reading)" if key == out["strength_at"] else ""
        spans = ", ".join(f"{b:.3f}-{e:.3f} D (peak {pk:.3f})" for b, e, pk in z) or "none"
        print(f"  reaching {label}{used}: {len(z)} place(s): {spans}")
        c = out["cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at {t:+.2f}" for t, x in c["breaks"]) or "none"
        print(f"    breaking in turn, each piece a free plate from its break on: {c['pieces']} piece(s); "
              f"breaks (x, t - t_f): {breaks}; lengths {c['piece_lengths_over_D']} D")
        c = out["hinged_cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at {t:+.2f}" for t, x in c["breaks"]) or "none"
        print(f"    the breaks as hinges (shear carried across): {c['pieces']} piece(s); breaks (x, t - t_f): {breaks}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
