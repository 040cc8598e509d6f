# The glossy-mesh benchmark, matte: the ball of ball_silver.yaml with a Lambertian surface.
materials:
  matte: {type: lambert, reflectance: 0.5}
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [-1.5, -1.5, 0], max: [1.5, 1.5, 2.5], material: wall, facing: inward}
  - {type: mesh, file: ball.obj, material: matte}
lights:
  - {type: luminaire, file: ../../examples/office/downlight_wide.ies, position: [0.3, 0.2, 2.45]}
detectors:
  - {type: grid, name: floor, corner: [-1.2, -1.2, 0], u: [2.4, 0, 0], v: [0, 2.4, 0], nx: 5, ny: 5}
simulation: {histories: 40000, seed: 1, estimator: complete}
