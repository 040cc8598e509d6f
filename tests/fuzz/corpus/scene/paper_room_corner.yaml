# The paper room at a = 1 (its faces reflect by Fresnel's law alone, n = 1.5: polished
# glass-like walls) seen from a floor corner by a 320 x 240 camera: the disc light, its
# images in the walls, floor and ceiling, and how strongly each image is polarized (the
# walls' reflections near Brewster's angle are almost fully polarized across their planes
# of incidence). The walls' Lambertian part is 0: what is not an image of the light is dark.
materials:
  wall: {type: mix, specular_fraction: 1.0, ior: 1.5, diffuse_reflectance: 0.5}

surfaces:
  - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}

lights:
  - {type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}

detectors:
  - {type: camera, name: corner, position: [0.03, 0.03, 0.05], look_at: [0.6, 0.6, 0.55],
     up: [0, 0, 1], fov: 85, width: 320, height: 240, samples: 64}

simulation:
  seed: 1
  polarization: both
