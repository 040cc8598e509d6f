#pragma once
// Scenes and helpers shared by the transport tests.

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "io/scene_file.h"
#include "run/runner.h"

namespace stokeslux::testing {

// The paper room of MODEL.md section 6 with the nine floor detectors, plus a black
// material for direct-light checks.
inline const char* kPaperRoom = R"(
materials:
  wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}
  black: {type: lambert, reflectance: 0}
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
simulation: {histories: 100000, seed: 7}
)";

inline SceneFile paper_room(std::vector<Override> o = {}) {
  return load_scene_text(kPaperRoom, "paper_room", o);
}

inline RunResult run(const SceneFile& f, int threads = 2) {
  RunSettings s;
  s.simulation = f.settings;
  s.threads = threads;
  return run_simulation(f.scene, s);
}

inline RunResult run(const SceneFile& f, EstimatorKind k, std::uint64_t histories) {
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.estimator = k;
  s.simulation.histories = histories;
  return run_simulation(f.scene, s);
}

// MODEL.md section 6: a Lambertian disc (radius R, luminance L) seen from a point on a
// parallel plane at distance h and horizontal offset d from its axis.
inline double disc_illuminance(double L, double R, double h, double d) {
  const double a = h * h + d * d;
  return std::numbers::pi * L / 2 *
         (1 - (a - R * R) / std::sqrt(std::pow(a + R * R, 2) - 4 * d * d * R * R));
}

// Integrates f(y) over a disc (centre c, unit normal n, radius r) with the midpoint rule
// in polar coordinates.
inline double integrate_disc(const Vec3& c, const Vec3& n, double r,
                             const std::function<double(const Vec3&)>& f) {
  constexpr double kPi = std::numbers::pi;
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  const int nr = 300, nphi = 300;
  double sum = 0;
  for (int i = 0; i < nr; ++i) {
    const double rho = r * (i + 0.5) / nr;
    for (int j = 0; j < nphi; ++j) {
      const double phi = 2 * kPi * (j + 0.5) / nphi;
      sum += f(c + rho * (std::cos(phi) * t + std::sin(phi) * b)) * rho;
    }
  }
  return sum * (r / nr) * (2 * kPi / nphi);
}

}  // namespace stokeslux::testing
