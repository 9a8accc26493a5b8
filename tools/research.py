#!/usr/bin/python3
"""Runs one of the research tools in floe_post/research/ by name.

  /usr/bin/python3 tools/research.py NAME [ARGS ...]    (NAME --help: that tool's options)
  /usr/bin/python3 tools/research.py                    (the list, with what each does)
"""
import importlib
import os
import sys

import floe_post.research

FOLDER = os.path.dirname(floe_post.research.__file__)


def names():
    return sorted(f[:-3] for f in os.listdir(FOLDER) if f.endswith(".py") and not f.startswith("_"))


def summary(name):
    doc = importlib.import_module(f"floe_post.research.{name}").__doc__ or ""
    return doc.strip().splitlines()[0] if doc.strip() else ""


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip() + "\n\nTools:")
        for name in names():
            print(f"  {name:26} {summary(name)}")
        return 0
    name, rest = argv[0], argv[1:]
    if name not in names():
        print(f"research.py: no tool {name!r}; expected one of {', '.join(names())}", file=sys.stderr)
        return 2
    tool = importlib.import_module(f"floe_post.research.{name}")
    sys.argv[0] = f"tools/research.py {name}"  # argparse's usage line names the tool
    return tool.main(rest)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
