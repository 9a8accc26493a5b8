#!/usr/bin/python3
"""tools/ as a package: tools/research.py runs each research tool by name and refuses an unknown
one; no program under tools/ or tests/tools/ edits sys.path; the linear dispersion relation is
solved for k in floe_post/waves.py alone. Run with PYTHONPATH=tools (tests/tools/CMakeLists.txt)."""
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.normpath(os.path.join(HERE, "..", "..", "tools"))
RESEARCH = os.path.join(TOOLS, "research.py")


def python_files(*folders):
    for folder in folders:
        for root, _, files in os.walk(folder):
            for name in files:
                if name.endswith(".py"):
                    yield os.path.join(root, name)


class ResearchTools(unittest.TestCase):
    def test_every_tool_is_listed_and_runs_by_name(self):
        listing = subprocess.run([sys.executable, RESEARCH], capture_output=True, text=True, check=True).stdout
        names = sorted(f[:-3] for f in os.listdir(os.path.join(TOOLS, "floe_post", "research"))
                       if f.endswith(".py") and not f.startswith("_"))
        self.assertGreaterEqual(len(names), 10, names)
        for name in names:
            self.assertRegex(listing, rf"\n  {name} +\S", name)
            r = subprocess.run([sys.executable, RESEARCH, name, "--help"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, (name, r.stderr))
            self.assertIn(f"research.py {name}", r.stdout)

    def test_an_unknown_tool_is_refused_by_name(self):
        r = subprocess.run([sys.executable, RESEARCH, "no_such_tool"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no tool 'no_such_tool'; expected one of", r.stderr)

    def test_no_program_edits_sys_path(self):
        for path in python_files(TOOLS, HERE):
            with open(path) as f:
                self.assertIsNone(re.search(r"sys\.path\.(insert|append)\(", f.read()), path)

    def test_one_dispersion_relation(self):
        # omega^2 = g k tanh(k D) is solved for k in floe_post/waves.py; the others call it.
        solver = re.compile(r"^\s*def (wave_?number|group_velocity)\b", re.M)
        for path in python_files(TOOLS, HERE):
            with open(path) as f:
                found = solver.findall(f.read())
            self.assertEqual(found, ["wavenumber", "group_velocity"] if path.endswith("floe_post/waves.py") else [],
                             path)


if __name__ == "__main__":
    unittest.main()
