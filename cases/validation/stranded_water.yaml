# Water stranded on a floe: a 2 x 3 particle column left on the up-wave top corner of case A's
# floe (E = 138.65 MPa, th = 0.05 D = 4 particles, dx = D/80), in still water, at the paper cases'
# n = 12 ice sub-steps per fluid step. In the reduced case A run the floe first yielded while a
# fluid particle sat on that corner (docs/notes/validation-notebook.md). With the fluid's own viscosity
# (0.02) at the fluid-ice pairs, the column's pressure oscillates and grows ~x3 per cycle until it
# reaches ~200 kPa and yields the floe (max plastic strain 10 by t = 0.7); with 0.1 it stays
# hydrostatic. tests/coordinator/test_coupled_validation.cpp runs both.
units:
  D: 0.4                    # m
run:
  name: stranded_water
  t_end: 0.7 sqrt(D/g)
  output_interval: 0.1 sqrt(D/g)
  max_substeps: 12          # as cases/paper/case_a.yaml
fluid:
  dx: 0.0125 D
  h_over_dx: 2.0
  delta: 0.01
  alpha: 0.02
  ice_interface:
    alpha: 0.1              # as cases A-I; the test also runs 0.02
  tank:
    length: 3 D
    height: 1.6 D
  water:
    length: 3 D
    depth: 1 D
    blocks: [{x0: 1 D, x1: 1.025 D, y0: 1.0125 D, y1: 1.05 D}]   # 2 x 3 particles, 1.56 dx above the floe
ice:
  model: elastoplastic
  material:
    youngs_modulus: 138.65 MPa
    poisson_ratio: 0.33
    density: 890
    flexural_strength: 29.5 kPa
    compressive_to_flexural: 3.0
    friction_angle_deg: 36
    dilatancy_ratio: 0.3333333333
  floe:
    length: 1 D             # shorter than case A's 3.75 D: the event is at the corner
    thickness: 0.05 D
    left_edge: 1 D
    bottom: 0.9555 D        # the Archimedes draft
  damping:
    rate: 2.0
    until: 1 sqrt(D/g)
