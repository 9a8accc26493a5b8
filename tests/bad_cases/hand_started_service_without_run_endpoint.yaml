# expect: run.services.ice.endpoint: the ice service is started by hand, but run.endpoint is not set
run:
  name: bad
  t_end: 0.01
  services:
    ice: {endpoint: "tcp://127.0.0.1:5599"}
fluid:
  dx: 0.02
  tank:
    length: 1.0
    height: 0.4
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
    left_edge: 0.35
    bottom: 0.16
