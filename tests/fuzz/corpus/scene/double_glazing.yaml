# Double glazing: the side-lit room of examples/daylight (4 m wide, 6 m deep, 3 m high, a
# 2.4 m x 1.5 m window in its south wall, sill at 0.9 m; north is +y, up is +z) with its
# window glazed by two clear panes (n = 1.52) 12 mm apart, as an insulating glass unit is,
# and lit both by daylight, a clear CIE sky (type 12, polarized, its sun at Berlin on 20
# March 2026, 12:00 local time), and by two ceiling luminaires. The two panes are two
# surfaces, as a lighting program models them: a polarization-blind one gives each pane its
# response to unpolarized light and so misses that the light the outer pane passes is
# partly polarized (more p than s), which the inner pane passes differently.
# double_glazing_overcast.yaml is the same room under the CIE overcast sky alone (daylight
# factors, no polarized sky). The sun itself is left out: its light reflected back and
# forth between the panes reaches the room only along paths that find the sun's small disc
# by hitting it, which a run of this length does not resolve (a sun needs no such paths
# through one pane: examples/daylight).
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
  - type: sky
    model: cie_general
    cie_type: 12
    sun: {latitude: 52.52, longitude: 13.40, date: 2026-03-20, time: "12:00", timezone: Europe/Berlin}
    diffuse_horizontal_illuminance: 15000
  # Two ceiling luminaires (Lambertian panels of 0.6 m x 0.6 m, 3000 lm each) over the
  # room's back half, where daylight is weakest.
  - {type: rect, center: [2, 3.5, 2.99], u: [0, 0.3, 0], v: [0.3, 0, 0], flux: 3000}
  - {type: rect, center: [2, 5, 2.99], u: [0, 0.3, 0], v: [0.3, 0, 0], flux: 3000}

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
