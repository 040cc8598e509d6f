# The paper room (a 1 m cube whose faces reflect eq. 21's mixture, a = 0.6 of Fresnel
# n = 1.5 over a Lambertian 0.5) with a window in its east wall (x = 1): a pane of window
# glass (n = 1.52, a thin pane) of 0.5 m x 0.5 m, and the only light outside it, a 1000 lm
# Lambertian disc 0.6 m from the wall, facing the window from above. The light enters
# obliquely, polarized by the pane (which passes p more than s), and is then reflected by
# the walls' Fresnel lobe, which treats s and p differently again.
materials:
  wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}
  pane: {type: thin_dielectric, ior: 1.52}

surfaces:
  - {type: rect, center: [0.5, 0.5, 0], u: [0.5, 0, 0], v: [0, 0.5, 0], material: wall}    # floor
  - {type: rect, center: [0.5, 0.5, 1], u: [0.5, 0, 0], v: [0, 0.5, 0], material: wall}    # ceiling
  - {type: rect, center: [0, 0.5, 0.5], u: [0, 0.5, 0], v: [0, 0, 0.5], material: wall}    # west
  - {type: rect, center: [0.5, 0, 0.5], u: [0.5, 0, 0], v: [0, 0, 0.5], material: wall}    # south
  - {type: rect, center: [0.5, 1, 0.5], u: [0.5, 0, 0], v: [0, 0, 0.5], material: wall}    # north
  # East wall: the window (y 0.25-0.75, z 0.3-0.8) and the wall around it.
  - {type: rect, center: [1, 0.5, 0.55], u: [0, 0.25, 0], v: [0, 0, 0.25], material: pane}
  - {type: rect, center: [1, 0.125, 0.5], u: [0, 0.125, 0], v: [0, 0, 0.5], material: wall}
  - {type: rect, center: [1, 0.875, 0.5], u: [0, 0.125, 0], v: [0, 0, 0.5], material: wall}
  - {type: rect, center: [1, 0.5, 0.15], u: [0, 0.25, 0], v: [0, 0, 0.15], material: wall}
  - {type: rect, center: [1, 0.5, 0.9], u: [0, 0.25, 0], v: [0, 0, 0.1], material: wall}

lights:
  - {type: disc, center: [1.6, 0.5, 1.2], normal: [-0.6, 0, -0.8], radius: 0.15, flux: 1000}

detectors:
  - {name: P11, position: [0.25, 0.25, 0], normal: [0, 0, 1]}
  - {name: P21, position: [0.50, 0.25, 0], normal: [0, 0, 1]}
  - {name: P31, position: [0.75, 0.25, 0], normal: [0, 0, 1]}
  - {name: P12, position: [0.25, 0.50, 0], normal: [0, 0, 1]}
  - {name: P22, position: [0.50, 0.50, 0], normal: [0, 0, 1]}
  - {name: P32, position: [0.75, 0.50, 0], normal: [0, 0, 1]}
  - {name: P13, position: [0.25, 0.75, 0], normal: [0, 0, 1]}
  - {name: P23, position: [0.50, 0.75, 0], normal: [0, 0, 1]}
  - {name: P33, position: [0.75, 0.75, 0], normal: [0, 0, 1]}
  - {type: grid, name: floor, corner: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], nx: 10, ny: 10}

simulation:
  histories: 200000
  seed: 1
  polarization: both
  estimator: complete
