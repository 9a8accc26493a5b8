"""The archive of digests (docs/validation-runs, one NAME.json per run) and the choice, per run,
of the most advanced digest among the archive and the run folders at hand."""
import json
import os
import sys

from floe_post.report.digest import digest
from floe_post.report.runs import all_names

# Digests written before they named runs only kept the run folder's path on the machine.
MACHINE_KEYS = ("folder",)


def advancement(d):
    """Orders two digests of one run: a finished run (completed, or stopped by
    run.stop_after_fracture) beats one in progress, interrupted or failed, then the later time."""
    if d is None:
        return (-1, 0.0)
    s = d.get("summary")
    if s:
        return (1 if s.get("status") in ("completed", "stopped") else 0, s.get("t_end_nd") or 0.0)
    return (0, (d.get("progress") or {}).get("t") or 0.0)


def same_tank(a, b):
    """Whether two digests of a run come from the same resolution, tank and floe: a runner's
    profile that moved a run's floe (a shorter tank for the focused groups) makes another run of
    the same name. A value a digest lacks counts as the same."""
    return all(a.get(k) is None or b.get(k) is None or abs(a[k] - b[k]) < 1e-9
               for k in ("dx_over_D", "tank_over_D", "focus_along_over_D"))


def concluded(d):
    """Whether a digest has the run's answer: the run finished, or it measured a fracture length
    or a crack through the thickness before it was interrupted."""
    s = d.get("summary") or {}
    return advancement(d)[0] == 1 or s.get("fracture_length_over_D") is not None or d.get("crack") is not None


def supersedes(fresh, chosen):
    """Whether a fresh digest replaces the one chosen so far. Within one tank, the more advanced
    (a fresh one wins a tie). From two tanks (or resolutions), the concluded one (finished, or
    broken before an interruption) if only one is; else the newer run (by its .started; one without
    counts as older), so that a concluded run of the old tank stands until the new tank's run has
    its answer too, in whatever order the folders come."""
    if chosen is None:
        return True
    if same_tank(fresh, chosen):
        return advancement(fresh) >= advancement(chosen)
    done_fresh, done_chosen = concluded(fresh), concluded(chosen)
    if done_fresh != done_chosen:
        return done_fresh
    return (fresh.get("started") or "") >= (chosen.get("started") or "")


def load_archived(archive, name):
    path = os.path.join(archive, name + ".json")
    try:
        with open(path) as f:
            d = json.load(f)
    except OSError:
        return None
    except ValueError as e:
        sys.exit(f"validation_report: {path}: not a digest ({e})")
    return {k: v for k, v in d.items() if k not in MACHINE_KEYS}


def write_archived(archive, d):
    os.makedirs(archive, exist_ok=True)
    with open(os.path.join(archive, d["name"] + ".json"), "w") as f:
        json.dump(d, f, indent=1, sort_keys=True)
        f.write("\n")


def best_digests(runs_dirs, archive):
    """name -> the most advanced digest among the run folders and the archive (a fresh one wins a
    tie); with an archive, the fresh winners are written into it."""
    best = {}
    for name in all_names():
        chosen = load_archived(archive, name) if archive else None
        fresh = False
        for runs in runs_dirs:
            d = digest(runs, name)
            if d is not None and supersedes(d, chosen):
                chosen, fresh = d, True
        if archive and fresh:
            write_archived(archive, chosen)
        best[name] = chosen
    return best
