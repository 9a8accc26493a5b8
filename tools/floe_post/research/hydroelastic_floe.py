"""Linear hydroelastic reference for a floe in regular waves: where does it bend most?

    tools/research.py hydroelastic_floe cases/paper/case_b.yaml [--modes 40] [--json]

Solves a regular-wave case's floe as a free thin elastic plate with the waves it reflects and
radiates (floe_post.plate) and prints where linear theory puts the largest surface stress, how
large it is against the flexural strength, and the reflection and transmission.
"""
import argparse
import json
import sys

from floe_post import plate


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="a regular-wave case file, e.g. cases/paper/case_b.yaml")
    p.add_argument("--modes", type=int, default=40, help="evanescent modes per region (40)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    args = p.parse_args(argv)
    case = plate.case_from_yaml(args.case)
    try:
        x, stress, sol, i = plate.bending_envelope(case, args.modes)
    except (ValueError, RuntimeError) as e:
        sys.exit(f"{plate.TOOL}: {args.case}: {e}")
    D = case["D"]
    out = {"case": case["name"], "peak_along_m": float(x[i]), "peak_along_over_D": float(x[i] / D),
           "peak_surface_stress_Pa": float(stress[i]),
           "peak_over_flexural_strength": float(stress[i] / case["sigma_f"]),
           "middle_surface_stress_Pa": float(stress[len(x) // 2]),
           "reflection": abs(sol["R"]), "transmission": abs(sol["T"]),
           "energy_balance": abs(sol["R"]) ** 2 + abs(sol["T"]) ** 2}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{case['name']}: largest surface stress {stress[i] / 1e3:.2f} kPa "
              f"({stress[i] / case['sigma_f']:.2f} sigma_f) at {x[i]:.3f} m ({x[i] / D:.3f} D) "
              f"from the up-wave edge; at the middle {stress[len(x) // 2] / 1e3:.2f} kPa. "
              f"|R| = {abs(sol['R']):.3f}, |T| = {abs(sol['T']):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
