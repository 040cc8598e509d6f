# A valid scene the command-line cases run against (copied into each case's folder).
materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: mesh, file: mesh.obj, material: wall, transform: {scale: 0.2}}
lights:
  - {type: luminaire, file: light.ies, position: [1, 1, 1.9]}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
  - {type: grid, name: plane, corner: [0.5, 0.5, 0.5], u: [1, 0, 0], v: [0, 1, 0], nx: 2, ny: 2}
simulation: {histories: 1000, seed: 1}
