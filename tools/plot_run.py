#!/usr/bin/python3
"""Plots of a floecoupler output folder, written into DIR/plots/ (floe_post.run_plots).

  /usr/bin/python3 tools/plot_run.py OUT_DIR [--snapshots K]

The coordinator runs it at the end of every run and after a failure.
"""
import sys

from floe_post.run_plots import main

if __name__ == "__main__":
    sys.exit(main())
