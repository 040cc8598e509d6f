materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
lights:
  - {type: point, position: [1, 1, 1.9], flux: 1000}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1, randomizations: 16}
