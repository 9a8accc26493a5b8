# Case B in a short tank: regular waves break a floe (Table 1; fracture length vs Wang et al. 2000)
# Zhang, Ma, Zheng & Yan (J. Comput. Phys. 2023), Section 5.1, Table 1. Values are written as the paper gives
# them: lengths in units of the water depth D ("... D"), times in units of sqrt(D/g), with D stated
# under units:. Where the paper is silent the choice is ours, marked "chosen:".
# The short tank (chosen): the wave is driven over a relaxation zone one wavelength long (L = 6.541 D),
# the floe 2 D beyond it, the sponge from 4.25 D behind the floe, as in the reduced 21 D tank
# (tools/run_paper_validation.sh); cases/paper/case_b.yaml is the paper's 60 D piston tank.
units:
  D: 0.4                    # m, water depth (Section 5.1)
run:
  name: case_b_short
  t_end: 60 sqrt(D/g)
  stop_after_fracture: 3 sqrt(D/g)  # chosen: the break is over (tools/run_paper_validation.sh)
  stop_after_crack: 6 sqrt(D/g)
  output_interval: 0.5 sqrt(D/g)
  checkpoint_every: 5000    # macro steps
  # n: Eqs. 14-15 and the frozen-force bound (run.frozen_force_crossings, docs/coupling.md)
fluid:
  dx: 0.0125 D              # the paper's converged resolution (Section 5.1.1, N = 385,200)
  h_over_dx: 2.0            # chosen (the paper does not state h/dx): the square start lattice is
                            # stable under pressure with Wendland C2 only near 1.38-1.40 and 1.97-2.01,
                            # and the piston waves validate at 2.0 (docs/fluid-model.md)
  delta: 0.01               # delta-SPH coefficient, the paper's value (Section 3)
  alpha: 0.02               # chosen: Monaghan viscosity for water waves (paper silent)
  ice_interface:
    alpha: 0.1              # chosen: the fluid-ice pairs' viscosity (Eq. 18b). Water stranded on the
                            # floe (a few particles on a corner after an overwash) is a stiff, light
                            # oscillator that grows at n = 12; 0.1 damps a 2 x 3 column, 0.02 and 0.05
                            # do not; droplets of one or two particles need 0.2, the overwash cases' value
                            # (docs/coupling.md, "Water stranded on the floe")
  tank:
    length: 20.25 D            # chosen: the short tank (the paper's is 60 D)
    height: 1.6 D
  water:
    length: 20.25 D
    depth: 1 D
  wavemaker:
    type: regular
    generation: relaxation_zone  # chosen: the wave driven over the zone (docs/fluid-model.md)
    zone_length: 6.5 D          # about one wavelength
    height: 0.1 D
    period: 7.43 sqrt(D/g)
    ramp_periods: 2         # chosen: as the reduced tank's runs
    start_time: 5 sqrt(D/g) # chosen: after the floe's settling
  sponge:                   # chosen: absorbs the far-end reflection
    length: 5 D
  probes: [6.9 D, 8.5 D]    # chosen: a quarter wavelength apart between the zone and the floe
ice:
  model: elastoplastic
  material:
    youngs_modulus: 18.5125 MPa
    poisson_ratio: 0.33
    density: 890            # kg/m^3 (Section 5.1)
    flexural_strength: 12.5 kPa
    compressive_to_flexural: 3.0   # sigma_c ~ 3 sigma_f (Appendix A.2)
    friction_angle_deg: 36  # Section 5.1
    dilatancy_ratio: 0.3333333333  # psi = phi / 3 (Section 5.1)
  floe:
    length: 2.0 D
    thickness: 0.05 D
    left_edge: 9 D        # chosen: 2 D beyond the relaxation zone
    bottom: 0.9555 D      # chosen: the Archimedes draft 0.89 th below the still water level
  separation: true          # Section 4.6
  damping:                  # chosen: settle the floe before the first wave arrives (docs/physics.md, "Starting still")
    rate: 2.0
    until: 5 sqrt(D/g)
