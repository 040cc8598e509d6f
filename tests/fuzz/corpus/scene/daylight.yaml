# A side-lit room under daylight: 4 m wide (x, west to east), 6 m deep (y, south to
# north), 3 m high, with a window of clear glass (a thin pane, n = 1.52) 2.4 m x 1.5 m in
# its south wall (y = 0), sill at 0.9 m. North is +y, up is +z. Walls and ceiling are
# matt white, the floor a polished stone (10 % of its reflection a Fresnel mirror, n = 1.5).
# The light is a clear CIE sky (type 12) with the sun at Berlin on 20 March 2026, 12:00
# local time: daylight_overcast.yaml is the same room under the CIE overcast sky, for the
# daylight factor. Outside there is nothing: no ground, no neighbours (a black ground).
materials:
  wall: {type: lambert, reflectance: 0.7}
  ceiling: {type: lambert, reflectance: 0.8}
  floor: {type: mix, specular_fraction: 0.1, ior: 1.5, diffuse_reflectance: 0.3}
  pane: {type: thin_dielectric, ior: 1.52}

surfaces:
  # Every surface faces into the room (its normal is u x v); from outside, its back absorbs.
  - {type: rect, center: [2, 3, 0], u: [2, 0, 0], v: [0, 3, 0], material: floor}
  - {type: rect, center: [2, 3, 3], u: [0, 3, 0], v: [2, 0, 0], material: ceiling}
  - {type: rect, center: [0, 3, 1.5], u: [0, 3, 0], v: [0, 0, 1.5], material: wall}    # west
  - {type: rect, center: [4, 3, 1.5], u: [0, 0, 1.5], v: [0, 3, 0], material: wall}    # east
  - {type: rect, center: [2, 6, 1.5], u: [2, 0, 0], v: [0, 0, 1.5], material: wall}    # north
  # The south wall around the window (x 0.8-3.2, z 0.9-2.4), and the pane in it.
  - {type: rect, center: [2, 0, 0.45], u: [0, 0, 0.45], v: [2, 0, 0], material: wall}
  - {type: rect, center: [2, 0, 2.7], u: [0, 0, 0.3], v: [2, 0, 0], material: wall}
  - {type: rect, center: [0.4, 0, 1.65], u: [0, 0, 0.75], v: [0.4, 0, 0], material: wall}
  - {type: rect, center: [3.6, 0, 1.65], u: [0, 0, 0.75], v: [0.4, 0, 0], material: wall}
  - {type: rect, center: [2, 0, 1.65], u: [0, 0, 0.75], v: [1.2, 0, 0], material: pane}

lights:
  - type: sky
    model: cie_general
    cie_type: 12
    sun: {latitude: 52.52, longitude: 13.40, date: 2026-03-20, time: "12:00", timezone: Europe/Berlin}
    diffuse_horizontal_illuminance: 15000
  - type: sun
    position: {latitude: 52.52, longitude: 13.40, date: 2026-03-20, time: "12:00", timezone: Europe/Berlin}
    direct_normal_illuminance: 70000

detectors:
  - {name: near, position: [2, 1, 0.85], normal: [0, 0, 1]}
  - {name: centre, position: [2, 3, 0.85], normal: [0, 0, 1]}
  - {name: back, position: [2, 5, 0.85], normal: [0, 0, 1]}
  # The work plane (EN 17037): 0.85 m high, 0.5 m from the walls, points 0.5 m apart.
  - {type: grid, name: workplane, corner: [0.5, 0.5, 0.85], u: [3, 0, 0], v: [0, 5, 0], nx: 7, ny: 11}

simulation:
  histories: 20000
  seed: 1
  polarization: both
  estimator: backward
