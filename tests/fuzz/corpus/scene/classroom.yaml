# A classroom of 8 m x 6 m x 3 m lit by four downlights (one IES file, on a 4 m x 3 m
# pattern at 2.95 m), with a glossy floor (coated_diffuse: a clear coat of n = 1.5 over a
# Lambertian 0.3, GGX roughness 0.05), white walls and ceiling, and a window of glass
# (a thin pane, n = 1.52) 4 m x 1.5 m in the south wall, outside which there is nothing
# (light that crosses it leaves the scene). Evaluated on the EN 12464-1 work plane at
# 0.75 m (a 0.5 m border left out), a desk point, a point on the board wall, and the
# glare (UGR) a pupil at the back sees looking at the board.
materials:
  floor:   {type: coated_diffuse, ior: 1.5, roughness: 0.05, diffuse_reflectance: 0.3}
  white:   {type: lambert, reflectance: 0.8}
  ceiling: {type: lambert, reflectance: 0.85}
  glass:   {type: thin_dielectric, ior: 1.52, absorptance: 0.02}

surfaces:
  # Floor and ceiling, the north (board), east and west walls: whole rectangles, normals
  # (u x v) into the room.
  - {type: rect, center: [4, 3, 0], u: [4, 0, 0], v: [0, 3, 0], material: floor}
  - {type: rect, center: [4, 3, 3], u: [0, 3, 0], v: [4, 0, 0], material: ceiling}
  - {type: rect, center: [4, 6, 1.5], u: [4, 0, 0], v: [0, 0, 1.5], material: white}
  - {type: rect, center: [0, 3, 1.5], u: [0, 3, 0], v: [0, 0, 1.5], material: white}
  - {type: rect, center: [8, 3, 1.5], u: [0, 0, 1.5], v: [0, 3, 0], material: white}
  # The south wall (y = 0) around the window (x 2 .. 6, z 0.9 .. 2.4), and the pane.
  - {type: rect, center: [1, 0, 1.5], u: [0, 0, 1.5], v: [1, 0, 0], material: white}
  - {type: rect, center: [7, 0, 1.5], u: [0, 0, 1.5], v: [1, 0, 0], material: white}
  - {type: rect, center: [4, 0, 0.45], u: [0, 0, 0.45], v: [2, 0, 0], material: white}
  - {type: rect, center: [4, 0, 2.7], u: [0, 0, 0.3], v: [2, 0, 0], material: white}
  - {type: rect, center: [4, 0, 1.65], u: [0, 0, 0.75], v: [2, 0, 0], material: glass}

lights:
  - {type: luminaire, file: light.ies, position: [2, 1.5, 2.95]}
  - {type: luminaire, file: light.ies, position: [6, 1.5, 2.95]}
  - {type: luminaire, file: light.ies, position: [2, 4.5, 2.95]}
  - {type: luminaire, file: light.ies, position: [6, 4.5, 2.95]}

detectors:
  - {type: grid, name: workplane, corner: [0.5, 0.5, 0.75], u: [7, 0, 0], v: [0, 5, 0], nx: 28, ny: 20}
  - {name: desk, position: [4, 3, 0.75], normal: [0, 0, 1]}
  - {name: board, position: [4, 5.99, 1.5], normal: [0, -1, 0]}
  # A seated pupil at the back (eye at 1.2 m) looking at the board: discomfort glare (UGR).
  - {type: glare, name: pupil, position: [4, 0.8, 1.2], direction: [0, 1, 0]}

simulation:
  histories: 100000
  seed: 1
  polarization: both
  estimator: complete
  maintenance_factor: 0.8
