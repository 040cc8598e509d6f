# Double glazing under the CIE overcast sky alone: the room of double_glazing.yaml (two
# clear panes 12 mm apart in its south window) without the sun and the luminaires, for the
# daylight factors. The sky is unpolarized: what polarization changes here is the panes' own
# doing, the light the outer pane passes being partly polarized. The single-pane room
# (examples/daylight/daylight_overcast.yaml) shows no effect at all under this sky.
materials:
  wall: {type: lambert, reflectance: 0.7}
  ceiling: {type: lambert, reflectance: 0.8}
  # A matte floor: a glossy one would mirror the sun onto the ceiling, a caustic that paths
  # find only by hitting the sun, which a run of this length does not resolve.
  floor: {type: lambert, reflectance: 0.3}
  pane: {type: thin_dielectric, ior: 1.52}

surfaces:
  # Every surface faces into the room (its normal is u x v); from outside, its back absorbs.
  - {type: rect, center: [2, 3, 0], u: [2, 0, 0], v: [0, 3, 0], material: floor}
  - {type: rect, center: [2, 3, 3], u: [0, 3, 0], v: [2, 0, 0], material: ceiling}
  - {type: rect, center: [0, 3, 1.5], u: [0, 3, 0], v: [0, 0, 1.5], material: wall}    # west
  - {type: rect, center: [4, 3, 1.5], u: [0, 0, 1.5], v: [0, 3, 0], material: wall}    # east
  - {type: rect, center: [2, 6, 1.5], u: [2, 0, 0], v: [0, 0, 1.5], material: wall}    # north
  # The south wall around the window (x 0.8-3.2, z 0.9-2.4), the inner pane in it and the
  # outer pane 12 mm outside.
  - {type: rect, center: [2, 0, 0.45], u: [0, 0, 0.45], v: [2, 0, 0], material: wall}
  - {type: rect, center: [2, 0, 2.7], u: [0, 0, 0.3], v: [2, 0, 0], material: wall}
  - {type: rect, center: [0.4, 0, 1.65], u: [0, 0, 0.75], v: [0.4, 0, 0], material: wall}
  - {type: rect, center: [3.6, 0, 1.65], u: [0, 0, 0.75], v: [0.4, 0, 0], material: wall}
  - {type: rect, center: [2, 0, 1.65], u: [0, 0, 0.75], v: [1.2, 0, 0], material: pane}
  - {type: rect, center: [2, -0.012, 1.65], u: [0, 0, 0.75], v: [1.2, 0, 0], material: pane}

lights:
  - {type: sky, model: cie_overcast, diffuse_horizontal_illuminance: 10000}

detectors:
  - {name: near, position: [2, 1, 0.85], normal: [0, 0, 1]}
  - {name: centre, position: [2, 3, 0.85], normal: [0, 0, 1]}
  - {name: back, position: [2, 5, 0.85], normal: [0, 0, 1]}
  # The work plane: 0.85 m high, 0.5 m from the walls, points 0.5 m apart.
  - {type: grid, name: workplane, corner: [0.5, 0.5, 0.85], u: [3, 0, 0], v: [0, 5, 0], nx: 7, ny: 11}

simulation:
  histories: 200000
  seed: 1
  polarization: both
  estimator: backward
