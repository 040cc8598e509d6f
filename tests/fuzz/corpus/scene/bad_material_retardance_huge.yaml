materials:
  wall: {type: lambert, reflectance: 0.5}
  plate: {type: retarder, axis: [1, 0, 0], retardance: 1e308}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: rect, center: [1, 1, 1], u: [0.5, 0, 0], v: [0, 0.5, 0], material: plate}
lights:
  - {type: point, position: [1, 1, 1.9], flux: 1000}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1}
