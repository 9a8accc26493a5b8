# Case B's regular wave (Table 1: H = 0.1 D, T = 7.43 sqrt(D/g), k D = 0.96) from a piston with
# Madsen's (1971) second-order control, in a short tank with case B's fluid settings.
# Check (tools/research.py second_harmonic_split, test fluid_validation.SecondOrderWave): the 2-omega elevation at
# the probes is the Stokes bound harmonic (2 k) with little free harmonic (k_2 D = 2.88) left,
# against the first-order piston's (--set fluid.wavemaker.second_order=false).
# The probes span 4.5 D, 0.68 of the bound and free harmonics' beat length (6.6 D), so the
# split can tell them apart; the window starts when the free harmonic's full height (group
# velocity 0.304 sqrt(gD), from the end of the ramp) has passed the last probe.
units:
  D: 0.4                    # m
run:
  name: second_order_wave
  t_end: 50 sqrt(D/g)       # the window: t = 34.6 to 49.4, two periods
  output_interval: 5 sqrt(D/g)
fluid:
  dx: 0.025 D               # half the paper's resolution (the test's cost; D / 80 is case B's)
  h_over_dx: 2.0
  delta: 0.01
  alpha: 0.02
  tank:
    length: 13 D
    height: 1.6 D
  water:
    length: 13 D
    depth: 1 D
  wavemaker:
    type: regular
    height: 0.1 D
    period: 7.43 sqrt(D/g)
    ramp_periods: 2
    second_order: true
  sponge:
    length: 5 D             # from 8 D, 2 D behind the last probe
  probes: [1.5 D, 2.25 D, 3 D, 3.75 D, 4.5 D, 5.25 D, 6 D]
