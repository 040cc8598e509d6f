materials:
  wall: {type: lambert, reflectance: 0.5}
  glass: {type: dielectric, ior: 1.5}
  film: {type: polarizer, axis: [1, 0, 0], transmittance: 0.9, extinction: 0.001}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: rect, center: [1, 1, 1], u: [0.5, 0, 0], v: [0, 0.5, 0], material: glass}
  - {type: disc, center: [1, 1, 1.5], normal: [0, 0, 1], radius: 0.2, material: film}
  - {type: mesh, file: mesh.obj, default_material: wall,
     transform: {scale: 0.2, rotate: [0, 0, 30], translate: [0.2, 0.2, 0]}}
lights:
  - {type: luminaire, file: light.ldt, position: [1, 1, 1.9], flux: 1200}
  - {type: point, position: [0.5, 0.5, 1.5], flux: 100}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
  - {type: grid, name: g, corner: [0.5, 0.5, 0.8], u: [1, 0, 0], v: [0, 1, 0], nx: 3, ny: 3}
simulation: {estimator: backward, histories: 1000, seed: 3}
