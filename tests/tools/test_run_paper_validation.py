#!/usr/bin/python3
"""tools/run_paper_validation.sh: what each run of the reduced profile is started or resumed
with, run against a stand-in binary that records its arguments. A focused group runs to its
end (Fig. 22 counts the pieces after the group passed); regular and solitary waves stop after
their first fracture and crack; variants add their settings; a finished run is skipped; bad
profiles and variants are refused by name."""
import os
import stat
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNER = os.path.join(HERE, "..", "..", "tools", "run_paper_validation.sh")

FAKE = """#!/bin/bash
printf '%s\\n' "$@" > "$FAKE_ARGS/$(date +%s%N).args"
exit "${FAKE_RC:-0}"
"""


class RunPaperValidation(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.runs = os.path.join(self.tmp.name, "runs")
        self.args = os.path.join(self.tmp.name, "args")
        os.makedirs(self.args)
        self.fake = os.path.join(self.tmp.name, "floecoupler")
        with open(self.fake, "w") as f:
            f.write(FAKE)
        os.chmod(self.fake, stat.S_IRWXU)

    def tearDown(self):
        self.tmp.cleanup()

    def run_runner(self, *names, profile="reduced", rc=0):
        env = dict(os.environ, FLOECOUPLER=self.fake, FAKE_ARGS=self.args, FLOE_REPORT="off",
                   FLOE_RUN_ARGS="--in-process", FAKE_RC=str(rc))
        return subprocess.run(["bash", RUNNER, self.runs, profile, *names], env=env,
                              capture_output=True, text=True, timeout=60)

    def calls(self):
        out = []
        for name in sorted(os.listdir(self.args)):
            with open(os.path.join(self.args, name)) as f:
                out.append(f.read().splitlines())
        return out

    @staticmethod
    def sets(call):
        return [call[i + 1] for i, a in enumerate(call) if a == "--set"]

    def test_a_focused_group_runs_to_its_end(self):
        r = self.run_runner("focused_a010")
        self.assertEqual(r.returncode, 0, r.stderr)
        (call,) = self.calls()
        self.assertEqual(call[0], "run")
        self.assertEqual(os.path.realpath(call[1]),
                         os.path.realpath(os.path.join(HERE, "..", "..", "cases", "paper", "focused_a010.yaml")))
        sets = self.sets(call)
        # No early stop, and the run ends 6 sqrt(D/g) after the focus at start_time 5 + t_focus 33,
        # at the floe's middle; the focused tank's settings come after the profile's common ones.
        self.assertEqual([s for s in sets if s.startswith("run.stop_after")],
                         ["run.stop_after_fracture=0", "run.stop_after_crack=0"])
        for s in ("fluid.wavemaker.x_focus=5.875 D", "fluid.wavemaker.t_focus=33 sqrt(D/g)",
                  "fluid.wavemaker.ramp_periods=1", "run.t_end=44 sqrt(D/g)"):
            self.assertIn(s, sets)
        for key, last in (("ice.floe.left_edge=", "4 D"), ("fluid.tank.length=", "14.75 D"),
                          ("fluid.water.length=", "14.75 D")):
            self.assertEqual([v for v in sets if v.startswith(key)][-1], key + last)
        self.assertIn("--in-process", call)
        with open(os.path.join(self.runs, "focused_a010.legs")) as f:
            self.assertRegex(f.read(), r"^\d+\n$")
        with open(os.path.join(self.runs, "focused_a010.profile")) as f:
            self.assertEqual(f.read(), "reduced\n")
        with open(os.path.join(self.runs, "focused_a010.started")) as f:  # for the report: which run is newer
            self.assertRegex(f.read(), r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ\n$")

    def test_a_short_tank_case_keeps_its_own_tank(self):
        r = self.run_runner("case_b_short")
        self.assertEqual(r.returncode, 0, r.stderr)
        (call,) = self.calls()
        self.assertEqual(os.path.realpath(call[1]),
                         os.path.realpath(os.path.join(HERE, "..", "..", "cases", "paper", "case_b_short.yaml")))
        sets = self.sets(call)
        # The reduced profile's tank, floe, probes and ramp would undo the file's relaxation-zone
        # tank; only when the run ends is set.
        for key in ("fluid.tank.length=", "fluid.water.length=", "ice.floe.left_edge=", "fluid.probes=",
                    "fluid.sponge.length=", "fluid.wavemaker.ramp_periods="):
            self.assertEqual([v for v in sets if v.startswith(key)], [], key)
        for s in ("run.t_end=60 sqrt(D/g)", "run.stop_after_fracture=3 sqrt(D/g)", "run.stop_after_crack=6 sqrt(D/g)"):
            self.assertIn(s, sets)

    def test_regular_and_solitary_waves_stop_after_their_fracture_and_crack(self):
        r = self.run_runner("solitary_h015", "case_b_surface_strength_beat_phase")
        self.assertEqual(r.returncode, 0, r.stderr)
        solitary, beat = (self.sets(c) for c in self.calls())
        for sets in (solitary, beat):
            self.assertIn("run.stop_after_fracture=3 sqrt(D/g)", sets)
            self.assertIn("run.stop_after_crack=6 sqrt(D/g)", sets)
        self.assertIn("run.t_end=32 sqrt(D/g)", solitary)
        self.assertIn("fluid.tank.length=16 D", solitary)
        # The beat-phase floe's edge comes after the profile's 8 D, so it is the one that holds.
        edges = [s for s in beat if s.startswith("ice.floe.left_edge=")]
        self.assertEqual(edges, ["ice.floe.left_edge=8 D", "ice.floe.left_edge=2.75 D"])
        probes = [s for s in beat if s.startswith("fluid.probes=")]
        self.assertEqual(probes, ["fluid.probes=[4 D, 7.5 D]", "fluid.probes=[1.25 D, 2.25 D]"])
        for key in ("fluid.tank.length=", "fluid.water.length="):
            self.assertEqual([v for v in beat if v.startswith(key)][-1], key + "13.75 D")
        self.assertIn("ice.material.flexural_strength_at=surface", beat)

    def test_the_second_order_variant_runs_in_the_beat_phase_tank_with_the_calibrated_stroke(self):
        r = self.run_runner("case_b_surface_strength_beat_phase", "case_b_surface_strength_second_order")
        self.assertEqual(r.returncode, 0, r.stderr)
        beat, second = (self.sets(c) for c in self.calls())
        self.assertTrue(os.path.realpath(self.calls()[1][1]).endswith("cases/paper/case_b.yaml"))
        self.assertIn("fluid.wavemaker.second_order=true", second)
        stroke = [s for s in second if s.startswith("fluid.wavemaker.second_order_stroke=")]
        phase = [s for s in second if s.startswith("fluid.wavemaker.second_order_phase_deg=")]
        self.assertEqual(len(stroke), 1)
        self.assertRegex(stroke[0], r"=[0-9.e-]+ D$")  # one argument, its unit with it
        self.assertRegex(phase[0], r"=-?[0-9.]+$")
        # Only the free harmonic differs from the beat-phase run: the same tank, floe and probes.
        self.assertEqual([s for s in beat if "second_order" not in s], [s for s in second if "second_order" not in s])
        self.assertFalse(any("second_order" in s for s in beat))
        for bad, message in (("case_a_second_order", "calibrated for case_b's wave only"),
                             ("case_b_beat_phase_second_order", "expected one of them")):
            r = self.run_runner(bad)
            self.assertEqual(r.returncode, 2)
            self.assertIn(message, r.stderr)

    def started(self, name, profile="reduced", left_edge=None):
        """A folder the runner started with PROFILE, with a kept checkpoint and its case file's
        floe (by default where the reduced profile puts it)."""
        os.makedirs(os.path.join(self.runs, name, "checkpoint", "step_00000100"))
        with open(os.path.join(self.runs, name + ".profile"), "w") as f:
            f.write(profile + "\n")
        if left_edge is None:
            left_edge = "4 D" if name.startswith("focused_") else "8 D"
        with open(os.path.join(self.runs, name, "case.yaml"), "w") as f:
            f.write(f"ice:\n  floe:\n    length: 2.0 D\n    left_edge: {left_edge}       # chosen\n")

    def test_a_folder_whose_floe_the_profile_has_moved_is_refused_before_anything_runs(self):
        self.started("focused_a0075", left_edge="8 D")  # the earlier 21 D tank
        r = self.run_runner("case_a", "focused_a0075")
        self.assertEqual(r.returncode, 2)
        self.assertIn("focused_a0075 has its floe at 8 D; the reduced profile puts it at 4 D now", r.stderr)
        self.assertIn("delete the folder to run it again", r.stderr)
        self.assertEqual(self.calls(), [])
        # Finished in the old tank is refused too: skipping it would keep the old tank's run.
        self.started("focused_a010", left_edge="8 D")
        with open(os.path.join(self.runs, "focused_a010", "summary.json"), "w") as out:
            out.write('{"status": "completed", "t_end_nd": 56.0}\n')
        r = self.run_runner("focused_a010")
        self.assertEqual(r.returncode, 2)
        self.assertIn("focused_a010 has its floe at 8 D", r.stderr)
        # A folder without its case.yaml is named, not resumed blind.
        self.started("solitary_h015")
        os.remove(os.path.join(self.runs, "solitary_h015", "case.yaml"))
        r = self.run_runner("solitary_h015")
        self.assertEqual(r.returncode, 2)
        self.assertIn("solitary_h015 has no case.yaml", r.stderr)
        self.assertEqual(self.calls(), [])

    def test_a_kept_checkpoint_is_resumed_and_a_finished_run_skipped(self):
        self.started("case_a_no_treatment")
        os.makedirs(os.path.join(self.runs, "solitary_h030"))
        with open(os.path.join(self.runs, "solitary_h030", "summary.json"), "w") as f:
            f.write('{"status": "completed"}\n')
        r = self.run_runner("case_a_no_treatment", "solitary_h030")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("solitary_h030 done, skipped", r.stdout)
        (call,) = self.calls()
        self.assertEqual(call[:3], ["run", "--resume", os.path.join(self.runs, "case_a_no_treatment")])
        sets = self.sets(call)
        self.assertIn("run.schedule=per_substep_force", sets)
        for s in ("run.stop_after_crack=6 sqrt(D/g)", "run.stop_after_fracture=3 sqrt(D/g)", "run.t_end=60 sqrt(D/g)"):
            self.assertIn(s, sets)
        # FLOE_RUN_ARGS come last on a resume too, so that they win.
        self.assertEqual(call[-1], "--in-process")

    def test_a_folder_is_resumed_only_with_the_profile_it_was_started_with(self):
        self.started("solitary_h030", profile="paper")
        r = self.run_runner("solitary_h030")  # the default profile is reduced
        self.assertEqual(r.returncode, 2)
        self.assertIn("was started with the paper profile; run it with paper", r.stderr)
        self.assertEqual(self.calls(), [])
        # The paper profile resumes it with the variant's settings only, none of the reduced ends.
        self.started("case_a_no_treatment", profile="paper")
        r = self.run_runner("case_a_no_treatment", profile="paper")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.sets(self.calls()[-1]), ["run.schedule=per_substep_force"])
        # A folder from before the profile file: resumed with its own settings, and said so.
        os.makedirs(os.path.join(self.runs, "solitary_h0225", "checkpoint", "step_00000100"))
        r = self.run_runner("solitary_h0225")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no " + os.path.join(self.runs, "solitary_h0225.profile"), r.stdout)
        self.assertEqual(self.sets(self.calls()[-1]), [])

    def test_a_focused_run_an_older_runner_stopped_after_its_fracture_is_resumed_to_its_end(self):
        f = os.path.join(self.runs, "focused_a005")
        self.started("focused_a005")
        with open(os.path.join(f, "summary.json"), "w") as out:
            out.write('{"status": "completed", "ended": "run.stop_after_fracture after the first fracture"}\n')
        r = self.run_runner("focused_a005")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("focused_a005 ended early", r.stdout)
        (call,) = self.calls()
        self.assertEqual(call[:3], ["run", "--resume", f])
        for s in ("run.stop_after_fracture=0", "run.stop_after_crack=0", "run.t_end=44 sqrt(D/g)"):
            self.assertIn(s, self.sets(call))
        # One that ended short of t_end = 44 is reopened too; one that reached it is done.
        for name, t_end, reopened in (("focused_a0075", 40.0, True), ("focused_a010", 44.0001, False)):
            self.started(name)
            with open(os.path.join(self.runs, name, "summary.json"), "w") as out:
                out.write('{"status": "completed", "t_end_nd": %s}\n' % t_end)
            r = self.run_runner(name)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn(f"{name} ended early" if reopened else f"{name} done, skipped", r.stdout)

    def test_an_interrupted_run_is_told_from_a_failed_one(self):
        r = self.run_runner("solitary_h015", rc=143)  # SIGTERM: the binary checkpointed
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("solitary_h015 interrupted after", r.stderr)
        self.assertIn("checkpoint kept; run the same command to resume it", r.stderr)
        self.assertNotIn("failed", r.stderr)
        with open(os.path.join(self.runs, "solitary_h015.legs")) as f:
            self.assertRegex(f.read(), r"^\d+\n$")
        r = self.run_runner("solitary_h0225", rc=4)  # a numerical failure
        self.assertIn("solitary_h0225 failed after", r.stderr)
        self.assertIn(os.path.join(self.runs, "solitary_h0225.log"), r.stderr)

    def test_bad_profile_and_variant_are_named(self):
        r = self.run_runner("case_a", profile="tiny")
        self.assertEqual(r.returncode, 2)
        self.assertIn("profile 'tiny': expected paper or reduced", r.stderr)
        r = self.run_runner("case_a_beat_phase")
        self.assertEqual(r.returncode, 2)
        self.assertIn("case_a_beat_phase: _beat_phase is worked out for case_b only", r.stderr)
        r = self.run_runner("case_b", "case_z")  # nothing runs, not even the good name before it
        self.assertEqual(r.returncode, 2)
        self.assertIn("case_z: no case file", r.stderr)
        self.assertFalse(os.path.exists(self.runs), "a refused list leaves no runs folder behind")
        self.assertEqual(self.calls(), [])


if __name__ == "__main__":
    unittest.main()
