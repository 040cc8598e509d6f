// `stokeslux sweep` end to end.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using stokeslux::testing::run_stokeslux;

const std::string kExample = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room.yaml";

TEST(SweepCommand, WritesTableCsvJsonAndPlot) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_sweep_test";
  fs::remove_all(dir);
  const auto r = run_stokeslux("sweep " + kExample +
                               " --param materials.wall.specular_fraction=0,0.5,1 --histories "
                               "5000 --out " +
                               dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"table.md", "sweep.csv", "sweep.json", "sweep.png", "models.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f << "\n" << r.output;
  std::ifstream csv(dir / "sweep.csv");
  std::stringstream text;
  text << csv.rdbuf();
  std::size_t lines = 0;
  for (char c : text.str())
    lines += c == '\n';
  EXPECT_EQ(lines, 1 + 3 * 9u);  // header, 3 values x 9 detectors
  EXPECT_NE(text.str().find("materials.wall.specular_fraction,0.5,P22"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "sweep.png"), 10000u);
  fs::remove_all(dir);
}

TEST(SweepCommand, ABadValueStopsEverythingBeforeAnyRun) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_sweep_bad";
  fs::remove_all(dir);
  const auto r = run_stokeslux(
      "sweep " + kExample + " --param materials.wall.specular_fraction=0,2 --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--set materials.wall.specular_fraction=2"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir));
  const auto m = run_stokeslux("sweep " + kExample + " --param nokey --out " + dir.string());
  EXPECT_EQ(m.status, 2) << m.output;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
