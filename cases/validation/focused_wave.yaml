# A focused wave group from a piston (Section 5.3's generator: 29 equal-amplitude linear
# components, Ma 2007), D = 0.4 m, A_f = 0.1 D, the band 0.6-1.2 Hz, in the paper cases' short
# tank (tools/run_paper_validation.sh, focused_*: 14.75 D, the focus 5.875 D from the paddle at
# t_f = 33 sqrt(D/g) = 6.70 s after a one-period ramp, where tools/focused_tank_geometry.py puts
# the linear group within 3.2% of A_f of the paper's 60 D tank).
# Checks (FluidValidation.FocusedGroup): where, when and how high the group focuses, against
# linear theory.
run:
  t_end: 8.5              # s, 1.8 s past the focus
  output_interval: 0.5
fluid:
  dx: 0.016               # m, D / 25 (the test sets it)
  h_over_dx: 2.0
  delta: 0.01
  alpha: 0.02
  tank:
    length: 5.9           # m, 14.75 D
    height: 0.8
  water:
    length: 5.9
    depth: 0.4
  wavemaker:
    type: focused
    amplitude: 0.04       # m, A_f = 0.1 D (the paper's largest)
    x_focus: 2.35         # m, 5.875 D
    t_focus: 6.7          # s, 33 sqrt(D/g)
    components: 29
    f_min: 0.6            # Hz
    f_max: 1.2
    ramp_periods: 1
  sponge:
    length: 2.4           # m, 6 D: from 3.4 m, 1 m past the focus
  probes: [1.95, 2.15, 2.35, 2.55, 2.75]   # m: the focus and 0.5 D, 1 D either side
