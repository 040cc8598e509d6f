# The classroom of classroom.yaml (the same room, lights and materials) seen by a camera:
# the speed benchmark's second picture (bench/camera_speed.py). Four point-like downlights,
# a glossy coated floor (GGX: no mirror images), a thin pane.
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
  - {type: luminaire, file: classroom_downlight.ies, position: [2, 1.5, 2.95]}
  - {type: luminaire, file: classroom_downlight.ies, position: [6, 1.5, 2.95]}
  - {type: luminaire, file: classroom_downlight.ies, position: [2, 4.5, 2.95]}
  - {type: luminaire, file: classroom_downlight.ies, position: [6, 4.5, 2.95]}

detectors:
  # The teacher's view from the board corner at eye height, across the glossy floor towards
  # the window wall: the four downlights' pools on the floor and walls, their openings in
  # view, the floor's sheen and the pane.
  - {type: camera, name: view, position: [0.8, 5.5, 1.6], look_at: [6.0, 0.5, 1.1],
     fov: 75, width: 320, height: 240, samples: 32}

simulation:
  seed: 1
  polarization: both
  maintenance_factor: 0.8
