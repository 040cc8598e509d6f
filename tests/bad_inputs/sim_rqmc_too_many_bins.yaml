materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
lights:
  - {type: point, position: [1, 1, 1.9], flux: 1000}
detectors:
  - {type: grid, name: floor, corner: [0.1, 0.1, 0.1], u: [1.8, 0, 0], v: [0, 1.8, 0], nx: 300, ny: 300}
simulation: {histories: 1000, seed: 1, sampler: rqmc}
