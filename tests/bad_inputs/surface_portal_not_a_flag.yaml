materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: rect, center: [1, 1, 2], u: [0.5, 0, 0], v: [0, 0.5, 0], portal: yes please}
lights:
  - {type: sky, model: uniform, zenith_luminance: 1000}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1}
