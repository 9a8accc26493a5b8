"""The incident and reflected regular wave at two probes of a run (Goda & Suzuki's two-probe
method), period by period: the incident height against the case's H and the reflection
coefficient K_R (floe_post.reflection).

  tools/research.py wave_reflection RUN_DIR [--probes I,J] [--from T] [--to T]

Times in sqrt(D/g).
"""
import argparse
import math
import sys

import numpy as np

from floe_post.reflection import TOOL, periods


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--probes", default="0,1", help="the two probes' indices in fluid.probes")
    p.add_argument("--from", dest="t_from", type=float, default=None, help="window start, sqrt(D/g)")
    p.add_argument("--to", dest="t_to", type=float, default=None, help="window end, sqrt(D/g)")
    a = p.parse_args(argv)
    try:
        probes = tuple(int(v) for v in a.probes.split(","))
        if len(probes) != 2:
            raise ValueError
    except ValueError:
        sys.exit(f"{TOOL}: --probes {a.probes!r}: expected two indices, e.g. 0,1")
    w, start, stop, rows = periods(a.run, probes, a.t_from, a.t_to)
    unit = math.sqrt(w["depth"] / w["gravity"])
    D = w["depth"]
    lam = 2 * math.pi / w["k"]
    print(f"{a.run}: regular wave H = {w['height'] / D:.4g} D, T = {w['period'] / unit:.4g} sqrt(D/g), "
          f"wavelength {lam / D:.4g} D; probes at {w['x'][0] / D:.4g} D and {w['x'][1] / D:.4g} D "
          f"({abs(w['x'][1] - w['x'][0]) / lam:.3g} wavelengths apart)")
    if not rows:
        sys.exit(f"{TOOL}: the window t = {start / unit:.2f} to {stop / unit:.2f} sqrt(D/g) holds no whole period "
                 f"({w['period'] / unit:.3g}); the run has not reached it (give --from/--to)")
    print(" period from t   incident H / H   K_R")
    for t0, h_inc, kr in rows:
        print(f"{t0 / unit:14.2f} {h_inc / w['height']:16.3f} {kr:6.3f}")
    h = np.array([r[1] for r in rows])
    kr = np.array([r[2] for r in rows])
    print(f"mean over {len(rows)} period(s) from t = {start / unit:.2f}: incident H / H = "
          f"{h.mean() / w['height']:.3f}, K_R = {kr.mean():.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
