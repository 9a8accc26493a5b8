"""The runs the validation report shows, by name, and the published values they are held to."""
import os

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
PAPER_CASES = os.path.join(REPO, "cases", "paper")
DAM_BREAK_DATA = os.path.join(REPO, "tests", "data", "dam_break_front.csv")

EXPERIMENT = {"case_a": 1.625, "case_b": 0.875}          # Wang et al. (2000), Table 2 (by D)
PAPER = {"case_a": 1.5675, "case_b": 0.9125, "case_a_no_treatment": 1.462}  # Table 2, Section 5.1.5
# Variants of how this code models the paper's run (the strength's reading, the floe's place in a
# shorter tank, the piston's 2-omega stroke) compare with the paper's value for that run; the
# paper gives none for its run without separation.
MODELLING_VARIANTS = ("_surface_strength", "_beat_phase", "_second_order", "_short")
ABLATIONS = ("_no_treatment", "_no_separation")
REGULAR = ("case_a", "case_b", "case_a_surface_strength", "case_b_surface_strength", "case_a_no_treatment",
           "case_a_surface_strength_no_treatment", "case_b_no_separation", "case_b_surface_strength_beat_phase",
           "case_b_surface_strength_second_order", "case_a_short", "case_b_short")
VARIANTS = ("_no_treatment: run.schedule=per_substep_force (Section 5.1.5); _no_separation: ice.separation=false "
            "(Section 5.1.6); _surface_strength: ice.material.flexural_strength_at=surface with the outer "
            "Drucker-Prager cone, the particles' strengths scaled by 1 - dx/th so that the floe fails when its "
            "surface fibre reaches sigma_f (docs/ice-model.md); _beat_phase (case B): the floe 2.75 D from the "
            "paddle in a 13.75 D tank, at the paper's steady phase of the beat between the wave's bound and free "
            "second harmonics (0.42 of the 6.56 D beat, as at the paper's 29 D); the free harmonic (c_g 0.30 "
            "sqrt(g D)) is fully there when this floe breaks and never reaches the paper's floe before its t_end, "
            "so the run measures how far the free harmonic moves the break; _second_order (case B): the same tank "
            "and floe, the piston with the 2-omega stroke that cancels the free harmonic (calibrated in "
            "cases/validation/second_order_wave.yaml), so that the floe sees the paper's Stokes wave; _short: "
            "cases/paper/case_*_short.yaml, the wave driven over a relaxation zone one wavelength long, the "
            "floe 2 D beyond it in a 20 D tank (docs/fluid-model.md, Relaxation zone).")

SOLITARY = (("solitary_h015", 0.15), ("solitary_h0225", 0.225), ("solitary_h030", 0.3))
MIN_HEIGHT_CASES = ("case_c", "case_d", "case_e", "case_f", "case_g", "case_h", "case_i")
FOCUSED = (("focused_a005", 0.05), ("focused_a0075", 0.075), ("focused_a010", 0.1))
# Section 5.1.5 and 5.1.6: runs with the treatment or the separation model and without it. The
# paper's separation pair is case B; the reduced case B does not part by Eq. 40, the solitary
# H = 0.3 D does, so it is the second pair.
FROZEN = (("case_a", "case_a_no_treatment"), ("case_a_surface_strength", "case_a_surface_strength_no_treatment"))
SEPARATION = (("case_b", "case_b_no_separation"), ("solitary_h030", "solitary_h030_no_separation"))
# Runs of cases/validation/ whose digests hold a curve (the dam break's front, the plate's tip),
# with the command that makes each.
REFERENCE_RUNS = {
    "dam_break": "floecoupler run cases/validation/dam_break.yaml --out RUNS_DIR/dam_break "
                 "--set run.output_interval=0.01",
    "oscillating_plate": "floecoupler run cases/validation/oscillating_plate.yaml --out RUNS_DIR/oscillating_plate "
                         "--set run.output_interval=0.002",
}


def all_names():
    names = REGULAR + tuple(n for n, _ in SOLITARY + FOCUSED)
    names += tuple(n for pair in SEPARATION for n in pair if n not in names)
    return names + tuple(REFERENCE_RUNS)


def without(name, variants):
    """The run name with each of the variants' suffixes taken out."""
    for variant in variants:
        name = name.replace(variant, "")
    return name


def base_case(name):
    """case_b_no_separation, case_b_surface_strength_beat_phase -> case_b."""
    return without(name, ABLATIONS + MODELLING_VARIANTS)


def paper_value(name):
    """The paper's fracture length / D for this run, or None."""
    return PAPER.get(without(name, MODELLING_VARIANTS))
