# The office of office.yaml seen by a camera at eye height from the door corner, looking
# across the glossy floor towards the window: the luminaires' light pools, the floor's
# polarized sheen and the window's reflection. The downlights are point-like; a camera
# sees the light they put on surfaces, and their luminous openings (0.2 m x 0.2 m, from the
# IES files) where they are in view, directly or in the floor's and window's reflections.
materials:
  floor:   {type: mix, specular_fraction: 0.3, ior: 1.5, diffuse_reflectance: 0.3}
  white:   {type: lambert, reflectance: 0.8}
  ceiling: {type: lambert, reflectance: 0.85}
  glass:   {type: fresnel, ior: 1.5}

surfaces:
  - {type: mesh, file: office.obj, default_material: white,
     materials: {floor: floor, ceiling: ceiling, walls: white, window: glass}}

lights:
  - {type: luminaire, file: downlight_wide.ies, position: [1.7, 2.0, 2.95]}
  - {type: luminaire, file: downlight_narrow.ies, position: [3.4, 2.0, 2.95], rotate: [0, 0, 0]}

detectors:
  - {type: camera, name: view, position: [4.7, 3.7, 1.6], look_at: [0.5, 1.0, 0.9],
     fov: 75, width: 320, height: 240, samples: 64}

simulation:
  seed: 1
  polarization: both
