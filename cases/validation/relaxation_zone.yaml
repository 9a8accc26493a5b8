# Regular waves from a relaxation zone in a short tank (docs/fluid-model.md, "Relaxation zone"):
# the wave of cases/validation/regular_wave.yaml (D = 0.4 m, T = 1.2 s, H = 0.04 m, L = 1.99 m)
# driven over the first wavelength, probes 0.25 and 0.5 L beyond it, a sponge over the last 1.5 L.
# FluidValidation.RelaxationZone compares it with the same wave from a piston in a 5 L tank.
run:
  t_end: 9.0
  output_interval: 0.5
fluid:
  dx: 0.025               # m, D / 16
  h_over_dx: 2.0
  delta: 0.1
  alpha: 0.01
  tank:
    length: 7.0           # m, 3.5 L
    height: 0.7
  water:
    depth: 0.4
  wavemaker:
    type: regular
    generation: relaxation_zone
    zone_length: 2.0      # m, about 1 L
    height: 0.04          # m
    period: 1.2           # s
    ramp_periods: 2.0
  sponge:
    length: 3.0           # m, 1.5 L
  probes: [2.5, 3.0]      # m, 1.25 and 1.5 L
