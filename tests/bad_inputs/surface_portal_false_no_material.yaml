materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: disc, center: [1, 1, 2], normal: [0, 0, -1], radius: 0.3, portal: false}
lights:
  - {type: sky, model: uniform, zenith_luminance: 1000}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1}
