// `stokeslux check` end to end: counts, views, and the warnings a scene deserves.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using stokeslux::testing::run_stokeslux;

TEST(CheckCommand, TheOfficeExample) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_check_office";
  fs::remove_all(dir);
  const auto r = run_stokeslux("check " + std::string(STOKESLUX_SOURCE_DIR) +
                               "/examples/office/office.yaml --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("extent: x 0 .. 5, y 0 .. 4, z 0 .. 3 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 surfaces, 1 meshes (60 triangles, 0 open edges), 2 lights, 2 "
                          "detectors, 1 grids (252 points)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("light 1 luminaire downlight_narrow.ies"), std::string::npos);
  // The glossy floor and the window: the downlights reach the work plane through both.
  EXPECT_NE(r.output.find("2 planar specular surfaces: mirror-image chains of up to 1 facet "
                          "for area lights, 2 for point-like lights"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("stokeslux: warning"), std::string::npos) << r.output;
  for (const char* f : {"office_top.png", "office_side.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_GT(fs::file_size(dir / f), 10000u) << f;
  }
  fs::remove_all(dir);
}

TEST(CheckCommand, TheClassroomExample) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_check_classroom";
  const auto r = run_stokeslux("check " + std::string(STOKESLUX_SOURCE_DIR) +
                               "/examples/classroom/classroom.yaml --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("10 surfaces, 0 meshes (0 triangles, 0 open edges), 4 lights, 3 "
                          "detectors, 1 grids (560 points)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("glare observer pupil at (4, 0.8, 1.2) looking (0, 1, 0): 4 of 4 lights "
                          "seen"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("stokeslux: warning"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(CheckCommand, WarnsOfLightsAndDetectorsInsideThings) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_check_box";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "box.yaml") << R"(materials: {white: {type: lambert, reflectance: 0.7}}
surfaces:
  - {type: box, min: [0, 0, 0], max: [4, 4, 3], material: white, facing: inward}
  - {type: box, min: [1, 1, 0.2], max: [2, 2, 1], material: white, facing: outward}
lights:
  - {type: point, position: [1.5, 1.5, 0.5], flux: 1000}
  - {type: point, position: [3, 3, 2.5], flux: 1000}
detectors:
  - {name: in_the_box, position: [1.5, 1.2, 0.5], normal: [0, 0, 1]}
  - {name: at_the_wall, position: [3.9996, 2, 1], normal: [1, 0, 0]}
  - {name: floor, position: [3, 2, 0], normal: [0, 0, 1]}
)";
  const auto r = run_stokeslux("check " + (dir / "box.yaml").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("lights.0 (point): 100 % of its flux is stopped"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("lights.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("detector in_the_box is inside an object"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("detector at_the_wall has a surface 0.4 mm in front of it"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("detector floor"), std::string::npos) << r.output;  // faces away
  EXPECT_TRUE(fs::exists(dir / "box_top.png"));
  fs::remove_all(dir);
}

TEST(CheckCommand, ThePaperRoomHasNothingToWarnOf) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_check_paper";
  const auto r = run_stokeslux("check " + std::string(STOKESLUX_SOURCE_DIR) +
                               "/examples/paper_room.yaml --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("stokeslux: warning"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(CheckCommand, TheViewsNeverReplaceAnInput) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_check_clash";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A mesh named like the top view `check` draws.
  const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "room_top.png") << mesh;
  std::ofstream(dir / "room.yaml")
      << "surfaces: [{type: mesh, file: room_top.png, material: m}]\n"
         "materials: {m: {type: lambert, reflectance: 0.5}}\n"
         "lights: [{type: point, position: [0.2, 0.2, 1], flux: 100}]\n"
         "detectors: [{name: p, position: [0.2, 0.2, 0.5], normal: [0, 0, -1]}]\n";
  const auto r = run_stokeslux("check " + (dir / "room.yaml").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("room_top.png: cannot write the results over an input"),
            std::string::npos)
      << r.output;
  std::ifstream kept(dir / "room_top.png");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>()),
            mesh);
  EXPECT_FALSE(fs::exists(dir / "room_geometry.json"));
  fs::remove_all(dir);
}

}  // namespace
