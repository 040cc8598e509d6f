# A downlight 2.4 m above a floor: a 1500 lm Lambertian lamp (a disc of 4 cm radius facing
# down) inside a faceted parabolic reflector of rough aluminium (GGX, alpha 0.15), closed
# by a window-glass cover (a thin pane, n = 1.52), over a 4 m x 4 m Lambertian floor with
# a 12 x 12 grid. luminaire_film.yaml is the same with a polarizing film under the cover.
materials:
  aluminium: {type: rough_fresnel, ior: aluminium, roughness: 0.15}
  cover:     {type: thin_dielectric, ior: 1.52}
  floor:     {type: lambert, reflectance: 0.5}

surfaces:
  - {type: mesh, file: mesh.obj, material: aluminium}
  - {type: disc, center: [0, 0, 2.62], normal: [0, 0, -1], radius: 0.06, material: aluminium}
  - {type: disc, center: [0, 0, 2.40], normal: [0, 0, -1], radius: 0.18, material: cover}
  - {type: rect, center: [0, 0, 0], u: [2, 0, 0], v: [0, 2, 0], material: floor}

lights:
  - {type: disc, center: [0, 0, 2.58], normal: [0, 0, -1], radius: 0.04, flux: 1500}

detectors:
  - {type: grid, name: floor, corner: [-1.5, -1.5, 0], u: [3, 0, 0], v: [0, 3, 0], nx: 12, ny: 12}
  - {name: below, position: [0, 0, 0], normal: [0, 0, 1]}
  - {name: aside, position: [1.2, 0, 0], normal: [0, 0, 1]}

simulation:
  histories: 200000
  seed: 1
  polarization: both
  estimator: complete
