# expect: fluid.wavemaker.zone_length: 0.6 m reaches within 2h of the floe (left edge 0.5 m)
run:
  name: bad
  t_end: 0.01
fluid:
  dx: 0.02
  tank:
    length: 2.0
    height: 0.4
  wavemaker: {type: regular, height: 0.02, period: 1.0, generation: relaxation_zone, zone_length: 0.6}
  water:
    length: 2.0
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
    left_edge: 0.5
    bottom: 0.16
