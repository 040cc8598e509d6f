# The paper room with glossy paint instead of the paper's mixture: every face is a smooth
# dielectric coating (n = 1.5) over a Lambertian base (coated_diffuse). The base
# reflectance 0.669 gives the walls the same albedo under diffuse light as the paper's
# Lambertian walls (0.5: 0.092 reflected by the coating, 0.408 by the base through it).
# The paper's conclusion that polarization barely matters rests on its diffuse lobe being
# an ideal depolarizer; here the diffuse light that leaves through the coating is
# polarized by it, as in real paint.
materials:
  wall: {type: coated_diffuse, ior: 1.5, roughness: 0, diffuse_reflectance: 0.669}

surfaces:
  - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}

lights:
  - {type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}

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

simulation:
  histories: 1000000
  seed: 1
  polarization: both
  estimator: complete
