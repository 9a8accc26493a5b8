"""Where along the floe the ice bends most, snapshot by snapshot, from a run's ice snapshots.

  tools/research.py ice_stress_profile RUN_DIR [--from T] [--to T] [--bin 0.25]

Per snapshot: time, the largest |sxx| (kPa), where it is (distance from the floe's up-wave edge
in units of D, the top or bottom half of the floe), the largest accumulated plastic strain, and
the profile of max |sxx| (kPa) in bins of --bin D along the floe. Times are in sqrt(D/g); D is
read from the run's case.yaml (units: D). Run with Debian's /usr/bin/python3 (h5py, yaml).
"""
import argparse
import os
import sys

import h5py
import numpy as np
import yaml


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--from", dest="t0", type=float, default=-np.inf)
    p.add_argument("--to", dest="t1", type=float, default=np.inf)
    p.add_argument("--bin", type=float, default=0.25, help="profile bin in units of D")
    a = p.parse_args(argv)
    try:
        with open(os.path.join(a.run, "case.yaml")) as f:
            depth = float(yaml.safe_load(f)["units"]["D"])
    except (OSError, KeyError, TypeError, ValueError) as e:
        sys.exit(f"ice_stress_profile: {a.run}/case.yaml has no units: D ({e}); expected a run folder of a paper case")
    folder = os.path.join(a.run, "snapshots")
    try:
        files = sorted(f for f in os.listdir(folder) if f.startswith("ice_") and f.endswith(".h5"))
    except OSError as e:
        sys.exit(f"ice_stress_profile: {e}; expected RUN_DIR/snapshots/ice_*.h5")
    unit = (depth / 9.81) ** 0.5
    print("t/sqrt(D/g)  max|sxx| kPa  at x/D  half  max eps_p  | max |sxx| kPa per bin from the up-wave edge")
    for name in files:
        with h5py.File(os.path.join(folder, name), "r") as h:
            t = float(h.attrs.get("time", np.nan)) / unit
            if not a.t0 <= t <= a.t1:
                continue
            x, y, sxx, eps = h["x"][:], h["y"][:], h["sxx"][:], h["plastic_strain"][:]
        along = (x - x.min()) / depth
        k = int(np.abs(sxx).argmax())
        half = "top" if y[k] > np.median(y) else "bot"
        bins = np.floor(along / a.bin).astype(int)
        profile = [np.abs(sxx[bins == b]).max() / 1e3 if (bins == b).any() else 0.0 for b in range(bins.max() + 1)]
        print(f"{t:10.2f}  {abs(sxx[k]) / 1e3:11.1f}  {along[k]:6.2f}  {half:4s}  {eps.max():9.3g}  | "
              + " ".join(f"{v:4.0f}" for v in profile))
    return 0


if __name__ == "__main__":
    sys.exit(main())
