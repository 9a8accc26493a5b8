# expect: ice.floe.left_edge: the floe starts at x = 0.02 m, but the paddle moves up to
run:
  name: bad
  t_end: 0.01
fluid:
  dx: 0.02
  tank:
    length: 1.0
    height: 0.4
  wavemaker: {type: solitary, height: 0.04}
  water:
    length: 1.0
    depth: 0.2
ice:
  model: elastic
  material:
    youngs_modulus: 5.0e7
    density: 890
    flexural_strength: 1.0e5
  floe:
    length: 0.3
    thickness: 0.04
    left_edge: 0.02
    bottom: 0.16
