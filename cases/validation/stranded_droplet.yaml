# A droplet stranded on a floe: two fluid particles side by side, 0.3 D in from the up-wave edge of
# case A's floe (E = 138.65 MPa, th = 0.05 D = 4 particles, dx = D/80), in still water, at the
# paper cases' n = 12. This is what the solitary wave H = 0.3 D left on its floe's top after the
# overwash (docs/coupling.md, "Water stranded on the floe"). With the fluid-ice viscosity 0.1 the
# droplet's pressure oscillates and grows (8 kPa by t = 1.1, a numerical failure by 1.6), as it does
# on a rigid floe; with 0.2 it stays hydrostatic. tests/coordinator/test_coupled_validation.cpp
# runs both.
units:
  D: 0.4                    # m
run:
  name: stranded_droplet
  t_end: 1.3 sqrt(D/g)
  output_interval: 0.1 sqrt(D/g)
  max_substeps: 12          # as cases/paper/case_a.yaml
fluid:
  dx: 0.0125 D
  h_over_dx: 2.0
  delta: 0.01
  alpha: 0.02
  ice_interface:
    alpha: 0.2              # as the paper's overwash cases (solitary, focused); the test also runs 0.1
  tank:
    length: 3 D
    height: 1.6 D
  water:
    length: 3 D
    depth: 1 D
    blocks: [{x0: 1.3 D, x1: 1.325 D, y0: 1.0125 D, y1: 1.025 D}]   # 2 x 1 particles, 1.5 dx above the floe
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
    length: 1 D             # shorter than case A's 3.75 D: the event is local
    thickness: 0.05 D
    left_edge: 1 D
    bottom: 0.9555 D        # the Archimedes draft
  damping:
    rate: 2.0
    until: 1 sqrt(D/g)
