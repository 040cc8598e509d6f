materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
lights:
  - {type: point, position: [1, 1, 1.9], flux: 1000}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
  - {type: grid, name: g, corner: [0.5, 0.5, 0.5], u: [1, 0, 0], v: [0, 1, 0], nx: 1, ny: 1}
  - {type: grid, name: h, corner: [0.5, 0.5, 0.5], u: [1, 0, 0], v: [0, 1, 0], nx: 1000, ny: 1000}
simulation: {histories: 1000, seed: 1}
