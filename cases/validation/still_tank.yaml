# Still water in a closed tank (fluid alone). Checks: hydrostatic pressure, quiescence,
# no wall crossing, exact mass, no energy growth (tests/fluid/test_validation.cpp).
run:
  t_end: 3.0              # s (settling 1.5 s, then 1.5 s of still water)
  output_interval: 0.5    # s between snapshots
fluid:
  dx: 0.01                # m, particle spacing (D / 40)
  h_over_dx: 2.0          # h = 2 dx (support 4 dx); other values: docs/fluid-model.md, lattice stability
  rho0: 1000.0            # kg/m^3
  gravity: 9.81           # m/s^2, along -y
  # u_max defaults to sqrt(2 g D) without a wavemaker; q_f = 10 u_max (Eq. 3, 15)
  delta: 0.1              # delta-SPH coefficient (Eq. 9); the paper's 0.01 is the default
  alpha: 0.02             # Monaghan artificial viscosity (Eq. 10)
  xsph_eps: 0.1           # XSPH (Eq. 12)
  cfl: 0.25               # coefficient of Eq. 15
  wall_slip: free_slip    # free_slip | no_slip (Adami et al. 2012 dummy velocity)
  settle_time: 1.5        # s of fading velocity damping from the start
  tank:
    length: 1.0           # m
    height: 0.6           # m
  water:
    x0: 0.0               # m, left end of the water block
    length: 1.0           # m
    depth: 0.4            # m, still water depth D
