#!/usr/bin/python3
"""Writes docs/validation.md and its figures from the paper's runs and the archive of their
digests (floe_post.report; --help for the options).

  /usr/bin/python3 tools/validation_report.py [RUNS_DIR ...] --archive docs/validation-runs
"""
import sys

from floe_post.report.main import main

if __name__ == "__main__":
    sys.exit(main())
