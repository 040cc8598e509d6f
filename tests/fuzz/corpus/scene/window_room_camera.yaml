# The window room of window_room.yaml seen by a camera from the west wall's floor corner,
# looking at the window: the pane, the light's patch on the floor, and how polarized the
# pane and the walls' Fresnel reflections leave it.
#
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
  - {type: camera, name: window, position: [0.03, 0.2, 0.3], look_at: [1, 0.55, 0.45],
     fov: 80, width: 320, height: 240, samples: 64}

simulation:
  seed: 1
  polarization: both
