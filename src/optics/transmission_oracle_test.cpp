// The frame-free coherency-matrix oracle (docs/physics.md) extended to every lobe that
// passes light on: refraction into and out of a dielectric (with total internal
// reflection), thin panes (the incoherent sum of their internal reflections, done as a sum
// of coherency matrices over the paths), tilted polarizers and retarders. Chains of five
// to eight interactions over random geometry and random polarized light; every Stokes
// component of the engine's Mueller path must equal the oracle's.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "optics/coherency_oracle.h"
#include "optics/interaction.h"
#include "optics/material.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

using namespace testing;
constexpr double kPi = std::numbers::pi;

// World-space Jones matrix J = a_s s s^T + a_p p_out p_in^T of a planar interface event.
Mat3 interface_jones(const Vec3& d_in, const Vec3& n, const Vec3& d_out, Complex as, Complex ap,
                     const Vec3& fallback) {
  const Vec3 s = plane_of_incidence_axis(d_in, n, fallback);
  return add(outer(s, s, as), outer(cross(d_out, s), cross(d_in, s), ap));
}

// A sheet's Jones matrix for a ray along d: amplitude a along the effective axis e (the
// sheet's axis projected onto the plane perpendicular to d), b across it.
Mat3 sheet_jones(const Vec3& d, const Vec3& n, const Vec3& axis, Complex a, Complex b) {
  const Vec3 e = perpendicular_to(d, axis - dot(axis, n) * n);
  const Vec3 c = cross(d, e);
  return add(outer(e, e, a), outer(c, c, b));
}

Mat3 propagate(const Mat3& j, const Mat3& g, double power) {
  return scaled(mul(mul(j, g), adjoint(j)), power);
}

// The oracle for one event of lobe `kind` (0 refraction, 1 dielectric reflection, 2 pane
// transmission, 3 pane reflection, 4 polarizer, 5 retarder) for light along d_in.
Mat3 oracle_step(int kind, const Mat3& g, const Vec3& d_in, const Vec3& n, const Vec3& d_out,
                 const Vec3& tangent, double eta, const Vec3& axis, double t_axis, double t_cross,
                 double delta) {
  const double ci = std::fabs(dot(d_in, n));
  switch (kind) {
    case 0: {
      const FresnelTransmission t = fresnel_transmission(eta, ci);
      return propagate(interface_jones(d_in, n, d_out, t.ts, t.tp, tangent), g, t.factor);
    }
    case 1: {
      const FresnelAmplitudes a = fresnel_amplitudes(eta, ci);
      return propagate(interface_jones(d_in, n, d_out, a.rs, a.rp, tangent), g, 1);
    }
    case 2:
    case 3: {
      // Paths through the pane: in (t), k round trips (r' r'), out (t'); or for reflection
      // the first reflection r, then in, 2k - 1 internal reflections, out. Amplitudes per
      // polarization, summed incoherently as coherency matrices.
      const FresnelAmplitudes a = fresnel_amplitudes(eta, ci);
      const double Ts = 1 - a.Rs(), Tp = 1 - a.Rp();
      Mat3 sum = kind == 3 ? propagate(interface_jones(d_in, n, d_out, a.rs, a.rp, tangent), g, 1)
                           : Mat3{};
      for (int k = 0; k < 1000000; ++k) {
        Complex as, ap;
        if (kind == 2) {
          as = Ts * std::pow(-a.rs, 2 * k);
          ap = Tp * std::pow(-a.rp, 2 * k);
        } else {
          as = Ts * std::pow(-a.rs, 2 * k + 1);
          ap = Tp * std::pow(-a.rp, 2 * k + 1);
        }
        // t t' = T per polarization: the power factors of entry and exit cancel.
        sum = add(sum, propagate(interface_jones(d_in, n, d_out, as, ap, tangent), g, 1));
        if (std::norm(as) + std::norm(ap) < 1e-30) break;
      }
      return sum;
    }
    case 4:
      return propagate(sheet_jones(d_in, n, axis, std::sqrt(t_axis), std::sqrt(t_cross)), g, 1);
    default:
      return propagate(sheet_jones(d_in, n, axis, 1, std::exp(Complex(0, delta))), g, 1);
  }
}

TEST(TransmissionOracle, ChainsOfRefractionPanesPolarizersAndRetardersMatchTheCoherencyMatrix) {
  Rng rng(77, 0);
  int compared = 0;
  for (int chain = 0; chain < 3000; ++chain) {
    const int length = 5 + chain % 4;
    const Vec3 d0 = random_unit(rng);
    Stokes light{random_stokes(rng, 1, chain % 3 == 0 ? 1.0 : rng.uniform()),
                 make_frame(d0, random_unit(rng))};
    Mat3 g = coherency(light);
    std::string kinds;
    for (int b = 0; b < length; ++b) {
      const int kind = static_cast<int>(rng.uniform() * 6);
      const Vec3 n = random_unit(rng);
      Vec3 t, bb;
      orthonormal_basis(n, t, bb);
      const SurfaceFrame sf{n, t};
      const Vec3& d = light.frame.dir;
      const double inside = 1.2 + rng.uniform(), outside = 1 + 0.3 * rng.uniform();
      const Vec3 axis = random_unit(rng);
      const double t_axis = 0.5 + 0.5 * rng.uniform(), t_cross = 0.2 * rng.uniform();
      const double delta = 2 * kPi * rng.uniform();
      Material m;
      if (kind <= 1) m = Material::dielectric(inside, outside);
      if (kind == 2 || kind == 3) m = Material::thin_dielectric(inside, 0);
      if (kind == 4) m = Material::polarizer(axis, t_axis, t_cross);
      if (kind == 5) m = Material::retarder(axis, delta);
      // The lobe: refraction / pane transmission / sheet is lobe 1 or 0 as built.
      const int lobe = (kind == 0 || kind == 2) ? 1 : 0;
      Vec3 d_out;
      const bool ok =
          std::visit([&](const auto& l) { return l.delta_direction(sf, d, d_out); }, m.lobes[lobe]);
      if (!ok) continue;  // total internal reflection: refraction has no direction
      const LobeValue v = std::visit(
          [&](const auto& l) { return l.delta_value(sf, d, TransportMode::flux); }, m.lobes[lobe]);
      const double eta = m.count == 2 && kind <= 1
                             ? std::get<DielectricLobe>(m.lobes[0]).relative_index(sf, d)
                             : inside;
      kinds += std::to_string(kind);
      g = oracle_step(kind, g, d, n, d_out, t, eta, axis, t_axis, t_cross, delta);
      light = interact(light, sf, d_out, v.m);
    }
    const StokesVector oracle = stokes_of(g, light.frame);
    const double trace = (g[0][0] + g[1][1] + g[2][2]).real();
    EXPECT_NEAR(light.L[0], trace, 1e-9 * (1 + trace));
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(light.L[i], oracle[i], 1e-9 * (1 + trace))
          << "component " << i << ", lobes " << kinds;
    ++compared;
  }
  EXPECT_GT(compared, 2500);
}

// Beyond the critical angle (glass to air) the reflection is total, |r_s| = |r_p| = 1, and
// the phase difference is the textbook tan(Delta / 2) = cos t sqrt(sin^2 t - n^2) / sin^2 t
// (n = 1 / 1.5, Born and Wolf 1.5.4): the retardance of total internal reflection.
TEST(TransmissionOracle, TotalInternalReflectionHasTheTextbookRetardance) {
  const double n = 1 / 1.5;
  for (double deg : {45.0, 50.0, 60.0, 75.0}) {
    const double t = deg * kPi / 180, c = std::cos(t), s2 = std::sin(t) * std::sin(t);
    const FresnelAmplitudes a = fresnel_amplitudes(n, c);
    EXPECT_NEAR(a.Rs(), 1, 1e-14);
    EXPECT_NEAR(a.Rp(), 1, 1e-14);
    const double delta = std::arg(a.rs * std::conj(a.rp));
    const double expected = 2 * std::atan(c * std::sqrt(s2 - n * n) / s2);
    EXPECT_NEAR(std::fabs(delta), expected, 1e-12) << deg;
    // The lobe's Mueller matrix carries it in eq. 7's block.
    const Material glass = Material::dielectric(1.5, 1);
    const SurfaceFrame sf = SurfaceFrame::from_normal({0, 0, 1});
    const Vec3 d_in{std::sin(t), 0, c};  // inside the glass, going up towards the air
    const LobeValue v = testing::first_delta(glass, sf, d_in);
    EXPECT_NEAR(v.m(0, 0), 1, 1e-14);
    EXPECT_NEAR(v.m(2, 2), std::cos(delta), 1e-12);
    EXPECT_NEAR(v.m(2, 3), std::sin(delta), 1e-12);
    EXPECT_GT(std::fabs(v.m(2, 3)), 0.1);
  }
}

}  // namespace
}  // namespace stokeslux
