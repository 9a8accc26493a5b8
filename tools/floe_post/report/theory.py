"""Linear hydroelastic theory for the paper's case files, computed once per report and shared by
its tables and figures. A case file that is not there is left out."""
import os

from floe_post import focused, plate, solitary
from floe_post.report.runs import FOCUSED, SOLITARY


def regular_envelopes(cases_dir):
    """{case_a, case_b: (case, x, stress, solution, index of the peak)}: each floe's surface
    stress amplitude along it in its regular wave."""
    out = {}
    for base in ("case_a", "case_b"):
        path = os.path.join(cases_dir, base + ".yaml")
        if os.path.exists(path):
            case = plate.case_from_yaml(path)
            out[base] = (case, *plate.bending_envelope(case))
    return out


def _family_estimates(cases_dir, family, model):
    """[(name, parameter, model.estimate)] of a family's case files that exist."""
    rows = []
    for name, value in family:
        path = os.path.join(cases_dir, name + ".yaml")
        if os.path.exists(path):
            rows.append((name, value, model.estimate(model.case_from_yaml(path), samples=201, modes=20)))
    return rows


def focused_estimates(cases_dir):
    """[(name, A_f / D, focused.estimate)] of the focused groups' case files."""
    return _family_estimates(cases_dir, FOCUSED, focused)


def solitary_estimates(cases_dir):
    """[(name, H / D, solitary.estimate)] of the solitary waves' case files."""
    return _family_estimates(cases_dir, SOLITARY, solitary)
