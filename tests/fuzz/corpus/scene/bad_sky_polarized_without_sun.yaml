materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: wall}
lights:
  - {type: sky, model: uniform, dop_max: 0.5, zenith_luminance: 5000}
detectors:
  - {name: floor, position: [0, 0, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1}
