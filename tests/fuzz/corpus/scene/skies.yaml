materials: {wall: {type: lambert, reflectance: 0.5}}
surfaces: [{type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: wall}]
lights:
  - {type: sky, model: cie_general, cie_type: 12, diffuse_horizontal_illuminance: 10000,
     sun: {latitude: 52.5, longitude: 13.4, date: 2026-06-21, time: "12:00", timezone: "+01:00"}}
  - {type: sky, model: cie_general, cie_type: 12, zenith_luminance: 3000,
     sun: {latitude: 52.5, longitude: 13.4, date: 2026-06-21, time: "12:00", timezone: "+01:00"}}
detectors:
  - {name: p, position: [0, 0, 0.5], normal: [0, 0, 1]}
  - {type: camera, name: c, position: [0, -2, 1], look_at: [0, 0, 0], width: 4, height: 3,
     samples: 1}
simulation: {histories: 100}
