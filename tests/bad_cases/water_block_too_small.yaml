# expect: fluid.water.blocks[0]: holds no lattice site
run:
  name: bad
  t_end: 0.01
fluid:
  dx: 0.02
  tank:
    length: 1.0
    height: 0.4
  water:
    length: 1.0
    depth: 0.2
    blocks: [{x0: 0.101, x1: 0.109, y0: 0.301, y1: 0.309}]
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
    bottom: 0.1644
