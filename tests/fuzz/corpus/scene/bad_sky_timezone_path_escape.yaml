materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: wall}
lights:
  - {type: sky, model: cie_general, cie_type: 12, sun: {latitude: 52, longitude: 13, date: 2026-06-21, time: "12:00", timezone: ../../etc/passwd}, zenith_luminance: 5000}
detectors:
  - {name: floor, position: [0, 0, 0], normal: [0, 0, 1]}
simulation: {histories: 1000, seed: 1}
