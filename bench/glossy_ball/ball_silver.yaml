# The glossy-mesh benchmark: a silver ball of 9,936 triangles (make_ball.py) in a room
# under an IES downlight, illuminance on a 5 x 5 floor grid. ball_matte.yaml is the same
# ball matte; run.sh compares their speeds.
materials:
  silver: {type: fresnel, ior: silver}
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [-1.5, -1.5, 0], max: [1.5, 1.5, 2.5], material: wall, facing: inward}
  - {type: mesh, file: ball.obj, material: silver}
lights:
  - {type: luminaire, file: ../../examples/office/downlight_wide.ies, position: [0.3, 0.2, 2.45]}
detectors:
  - {type: grid, name: floor, corner: [-1.2, -1.2, 0], u: [2.4, 0, 0], v: [0, 2.4, 0], nx: 5, ny: 5}
simulation: {histories: 40000, seed: 1, estimator: complete}
