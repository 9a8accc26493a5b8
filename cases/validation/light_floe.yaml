# A light floe, density ratio 0.1 (the paper's Section 5.1.4), floating in still water.
# With the dummy pressure of Eq. 32 it must stay stable; the paper reports that Adami's Eq. 37
# collapses on the same configuration (run it with
#   --set fluid.ice_interface.pressure_model=adami_eq37).
# Stability over t = 5 sqrt(D/g) (0.71 s for D = 0.2 m) and longer: no numerical failure, the
# floe stays at its draft within a particle spacing, and no water gets inside it.
run:
  name: light_floe
  t_end: 1.5                # s (10.5 sqrt(D/g))
  output_interval: 0.1
  depth: 0.2                # m, D
fluid:
  dx: 0.004                 # m: th = 10 dx, so the draft 0.1 th is one particle spacing.
                            # At th = 4 dx (case A's floe at the paper's D/80, draft 0.4 dx) the
                            # floe rests on the free-surface row of particles, whose pressure
                            # noise exceeds the 39 Pa that carries it: it is ejected within 0.05 s
                            # with either pressure model (docs/coupling.md, "Resolving the draft").
  h_over_dx: 1.3
  delta: 0.1
  alpha: 0.02
  tank:
    length: 1.0
    height: 0.4
  water:
    length: 1.0
    depth: 0.2
  ice_interface:
    pressure_model: zhang_eq32   # Eq. 32 | adami_eq37 (Eq. 37)
ice:
  model: elastic
  material:
    youngs_modulus: 5.0e6   # Pa; dt_I (Eq. 14) grows as the density falls, so keep E modest
    poisson_ratio: 0.33
    density: 100            # kg/m^3: rho_I / rho_f = 0.1
    flexural_strength: 1.0e5
  floe:
    length: 0.3
    thickness: 0.04         # m, th
    left_edge: 0.35
    bottom: 0.196           # m: D - 0.1 th, the Archimedes draft
  separation: false
  damping:
    rate: 5.0
    until: 0.5
