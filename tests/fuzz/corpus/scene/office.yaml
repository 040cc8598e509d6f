# An office of 5 m x 4 m x 3 m (office.obj, made by make_office.py) with a glossy floor
# (a = 0.3 of Fresnel n = 1.5 over a Lambertian 0.3), a glass window pane in the west wall,
# white walls and ceiling, lit by two downlights from IES files, evaluated on a work-plane
# grid at 0.8 m (EN 12464-1 metrics) and two points.
materials:
  floor:   {type: mix, specular_fraction: 0.3, ior: 1.5, diffuse_reflectance: 0.3}
  white:   {type: lambert, reflectance: 0.8}
  ceiling: {type: lambert, reflectance: 0.85}
  glass:   {type: fresnel, ior: 1.5}

surfaces:
  - {type: mesh, file: mesh.obj, default_material: white,
     materials: {floor: floor, ceiling: ceiling, walls: white, window: glass}}

lights:
  - {type: luminaire, file: light.ies, position: [1.7, 2.0, 2.95]}
  - {type: luminaire, file: light.ies, position: [3.4, 2.0, 2.95], rotate: [0, 0, 0]}

detectors:
  - {type: grid, name: workplane, corner: [0.25, 0.25, 0.8], u: [4.5, 0, 0], v: [0, 3.5, 0], nx: 18, ny: 14}
  - {name: desk, position: [3.4, 2.0, 0.8], normal: [0, 0, 1]}
  - {name: window_wall, position: [4.99, 2.0, 1.5], normal: [-1, 0, 0]}

simulation:
  histories: 200000
  seed: 1
  polarization: both
  estimator: complete
