#include "optics/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "optics/test_support.h"

namespace stokeslux {
namespace {

using testing::expect_mueller_near;
constexpr double kDeg = std::numbers::pi / 180;

struct Reference {
  double deg, Rs, Rp;
};

TEST(Fresnel, DielectricReflectancesMatchTheModelTable) {
  const double brewster = std::atan(1.5) / kDeg;
  // docs/physics.md (n = 1.5); the 30 degree row from eq. 7's sin^2 / tan^2 formulas.
  const Reference table[] = {{0, 0.04, 0.04},          {30, 0.057796, 0.025249},
                             {45, 0.092013, 0.008466}, {brewster, 0.147929, 0},
                             {60, 0.176571, 0.001802}, {75, 0.399356, 0.106765}};
  for (const Reference& r : table) {
    const FresnelAmplitudes a = fresnel_amplitudes(1.5, std::cos(r.deg * kDeg));
    EXPECT_NEAR(a.Rs(), r.Rs, 1e-6) << r.deg << " deg";
    EXPECT_NEAR(a.Rp(), r.Rp, 1e-6) << r.deg << " deg";
  }
}

TEST(Fresnel, AmplitudesAgreeWithTheSnellFormsOfEq7AtEveryAngle) {
  const double n = 1.5;
  for (double deg = 1; deg < 90; deg += 0.5) {
    const double t = deg * kDeg, tt = std::asin(std::sin(t) / n);
    const double rho_perp = std::pow(std::sin(t - tt) / std::sin(t + tt), 2);
    const double rho_par = std::pow(std::tan(t - tt) / std::tan(t + tt), 2);
    const Mueller m = fresnel_mueller(n, std::cos(t));
    EXPECT_NEAR(m(0, 0), 0.5 * (rho_perp + rho_par), 1e-13);
    EXPECT_NEAR(m(0, 1), 0.5 * (rho_perp - rho_par), 1e-13);
    // |c| = sqrt(rho_perp rho_par) as the paper says, but negative below Brewster.
    const double c = std::sqrt(rho_perp * rho_par) * (t < std::atan(n) ? -1 : 1);
    EXPECT_NEAR(m(2, 2), c, 1e-13) << deg;
    EXPECT_NEAR(m(2, 3), 0, 1e-15);
  }
}

TEST(Fresnel, NormalIncidenceMatrixIsEq8) {
  expect_mueller_near(fresnel_mueller(1.5, 1.0), 0.04 * Mueller::diagonal(1, 1, -1, -1), 1e-15);
}

TEST(Fresnel, BrewsterMatrixIsEq9) {
  const double tb = std::atan(1.5);
  EXPECT_NEAR(brewster_angle(1.5) / kDeg, 56.309932474, 1e-8);
  const double k = 0.5 * std::pow(std::cos(2 * tb), 2);
  Mueller expected = Mueller::zero();
  expected(0, 0) = expected(0, 1) = expected(1, 0) = expected(1, 1) = k;
  expect_mueller_near(fresnel_mueller(1.5, std::cos(tb)), expected, 1e-15);
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
  const FresnelAmplitudes a = fresnel_amplitudes(1.5, 0);
  EXPECT_NEAR(a.Rs(), 1, 1e-15);
  EXPECT_NEAR(a.Rp(), 1, 1e-15);
  EXPECT_EQ(fresnel_amplitudes(1.0, 0).Rs(), 0);  // no interface at all
}

TEST(Fresnel, MetalNormalReflectanceAndRetardance) {
  const Complex n(0.96, 6.69);
  const double expected = std::norm((n - 1.0) / (n + 1.0));
  const FresnelAmplitudes a = fresnel_amplitudes(n, 1);
  EXPECT_NEAR(a.Rs(), expected, 1e-12);
  EXPECT_NEAR(a.Rp(), expected, 1e-12);
  const Mueller m45 = fresnel_mueller(n, std::cos(45 * kDeg));
  EXPECT_GT(std::fabs(m45(2, 3)), 0.05);  // the retardance term s of eq. 7
  EXPECT_DOUBLE_EQ(m45(3, 2), -m45(2, 3));
  // A metal reflects far more than glass, and less than all.
  EXPECT_GT(expected, 0.9);
  EXPECT_LT(expected, 1);
}

TEST(Fresnel, MetalPseudoBrewsterIsTheMinimumOfRp) {
  const Complex n(0.96, 6.69);
  const double tb = brewster_angle(n);
  const double rp = fresnel_amplitudes(n, std::cos(tb)).Rp();
  EXPECT_GT(tb, 45 * kDeg);
  EXPECT_LT(tb, 90 * kDeg);
  EXPECT_LT(rp, fresnel_amplitudes(n, std::cos(tb - 0.01)).Rp());
  EXPECT_LT(rp, fresnel_amplitudes(n, std::cos(tb + 0.01)).Rp());
}

TEST(Fresnel, TotalInternalReflectionForAnIndexBelowOne) {
  // n < 1 is the inside of a denser medium seen from it: beyond the critical angle |r| = 1.
  const FresnelAmplitudes a = fresnel_amplitudes(1 / 1.5, std::cos(60 * kDeg));
  EXPECT_NEAR(a.Rs(), 1, 1e-13);
  EXPECT_NEAR(a.Rp(), 1, 1e-13);
}

}  // namespace
}  // namespace stokeslux
