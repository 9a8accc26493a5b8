"""How far a crack in the floe has opened, and whether water has come into it, per ice snapshot
of a run (floe_post.cracks): the separation model's effect (Section 5.1.6) as numbers.

  tools/research.py crack_opening RUN_DIR [--at ALONG_OVER_D] [--every K]
"""
import argparse
import sys

from floe_post.cracks import opening_series


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", help="a run's output folder")
    p.add_argument("--at", type=float, help="the place, along the floe from its up-wave edge, in D")
    p.add_argument("--every", type=int, default=1, help="every K-th snapshot (default 1)")
    a = p.parse_args(argv)
    if a.every < 1:
        p.error(f"--every {a.every}: expected a whole number of at least 1")
    place, what, dx, rows = opening_series(a.run, a.at, a.every)
    print(f"crack at {place:.4g} D from the up-wave edge ({what}); openings in mm and in dx")
    print(f"{'t / sqrt(D/g)':>14} {'smallest':>16} {'largest':>16} {'fluid in it':>12}")
    for t, lo, hi, wet in rows:
        wet_text = "-" if wet is None else str(wet)
        print(f"{t:14.3f} {lo * 1e3:9.2f} ({lo / dx:4.2f}) {hi * 1e3:9.2f} ({hi / dx:4.2f}) {wet_text:>12}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
