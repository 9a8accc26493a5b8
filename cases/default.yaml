# The demo: a solitary wave breaks a thin, weak floe in a short tank (coupled fluid + ice).
# Small enough to finish in about a minute on 2 cores. The tank is short (3 m) and closed. The
# wave's crest yields the floe in bending about 0.44 m from its up-wave edge at t ~ 1.7 s (plastic
# strain past the paper's 0.1); the crack opens into two pieces at t ~ 2.6 s, while the wave
# reflected from the far wall (3 m) comes back. As in the paper's convergence runs (Section
# 5.1.1) the run stops shortly after the floe has broken (run.stop_after_fracture).
run:
  name: default
  t_end: 3.0                # s, at most
  stop_after_fracture: 0.05 # s after the first fracture event
  output_interval: 0.1      # s between particle snapshots
  checkpoint_every: 2000    # macro steps
  depth: 0.2                # m, D (nondimensional outputs)
fluid:
  dx: 0.01                  # m, D / 20
  h_over_dx: 2.0             # the square start lattice is stable under pressure near 2.0 (docs/fluid-model.md)
  delta: 0.1                # delta-SPH (Eq. 9)
  alpha: 0.02               # artificial viscosity (Eq. 10)
  ice_interface:
    alpha: 0.2              # the fluid-ice pairs' viscosity, as in the paper's solitary cases: with
                            # 0.02 the water the wave leaves on the floe's corner oscillates, grows and
                            # crushes single particles off it; droplets need 0.2 (docs/coupling.md).
                            # The demo breaks the same at 0.1 and 0.2 (2 pieces, 0.44 m).
  tank:
    length: 3.0             # m
    height: 0.5
  water:
    length: 3.0
    depth: 0.2              # m
  wavemaker:
    type: solitary          # Goring piston
    height: 0.06            # m, H = 0.3 D
    start_time: 0.3         # s: the floe settles first
  probes: [0.8, 2.6]        # m from the paddle: the wave before the floe and behind it
ice:
  model: elastoplastic
  material:
    youngs_modulus: 2.0e7   # Pa
    poisson_ratio: 0.33
    density: 890            # kg/m^3
    flexural_strength: 4.0e3  # Pa: weak model ice, so the demo wave breaks it
  floe:
    length: 1.0             # m
    thickness: 0.03         # m (3 particles)
    left_edge: 1.2          # m
    bottom: 0.1733          # m: D - 0.89 th, the Archimedes draft
  damping:
    rate: 5.0               # 1/s, settling damping while the wave is still far
    until: 0.3
