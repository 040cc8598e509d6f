// The sky's luminance, polarization and sampling (scene/sky.h) against formulas evaluated
// here, independently of the sky's own quadrature and tables.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"
#include "scene/sky.h"
#include "scene/sky_reference.h"

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kUp{0, 0, 1};

using testing::general_sky_ratio;
using testing::towards;

TEST(Sky, HorizontalIlluminanceOverZenithLuminance) {
  SkySettings s;
  s.zenith_luminance = 1000;
  s.model = SkyModel::uniform;
  EXPECT_NEAR(Sky(s).horizontal_illuminance(), kPi * 1000, 0.01);
  s.model = SkyModel::cie_overcast;  // Moon and Spencer: 7 pi / 9
  EXPECT_NEAR(Sky(s).horizontal_illuminance(), 7 * kPi / 9 * 1000, 0.01);
  s.model = SkyModel::cie_general;
  for (double altitude : {15.0, 45.0})
    for (int type = 1; type <= 15; ++type) {
      s.cie_type = type;
      s.sun = towards(180, altitude);
      const double expected = general_sky_ratio(type, altitude);
      EXPECT_NEAR(Sky(s).relative_horizontal_illuminance(), expected, 2e-4 * expected)
          << "type " << type << ", sun at " << altitude;
    }
  // Type 5 has neither gradation nor indicatrix: a uniform sky.
  s.cie_type = 5;
  EXPECT_NEAR(Sky(s).relative_horizontal_illuminance(), kPi, 1e-4);
}

// Skies of one shape (model, type, sun, up) share their table whatever their luminance: a
// scene of 2,000 skies made 2,000 tables (1 GB, 72 s to check) before.
TEST(Sky, SkiesOfOneShapeShareTheirTable) {
  SkySettings s;
  s.model = SkyModel::cie_general;
  s.cie_type = 12;
  s.sun = towards(180, 30);
  s.zenith_luminance = 1;
  const Sky a(s);
  s.zenith_luminance = 5000;
  const Sky b(s);
  EXPECT_TRUE(a.shares_table_with(b));
  EXPECT_EQ(a.relative_horizontal_illuminance(), b.relative_horizontal_illuminance());
  EXPECT_EQ(a.pdf(towards(170, 40)), b.pdf(towards(170, 40)));
  s.sun = towards(180, 31);
  const Sky c(s);
  EXPECT_FALSE(a.shares_table_with(c));
  const Sky copy = a;
  EXPECT_TRUE(copy.shares_table_with(a));
  EXPECT_EQ(copy.pdf(towards(10, 60)), a.pdf(towards(10, 60)));
}

TEST(Sky, RayleighPolarizationInTheFrameOfTheVertical) {
  SkySettings s;
  s.zenith_luminance = 1;
  s.sun = towards(180, 30);  // south, 30 degrees up
  s.dop_max = 0.75;
  const Sky sky(s);
  struct Case {
    double az, alt;
    double degree;  // dop_max sin^2 g / (1 + cos^2 g)
    double angle;   // of the field from the projected vertical, towards y = d x vertical
  };
  // At the zenith (g = 60 degrees) the field lies east-west; due east on the horizon
  // (g = 90) it is tilted 30 degrees from the vertical; due north near the horizon
  // (g = 150) it is horizontal.
  const double g60 = 0.75 * 0.75 / 1.25, g150 = 0.75 * 0.25 / 1.75;
  const Case cases[] = {{90, 1e-9, 0.75, 30}, {0, 1e-9, g150, 90}, {180, 30, 0, 0}};
  for (const Case& c : cases) {
    const Vec3 w = towards(c.az, c.alt);
    const Stokes st = sky.stokes(w, 2.0).in_frame(perpendicular_to(-w, kUp));
    EXPECT_NEAR(st.L[0], 2.0, 1e-12);
    EXPECT_NEAR(std::hypot(st.L[1], st.L[2]) / st.L[0], c.degree, 1e-9) << c.az;
    EXPECT_NEAR(st.L[3], 0, 1e-12);
    if (c.degree > 0) {
      const double angle = 0.5 * std::atan2(st.L[2], st.L[1]) * 180 / kPi;
      EXPECT_NEAR(std::remainder(angle - c.angle, 180.0), 0, 1e-6) << c.az;
    }
  }
  // The zenith, in the frame of east: the field along east, S1 = +P L.
  const Stokes z = sky.stokes(kUp, 1.0).in_frame({1, 0, 0});
  EXPECT_NEAR(z.L[1], g60, 1e-9);
  EXPECT_NEAR(z.L[2], 0, 1e-9);
  // Below the horizon: nothing.
  EXPECT_EQ(sky.radiance(towards(0, -5)), 0);
}

TEST(Sky, SampledDirectionsFollowTheirDensity) {
  SkySettings s;
  s.model = SkyModel::cie_general;
  s.cie_type = 12;
  s.sun = towards(200, 35);
  s.zenith_luminance = 5000;
  const Sky sky(s);
  Rng rng(3, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    double pdf;
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Vec3 w = sky.sample(u1, u2, pdf);
    ASSERT_GT(pdf, 0);
    ASSERT_GT(dot(w, kUp), 0);
    EXPECT_NEAR(sky.pdf(w), pdf, 1e-9 * pdf);
    const double x = sky.radiance(w) * dot(w, kUp) / pdf;
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, err = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, sky.horizontal_illuminance(), 4 * err);
  EXPECT_LT(err, 0.01 * mean);  // the table follows the luminance closely
}

}  // namespace
}  // namespace stokeslux
