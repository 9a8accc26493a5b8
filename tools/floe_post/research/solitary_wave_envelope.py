"""Linear hydroelastic estimate for a floe under a solitary wave: where does it break first?

    tools/research.py solitary_wave_envelope cases/paper/solitary_h015.yaml [--left-edge 8] [--json]

Prints where and when the intact floe's surface tension peaks (floe_post.solitary), and the
cascades of breaks (the strength at the surface, and the paper's reading at the particles, A.9),
with the parts free plates and with the breaks as hinges that carry shear: the first piece from
the up-wave edge is Fig. 19's L_f. --left-edge: the floe's up-wave edge from the paddle in D, for
the times t / sqrt(D/g) (default: the case's; the reduced profile of tools/run_paper_validation.sh
puts it at 8 D).
"""
import argparse
import json
import sys

import numpy as np

from floe_post.solitary import TOOL, case_from_yaml, estimate


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a solitary-wave case file, e.g. cases/paper/solitary_h015.yaml")
    p.add_argument("--left-edge", type=float, help="the floe's up-wave edge from the paddle, in D")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON, the envelope included")
    args = p.parse_args(argv)
    case = case_from_yaml(args.case)
    if args.left_edge is not None:
        if not args.left_edge >= 0:
            sys.exit(f"{TOOL}: --left-edge {args.left_edge:g}: expected a distance from the paddle in D, 0 or more")
        case["left_edge"] = args.left_edge * case["D"]
    try:
        out = estimate(case, modes=args.modes)
    except (ValueError, RuntimeError, np.linalg.LinAlgError) as e:
        sys.exit(f"{TOOL}: {args.case}: {e}")
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    t0 = out["crest_at_edge_t_nd"]
    print(f"{out['case']}: H = {out['H_over_D']:g} D (T = {out['T_nd']:.2f} sqrt(D/g), {out['components']} components "
          f"up to w = {out['omega_max_nd']:.2f} sqrt(g/D)); Goring's crest at the up-wave edge "
          f"({out['left_edge_over_D']:g} D from the paddle) at t = {t0:.2f} sqrt(D/g); linear crest at the far "
          f"end {out['crest_at_far_end_over_H']:.3f} H.")
    print(f"  intact floe: largest surface tension {out['peak_over_sigma_f']:.2f} sigma_f at "
          f"{out['peak_along_over_D']:.3f} D ({out['peak_fibre']} fibre), t = {t0 + out['peak_tau_nd']:.2f}")
    for key, label in (("surface", "the tensile yield at the surface"),
                       ("particles", f"the particle reading ({out['particle_reading_over_sigma_f']:.2f} sigma_f at the surface)")):
        c = out["cascade"][key]
        used = " (this case's reading)" if key == out["strength_at"] else ""
        breaks = ", ".join(f"{x:.3f} D at t = {t0 + tau:.2f}" for tau, x in c["breaks"]) or "none"
        print(f"  breaking in turn at {label}{used}: {c['pieces']} piece(s), first piece {c['first_piece_over_D']:.3f} D; "
              f"breaks {breaks}; lengths {c['piece_lengths_over_D']} D")
        c = out["hinged_cascade"][key]
        breaks = ", ".join(f"{x:.3f} D at t = {t0 + tau:.2f}" for tau, x in c["breaks"]) or "none"
        print(f"    the breaks as hinges (shear carried across): {c['pieces']} piece(s), first piece "
              f"{c['first_piece_over_D']:.3f} D; breaks {breaks}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
