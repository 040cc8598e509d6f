// The luminaire report (scene/light_report.h) of photometric files read here, against
// what a hand computation gives: a cosine (Lambertian) and an isotropic distribution.

#include "scene/light_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "io/photometric_file.h"

namespace stokeslux {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// An IES file of one lamp of `lumens` with intensity f(gamma) every degree from 0 to
// `last`, round opening of 0.2 m diameter (negative width and length, metres).
std::string ies(const std::string& name, double lumens, double ballast, int last,
                double (*f)(double)) {
  std::string s = fmt::format(
      "IESNA:LM-63-2002\n[TEST] report\nTILT=NONE\n1 {} 1 {} 1 1 2 -0.2 -0.2 0\n{} 1 20\n", lumens,
      last + 1, ballast);
  for (int g = 0; g <= last; ++g)
    s += fmt::format("{} ", g);
  s += "\n0\n";
  for (int g = 0; g <= last; ++g)
    s += fmt::format("{:.9g} ", f(g * kPi / 180));
  s += "\n";
  const fs::path p = fs::temp_directory_path() / ("stokeslux_report_" + name);
  std::ofstream(p) << s;
  return p.string();
}

double cosine(double g) {
  return 1000 * std::cos(g);
}
double isotropic(double) {
  return 100;
}

Light at_ceiling(const std::string& file) {
  const auto p = read_photometric_file(file);
  return Light::luminaire({0, 0, 3}, {1, 0, 0}, {0, 1, 0}, p, p->flux());
}

TEST(LightReport, CosineLuminaire) {
  const LightReport r = describe_light(at_ceiling(ies("cosine.ies", 4000, 1, 90, cosine)));
  // Flux pi I0 (the 1-degree table integrates it to within 0.1 %), I_max = I0 at the
  // nadir, beam angle 2 acos(0.5) = 120 deg, field angle 2 acos(0.1) = 168.5 deg.
  EXPECT_NEAR(r.flux, kPi * 1000, 1e-3 * kPi * 1000);
  EXPECT_NEAR(r.i_max, 1000, 1e-9);
  EXPECT_EQ(r.i_max_gamma, 0);
  EXPECT_NEAR(r.i_max_direction.z, -1, 1e-12);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(r.beam_angle[k], 120, 0.2);
    EXPECT_NEAR(r.field_angle[k], 2 * std::acos(0.1) * 180 / kPi, 0.2);
  }
  ASSERT_TRUE(r.file.has_value());
  EXPECT_EQ(r.file->format, "IES LM-63-2002");
  EXPECT_EQ(r.file->lamp_lumens, 4000);
  EXPECT_NEAR(r.lor, r.table_flux / 4000, 1e-12);
  EXPECT_TRUE(r.file->round);
  EXPECT_NEAR(r.file->width, 0.2, 1e-12);
}

TEST(LightReport, IsotropicLuminaireAndTheBallastFactor) {
  const LightReport r = describe_light(at_ceiling(ies("iso.ies", 2000, 1, 180, isotropic)));
  EXPECT_NEAR(r.flux, 4 * kPi * 100, 1e-3 * 4 * kPi * 100);
  EXPECT_NEAR(r.i_max, 100, 1e-9);
  EXPECT_EQ(r.beam_angle[0], 360);  // every direction above half the peak
  EXPECT_NEAR(r.lor, 4 * kPi * 100 / 2000, 1e-3);
  // Ballast factor 0.5: half the intensity and flux, reported, the LOR unchanged.
  const LightReport h = describe_light(at_ceiling(ies("iso_half.ies", 2000, 0.5, 180, isotropic)));
  EXPECT_NEAR(h.i_max, 50, 1e-9);
  EXPECT_NEAR(h.flux, r.flux / 2, 1e-9 * r.flux);
  EXPECT_EQ(h.file->ballast_factor, 0.5);
  EXPECT_NEAR(h.lor, r.lor, 1e-12);
}

TEST(LightReport, AreaAndPointLights) {
  const LightReport d = describe_light(Light::disc({0, 0, 1}, {0, 0, -1}, 0.05, 1000));
  EXPECT_NEAR(d.i_max, 1000 / kPi, 1e-9);
  EXPECT_NEAR(d.beam_angle[0], 120, 0.2);
  EXPECT_NEAR(d.luminance, 1000 / (kPi * kPi * 0.05 * 0.05), 1e-6);
  EXPECT_NEAR(d.size_u, 0.1, 1e-12);
  const LightReport p = describe_light(Light::point({0, 0, 1}, 1000));
  EXPECT_NEAR(p.i_max, 1000 / (4 * kPi), 1e-9);
  EXPECT_EQ(p.field_angle[1], 360);
}

}  // namespace
}  // namespace stokeslux
