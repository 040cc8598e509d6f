# The paper room (README: the worked example): the inside of a 1 m cube whose six faces reflect
# rho = a rho_F + (1 - a) rho_D (eq. 21) with Fresnel n = 1.5 and Lambertian 0.5, lit by a
# 1000 lm Lambertian disc of radius 0.05 m just below the ceiling, illuminance at nine
# floor points. a is materials.wall.specular_fraction; ./run.sh sweeps it from 0 to 1.
materials:
  wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}

surfaces:
  - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}

lights:
  - {type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}

detectors:
  - {name: P11, position: [0.25, 0.25, 0], normal: [0, 0, 1]}
  - {name: P21, position: [0.50, 0.25, 0], normal: [0, 0, 1]}
  - {name: P31, position: [0.75, 0.25, 0], normal: [0, 0, 1]}
  - {name: P12, position: [0.25, 0.50, 0], normal: [0, 0, 1]}
  - {name: P22, position: [0.50, 0.50, 0], normal: [0, 0, 1]}
  - {name: P32, position: [0.75, 0.50, 0], normal: [0, 0, 1]}
  - {name: P13, position: [0.25, 0.75, 0], normal: [0, 0, 1]}
  - {name: P23, position: [0.50, 0.75, 0], normal: [0, 0, 1]}
  - {name: P33, position: [0.75, 0.75, 0], normal: [0, 0, 1]}

simulation:
  histories: 1000000
  seed: 1
  polarization: both
  # complete: the paper's pure local estimate plus the paths it misses (those whose last
  # reflection before a detector is specular); both are reported. local: the paper's alone.
  estimator: complete
  # The third model on the same paths: every Fresnel lobe replaced by a polarization-blind
  # mirror of constant reflectance 0.5 (the surfaces' reflection coefficient), a likely
  # reading of the paper's "standard modelling". Reported as E_mirror.
  compare_mirror: 0.5
