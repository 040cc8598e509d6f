// `run --out` with a camera: the OpenEXR image holds what the run printed, and the
// pictures are drawn.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/cli_test_support.h"
#include "io/exr_file.h"

namespace stokeslux {
namespace {

namespace fs = std::filesystem;
using testing::run_stokeslux;

TEST(CameraOutput, TheExrRoundTripsThePrintedPixelAndThePicturesAreWritten) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_camera_output";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "room.yaml") << R"(
materials: {wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.8}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors:
  - {type: camera, name: view, position: [0.1, 0.1, 0.1], look_at: [0.6, 0.6, 0.5], fov: 70,
     width: 24, height: 16, samples: 8}
simulation: {polarization: both, estimator: backward}
)";
  const auto r = run_stokeslux("run " + (dir / "room.yaml").string() + " --out " +
                               (dir / "out.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  // "centre pixel (12, 8): S0 m ± e S1 ... L_scalar m ± e cd/m^2"
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.output, m,
                        std::regex(R"(centre pixel \(12, 8\): S0 (\S+) ± (\S+) S1 (\S+) ± (\S+) )"
                                   R"(S2 \S+ ± \S+ S3 \S+ ± \S+ L_scalar (\S+) ± (\S+))")))
      << r.output;
  int w = 0, h = 0;
  const auto exr = read_exr((dir / "out_view.exr").string(), w, h);
  ASSERT_EQ(w, 24);
  ASSERT_EQ(h, 16);
  for (const char* c : {"S0", "S1", "S2", "S3", "L_scalar", "S0_err", "L_scalar_err"})
    ASSERT_EQ(exr.count(c), 1u) << c;
  const std::size_t k = 8 * 24 + 12;
  // The printed values are rounded to their error's second digit.
  const auto expect = [&](const char* channel, int mean_group, int err_group) {
    const double printed = std::stod(m[mean_group]), err = std::stod(m[err_group]);
    EXPECT_NEAR(exr.at(channel)[k], printed, 0.06 * err + 1e-6 * std::fabs(printed)) << channel;
    EXPECT_NEAR(exr.at(std::string(channel) + "_err")[k], err, 0.06 * err) << channel;
  };
  expect("S0", 1, 2);
  expect("S1", 3, 4);
  expect("L_scalar", 5, 6);
  for (const char* p : {"luminance", "tonemapped", "dolp", "aolp", "rel_diff"})
    EXPECT_TRUE(fs::exists(dir / ("out_view_" + std::string(p) + ".png"))) << p;
  EXPECT_FALSE(fs::exists(dir / "out_view.planes.npy"));  // the plotting tool's, removed
  fs::remove_all(dir);
}

// One sample per pixel says nothing of its spread: "± unknown" on the console, null in the
// JSON, NaN in the EXR's error planes; the values are there.
TEST(CameraOutput, OneSamplePerPixelHasAnUnknownErrorNotZero) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_camera_one_sample";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "room.yaml") << R"(
materials: {wall: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors:
  - {type: camera, name: view, position: [0.1, 0.1, 0.1], look_at: [0.6, 0.6, 0.5], fov: 70,
     width: 6, height: 4, samples: 1}
simulation: {estimator: backward}
)";
  const auto r = run_stokeslux("run " + (dir / "room.yaml").string() + " --out " +
                               (dir / "out.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("± unknown"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("± 0 "), std::string::npos) << r.output;
  std::ifstream json(dir / "out.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"mean_luminance_err\": null"), std::string::npos);
  int width = 0, height = 0;
  const auto planes = read_exr((dir / "out_view.exr").string(), width, height);
  ASSERT_TRUE(planes.count("S0") && planes.count("S0_err"));
  for (std::size_t p = 0; p < planes.at("S0").size(); ++p) {
    EXPECT_TRUE(std::isfinite(planes.at("S0")[p])) << p;
    EXPECT_TRUE(std::isnan(planes.at("S0_err")[p])) << p;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stokeslux
