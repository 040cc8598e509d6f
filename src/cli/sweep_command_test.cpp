// `stokeslux sweep` end to end.

#include <gtest/gtest.h>

#include <cstdlib>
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
  EXPECT_NE(text.str().find("materials.wall.specular_fraction,0.5,point,P22"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "sweep.png"), 10000u);
  fs::remove_all(dir);
}

// Any scene value can be swept: file names, and lists given as a YAML list of values. A
// scene with a grid gets one row of metrics per grid and value, not a row per point.
TEST(SweepCommand, SweepsFilesAndListsWithGridMetrics) {
  const std::string office = std::string(STOKESLUX_SOURCE_DIR) + "/examples/office/office.yaml";
  const fs::path dir = fs::temp_directory_path() / "stokeslux_sweep_values";
  for (const std::string& param :
       {std::string("lights.0.file=downlight_wide.ies,downlight_narrow.ies"),
        std::string("'lights.0.position=[1.7,2.0,2.95];[1.7,2.0,2.5]'"),
        std::string("'lights.0.position=[[1.7, 2.0, 2.95], [1.7, 2.0, 2.5]]'")}) {
    fs::remove_all(dir);
    const auto r = run_stokeslux("sweep " + office + " --param " + param +
                                 " --histories 1000 --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream csv(dir / "sweep.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_NE(header.find("U0_pol,U0_pol_err"), std::string::npos) << header;
    std::size_t grid_rows = 0, point_rows = 0;
    for (std::string line; std::getline(csv, line);) {
      grid_rows += line.find(",grid,workplane,") != std::string::npos;
      point_rows += line.find(",point,") != std::string::npos;
    }
    EXPECT_EQ(grid_rows, 2u) << param;   // one grid, two values
    EXPECT_EQ(point_rows, 4u) << param;  // desk and window_wall, two values
    std::ifstream md(dir / "table.md");
    std::stringstream table;
    table << md.rdbuf();
    EXPECT_NE(table.str().find("| E_avg_pol (lx) | E_min_pol (lx) |"), std::string::npos);
    EXPECT_EQ(table.str().find("workplane/0/0"), std::string::npos);  // no grid points
    EXPECT_TRUE(fs::exists(dir / "sweep.png")) << r.output;
  }
  // The second sweep's values hold commas: quoted in the CSV.
  std::ifstream csv(dir / "sweep.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("lights.0.position,\"[1.7, 2.0, 2.5]\",point,desk"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepCommand, AFailingPlotKeepsTheTables) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_sweep_noplot";
  fs::remove_all(dir);
  // A "python" that always fails stands for a broken plotting tool.
  setenv("STOKESLUX_PYTHON", "/bin/false", 1);
  const auto r = run_stokeslux("sweep " + kExample +
                               " --param materials.wall.specular_fraction=0,1 --histories 500 "
                               "--out " +
                               dir.string());
  unsetenv("STOKESLUX_PYTHON");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("plot_sweep.py failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("are written to"), std::string::npos) << r.output;
  for (const char* f : {"table.md", "sweep.csv", "sweep.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
}

TEST(SweepCommand, ABadValueStopsEverythingBeforeAnyRun) {
  const fs::path dir = fs::temp_directory_path() / "stokeslux_sweep_bad";
  fs::remove_all(dir);
  const auto r = run_stokeslux(
      "sweep " + kExample + " --param materials.wall.specular_fraction=0,2 --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--param materials.wall.specular_fraction=2"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir));
  // The values are checked on every core: the first bad one is named, whichever ends first.
  std::string many = "0";
  for (int i = 0; i < 40; ++i)
    many += i == 17 ? ",3" : i == 30 ? ",5" : ",0.5";
  const auto first =
      run_stokeslux("sweep " + kExample + " --param materials.wall.specular_fraction=" + many +
                    " --threads 2 --out " + dir.string());
  EXPECT_EQ(first.status, 2) << first.output;
  EXPECT_NE(first.output.find("specular_fraction=3: "), std::string::npos) << first.output;
  EXPECT_EQ(first.output.find("=5"), std::string::npos) << first.output;
  EXPECT_FALSE(fs::exists(dir));
  const auto m = run_stokeslux("sweep " + kExample + " --param nokey --out " + dir.string());
  EXPECT_EQ(m.status, 2) << m.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SweepCommand, AnUnwritableFolderIsRefusedBeforeTheFirstValue) {
  // /proc takes no new files, for root too: the check makes one rather than ask access().
  const auto r = run_stokeslux("sweep " + kExample +
                               " --param materials.wall.specular_fraction=0,1 --histories 1000 "
                               "--out /proc/stokeslux_sweep_test");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--out /proc/stokeslux_sweep_test: cannot write: folder /proc"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("histories"), std::string::npos) << r.output;
}

}  // namespace
