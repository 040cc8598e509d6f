// `stokeslux run` end to end.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include <sstream>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using stokeslux::testing::run_stokeslux;

const std::string kExample = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room.yaml";

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("stokeslux_run_test_" + name);
}

// `run` of the office example (a grid: its pictures are drawn) into a fresh folder `dir`,
// with STOKESLUX_PYTHON a shell script `script` written there as `name`.
stokeslux::testing::CommandResult run_office_with_python(const fs::path& dir,
                                                         const std::string& name,
                                                         const std::string& script, int histories) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path python = dir / name;
  std::ofstream(python) << script;
  fs::permissions(python, fs::perms::owner_all);
  setenv("STOKESLUX_PYTHON", python.c_str(), 1);
  const std::string office = std::string(STOKESLUX_SOURCE_DIR) + "/examples/office/office.yaml";
  const auto r = run_stokeslux("run " + office + " --histories " + std::to_string(histories) +
                               " -q --out " + (dir / "office.json").string());
  unsetenv("STOKESLUX_PYTHON");
  return r;
}

TEST(RunCommand, PrintsTheTableAndWritesTheResultsJson) {
  const fs::path out = temp_path("ok.json");
  fs::remove(out);
  const auto r =
      run_stokeslux("run " + kExample + " --histories 20000 --threads 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("E_pol (lx)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("P22"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" ± "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("histories/s"), std::string::npos) << r.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["histories"], 20000);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["estimator"], "complete");
  EXPECT_TRUE(j["detectors"][0].contains("E_pol_local"));
  EXPECT_TRUE(j["detectors"][0].contains("missed_by_local"));
  ASSERT_EQ(j["detectors"].size(), 9u);
  for (const char* key : {"name", "position", "normal", "E_pol", "E_pol_err", "E_scalar",
                          "E_scalar_err", "dE", "dE_err", "E_direct"})
    EXPECT_TRUE(j["detectors"][0].contains(key)) << key;
  EXPECT_GT(j["seconds"].get<double>(), 0);
  fs::remove(out);
}

// estimator: auto: the JSON names the estimator it picked and what each pilot measured,
// the console's summary line says so, and the numbers are a run naming that estimator.
TEST(RunCommand, EstimatorAutoSaysWhatItPickedAndRunsIt) {
  const fs::path out = temp_path("auto.json"), named = temp_path("named.json");
  const auto r = run_stokeslux("run " + kExample +
                               " --histories 8192 --threads 2 --set simulation.estimator=auto "
                               "--out " +
                               out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("estimator auto picked it"), std::string::npos) << r.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  const std::string picked = j["estimator_choice"]["picked"];
  EXPECT_EQ(j["estimator"], picked);
  ASSERT_EQ(j["estimator_choice"]["pilots"].size(), 2u);  // complete, backward: specular walls
  for (const auto& p : j["estimator_choice"]["pilots"]) {
    EXPECT_EQ(p["histories"], 256);
    EXPECT_GT(p["rms_rel_error"].get<double>(), 0);
    EXPECT_GT(p["seconds_to_1_percent"].get<double>(), 0);
  }
  const auto n = run_stokeslux("run " + kExample + " --histories 8192 --threads 2 --set " +
                               "simulation.estimator=" + picked + " -q --out " + named.string());
  ASSERT_EQ(n.status, 0) << n.output;
  std::ifstream in2(named);
  const nlohmann::json k = nlohmann::json::parse(in2);
  EXPECT_FALSE(k.contains("estimator_choice"));
  for (std::size_t d = 0; d < j["detectors"].size(); ++d) {
    EXPECT_EQ(j["detectors"][d]["E_pol"], k["detectors"][d]["E_pol"]) << d;
    EXPECT_EQ(j["detectors"][d]["E_pol_err"], k["detectors"][d]["E_pol_err"]) << d;
  }
  fs::remove(out);
  fs::remove(named);
}

TEST(RunCommand, StopsAtATargetRelativeErrorAndReportsFiguresOfMerit) {
  const fs::path out = temp_path("target.json");
  const auto r = run_stokeslux("run " + kExample +
                               " --set simulation.target_rel_error=0.01 --set "
                               "simulation.estimator=local --out " +
                               out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("stopped at the target relative error 1 %"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("FOM (1/s)"), std::string::npos) << r.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["stop_reason"], "target_rel_error");
  for (const auto& d : j["detectors"]) {
    EXPECT_LT(d["R"].get<double>(), 0.01);
    EXPECT_GT(d["FOM"].get<double>(), 0);
  }
  fs::remove(out);
}

TEST(RunCommand, OfficeExampleWritesGridPictures) {
  const fs::path out = temp_path("office.json");
  const std::string office = std::string(STOKESLUX_SOURCE_DIR) + "/examples/office/office.yaml";
  const auto r = run_stokeslux("run " + office + " --histories 3000 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("grid workplane (18 x 14 points)"), std::string::npos) << r.output;
  // A closed mesh: no warning about the scene (3000 histories may leave dE's checks failed).
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    if (line.find("warning") != std::string::npos) {
      EXPECT_NE(line.find("fails its checks"), std::string::npos) << line;
    }
  const std::string stem = (out.parent_path() / out.stem()).string();
  for (const char* picture :
       {"_workplane_E_pol.png", "_workplane_E_scalar.png", "_workplane_rel_diff.png"}) {
    EXPECT_TRUE(fs::exists(stem + picture)) << picture;
    EXPECT_GT(fs::file_size(stem + picture), 20000u) << picture;
    fs::remove(stem + picture);
  }
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["grids"].size(), 1u);
  EXPECT_GT(j["grids"][0]["U0_pol"].get<double>(), 0.2);
  EXPECT_EQ(j["detectors"].size(), 18u * 14 + 2);
  // The grid's table: a row per point in room coordinates, with the JSON's values.
  std::ifstream csv(stem + "_workplane.csv");
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');)
      cells.push_back(c);
    if (header.empty())
      header = cells;
    else
      rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 18u * 14);
  ASSERT_GE(header.size(), 9u);
  EXPECT_EQ(header[2], "x");
  EXPECT_EQ(header[5], "E_pol");
  const std::size_t first = j["grids"][0]["first_detector"].get<std::size_t>();
  for (std::size_t k : {std::size_t(0), std::size_t(17), rows.size() - 1}) {
    const nlohmann::json& d = j["detectors"][first + k];
    EXPECT_NEAR(std::stod(rows[k][2]), d["position"][0].get<double>(), 1e-9);
    EXPECT_NEAR(std::stod(rows[k][3]), d["position"][1].get<double>(), 1e-9);
    EXPECT_NEAR(std::stod(rows[k][5]), d["E_pol"].get<double>(), 1e-6 * d["E_pol"].get<double>());
  }
  fs::remove(stem + "_workplane.csv");
  fs::remove(out);
}

// A plot that fails leaves the results (JSON, grid tables) and no picture at all: not the
// pictures drawn before it failed, nor the staging folder they were drawn in.
TEST(RunCommand, GridPicturesAppearAllOrNone) {
  const fs::path dir = temp_path("pictures_all_or_none");
  // A "python" that draws every picture and then fails.
  const auto r = run_office_with_python(dir, "python_then_fail.sh",
                                        "#!/bin/sh\n/usr/bin/python3 \"$@\"\nexit 1\n", 2000);
  EXPECT_EQ(r.status, 1) << r.output;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  const std::vector<std::string> expected = {"office.csv", "office.json", "office_workplane.csv",
                                             "python_then_fail.sh"};
  EXPECT_EQ(left, expected) << r.output;
  fs::remove_all(dir);
}

TEST(RunCommand, SetOverridesAndSeedChangeTheRun) {
  const auto r = run_stokeslux("run " + kExample +
                               " --histories 5000 --seed 9 --set simulation.polarization=off");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("polarization off, seed 9"), std::string::npos) << r.output;
}

TEST(RunCommand, BadInputExitsTwoAndLeavesNoOutputFile) {
  const fs::path out = temp_path("bad.json");
  fs::remove(out);
  const struct {
    std::string args, message;
  } cases[] = {
      {"run /nonexistent.yaml", "/nonexistent.yaml: cannot read"},
      {"run " + kExample + " --set materials.wall.ior=-1", "--set materials.wall.ior=-1"},
      {"run " + kExample + " --set simulation.estimator=exact", "unknown value 'exact'"},
      {"run " + kExample + " --set nonsense", "expected KEY=VALUE"},
      {"run " + kExample + " --histories 0", "--histories"},
      {"run " + kExample + " --seed -1", "--seed: must be a whole number from 0 to 2^53, got '-1'"},
      {"run " + kExample + " --seed 2x", "got '2x'"},
  };
  for (const auto& c : cases) {
    const auto r = run_stokeslux(c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  const auto r = run_stokeslux("run " + kExample + " --out /nonexistent/dir/r.json");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  // A folder, or the scene itself, as --out: refused before the run.
  const auto dir =
      run_stokeslux("run " + kExample + " --out " + fs::temp_directory_path().string());
  EXPECT_EQ(dir.status, 2) << dir.output;
  EXPECT_NE(dir.output.find("it is a folder"), std::string::npos) << dir.output;
  EXPECT_EQ(dir.output.find("histories in"), std::string::npos) << dir.output;
  const fs::path scene = temp_path("self.yaml");
  fs::copy_file(kExample, scene, fs::copy_options::overwrite_existing);
  const auto size = fs::file_size(scene);
  const auto self = run_stokeslux("run " + scene.string() + " --out " + scene.string());
  EXPECT_EQ(self.status, 2) << self.output;
  EXPECT_NE(self.output.find("over an input"), std::string::npos) << self.output;
  EXPECT_EQ(fs::file_size(scene), size);
}

TEST(RunCommand, ErrorsInTheFileNameLineAndColumn) {
  const fs::path scene = temp_path("broken.yaml");
  std::ifstream in(kExample);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("radius: 0.05"), 12, "radius: -0.05");
  std::ofstream(scene) << text;
  const auto r = run_stokeslux("run " + scene.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(scene.string() + ":12:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lights.0.radius: must be positive"), std::string::npos) << r.output;
  fs::remove(scene);
}

TEST(RunCommand, ReplayHistoryPrintsItsPathAndScores) {
  const auto r = run_stokeslux("run " + kExample + " --replay-history 5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("emitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("collision"), std::string::npos);
  EXPECT_NE(r.output.find("material wall"), std::string::npos);
  EXPECT_NE(r.output.find("P11: E_pol"), std::string::npos);
  EXPECT_EQ(r.output.find("histories in"), std::string::npos);  // no run after it
}

TEST(RunCommand, MessagesSayWhatIsWrong) {
  const std::string scene = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room.yaml";
  const auto zero = run_stokeslux("run " + scene + " --histories 0");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.output.find("--histories: must be a whole number from 1 to 2^53, got '0'"),
            std::string::npos)
      << zero.output;
  // A missing file: the path given, the path it resolved to, and the system's reason.
  const auto missing = run_stokeslux("run no_such_dir/scene.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("no_such_dir/scene.yaml: cannot read the scene file (/"),
            std::string::npos)
      << missing.output;
  EXPECT_NE(missing.output.find("No such file or directory"), std::string::npos) << missing.output;
  const auto directory = run_stokeslux("run " + std::string(STOKESLUX_SOURCE_DIR));
  EXPECT_NE(directory.output.find("it is a directory"), std::string::npos) << directory.output;
}

// The table fits 120 characters by default and says what it left out; --columns picks
// the columns; --quiet prints nothing but warnings.
TEST(RunCommand, TableColumnsAndQuiet) {
  const std::string scene = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room.yaml";
  const auto r = run_stokeslux("run " + scene + " --histories 2000");
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream lines(r.output);
  bool table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("detector ", 0) == 0) table = true;
    if (table && line.rfind("P", 0) == 0) {
      std::size_t chars = 0;  // characters, not bytes: "±" is one
      for (char c : line)
        chars += (c & 0xC0) != 0x80;
      EXPECT_LE(chars, 120u) << line;
    }
  }
  EXPECT_TRUE(table) << r.output;
  EXPECT_NE(r.output.find("not shown, to fit 120 characters: E_pol_local"), std::string::npos)
      << r.output;
  const auto picked = run_stokeslux("run " + scene + " --histories 2000 --columns rel_diff,R");
  ASSERT_EQ(picked.status, 0) << picked.output;
  EXPECT_NE(picked.output.find("detector  dE / E_scalar (%)  R (%)\n"), std::string::npos)
      << picked.output;
  const auto bad = run_stokeslux("run " + scene + " --histories 2000 --columns E_bogus");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--columns: no column 'E_bogus'"), std::string::npos) << bad.output;
  const auto quiet = run_stokeslux("run " + scene + " --histories 2000 --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("E_pol (lx)"), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find("histories in"), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find("% 2000"), std::string::npos) << quiet.output;  // no progress
}

}  // namespace

namespace {

// The maintenance factor applies to electric lights: a scene lit by daylight alone says its
// values are as they are (and the JSON "as new"), one with a luminaire as well that the
// electric light is maintained and daylight is not; a sweep over the factor gives each row
// its own in its header, not the first run's.
TEST(RunCommand, MaintenanceFactorTextIsTrueForDaylight) {
  const fs::path scene = temp_path("sky_only.yaml");
  std::ofstream(scene) << R"(
materials: {floor: {type: lambert, reflectance: 0.3}}
surfaces: [{type: rect, center: [0, 0, 0], u: [2, 0, 0], v: [0, 2, 0], material: floor}]
lights: [{type: sky, model: uniform, diffuse_horizontal_illuminance: 10000}]
detectors: [{name: d, position: [0, 0, 0.5], normal: [0, 0, 1]}]
simulation: {histories: 2000, maintenance_factor: 0.8}
)";
  const fs::path json = temp_path("sky_only.json");
  const auto r = run_stokeslux("run " + scene.string() + " --out " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("values as they are: the maintenance factor 0.8 applies to electric "
                          "lights, and this scene's light is daylight only"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("applied to every light's flux"), std::string::npos);
  std::ifstream in(json);
  EXPECT_EQ(nlohmann::json::parse(in)["units"]["values"], "as new");
  const auto both = run_stokeslux(
      "run " + scene.string() + " --quiet --out " + json.string() +
      " --set 'lights=[{type: sky, model: uniform, diffuse_horizontal_illuminance: 10000}, "
      "{type: point, position: [0, 0, 2], flux: 1000}]' --columns E_pol");
  ASSERT_EQ(both.status, 0) << both.output;
  std::ifstream again(json);
  EXPECT_EQ(nlohmann::json::parse(again)["units"]["values"], "maintained");
  const auto table = run_stokeslux(
      "run " + scene.string() +
      " --set 'lights=[{type: sky, model: uniform, diffuse_horizontal_illuminance: 10000}, "
      "{type: point, position: [0, 0, 2], flux: 1000}]'");
  EXPECT_NE(table.output.find("maintained values (maintenance factor 0.8 applied to every "
                              "electric light's flux; daylight is not maintained)"),
            std::string::npos)
      << table.output;
  const fs::path dir = temp_path("mf_sweep");
  fs::remove_all(dir);
  const auto sweep = run_stokeslux(
      "sweep " + scene.string() + " --out " + dir.string() +
      " --param simulation.maintenance_factor=0.6,0.9 --set 'lights=[{type: point, position: "
      "[0, 0, 2], flux: 1000}]'");
  ASSERT_EQ(sweep.status, 0) << sweep.output;
  std::ifstream md(dir / "table.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("maintained values (each row's maintenance factor, every light)"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("maintenance factor 0.6)"), std::string::npos) << text;
}

}  // namespace

namespace {

// A resumed run asked for fewer histories than its checkpoint holds says so, and reports
// the checkpoint's.
TEST(RunCommand, ResumingWithFewerHistoriesThanTheCheckpointSaysSo) {
  const fs::path ck = temp_path("fewer.ckpt"), out = temp_path("fewer.json");
  fs::remove(ck);
  const auto first = run_stokeslux("run " + kExample + " --histories 4096 --quiet --checkpoint " +
                                   ck.string() + " --out " + out.string());
  ASSERT_EQ(first.status, 0) << first.output;
  const auto again = run_stokeslux("run " + kExample + " --histories 1024 --quiet --resume " +
                                   ck.string() + " --out " + out.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("the checkpoint holds 4096 histories, more than the 1024 asked "
                              "for; the results are those of its 4096"),
            std::string::npos)
      << again.output;
  std::ifstream in(out);
  EXPECT_EQ(nlohmann::json::parse(in)["histories"], 4096);
  fs::remove(ck);
}

}  // namespace

namespace {

// Outputs never overwrite inputs: a scene named r.csv with --out r.json (the table would be
// written over it), a grid table over a mesh of its name, a sweep's sweep.json over the
// scene; each refused before the run (exit 2), the input intact, nothing written.
TEST(RunCommand, OutputsNeverOverwriteInputs) {
  const fs::path dir = temp_path("clash");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream example(kExample);
  const std::string text((std::istreambuf_iterator<char>(example)),
                         std::istreambuf_iterator<char>());
  std::ofstream(dir / "r.csv") << text;
  const auto table = run_stokeslux("run " + (dir / "r.csv").string() + " --histories 1000 --out " +
                                   (dir / "r.json").string());
  EXPECT_EQ(table.status, 2) << table.output;
  EXPECT_NE(table.output.find((dir / "r.csv").string() +
                              ": cannot write the results over an input of the run"),
            std::string::npos)
      << table.output;
  EXPECT_FALSE(fs::exists(dir / "r.json"));
  std::ifstream kept(dir / "r.csv");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>()),
            text);
  // A mesh named like a grid's table: OUT_GRID.csv.
  std::ofstream(dir / "o_floor.csv") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "mesh.yaml")
      << "surfaces: [{type: mesh, file: o_floor.csv, material: m}]\n"
         "materials: {m: {type: lambert, reflectance: 0.5}}\n"
         "lights: [{type: point, position: [0.2, 0.2, 1], flux: 100}]\n"
         "detectors: [{type: grid, name: floor, corner: [0, 0, 0.5], u: [1, 0, 0], v: [0, 1, 0], "
         "nx: 2, ny: 2}]\n";
  const auto grid = run_stokeslux("run " + (dir / "mesh.yaml").string() +
                                  " --histories 1000 --out " + (dir / "o.json").string());
  EXPECT_EQ(grid.status, 2) << grid.output;
  EXPECT_NE(grid.output.find("o_floor.csv: cannot write the results over an input"),
            std::string::npos)
      << grid.output;
  // A sweep whose folder holds its scene under one of the sweep's names.
  std::ofstream(dir / "sweep.json") << text;
  const auto sweep = run_stokeslux("sweep " + (dir / "sweep.json").string() +
                                   " --param materials.wall.specular_fraction=0,1 --histories "
                                   "1000 --out " +
                                   dir.string());
  EXPECT_EQ(sweep.status, 2) << sweep.output;
  EXPECT_FALSE(fs::exists(dir / "table.md"));
  fs::remove_all(dir);
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RunCommand, OutputsThatCannotBePublishedAreRefusedBeforeTheRun) {
  const fs::path dir = temp_path("unpublishable");
  fs::remove_all(dir);
  fs::create_directories(dir / "r.csv");
  // The table's name is a folder: refused before a history runs, nothing written.
  const auto folder =
      run_stokeslux("run " + kExample + " --histories 1000 --out " + (dir / "r.json").string());
  EXPECT_EQ(folder.status, 2) << folder.output;
  EXPECT_NE(folder.output.find((dir / "r.csv").string() + ": cannot write: it is a folder"),
            std::string::npos)
      << folder.output;
  EXPECT_EQ(folder.output.find("histories in"), std::string::npos) << folder.output;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"r.csv"});
  // A 255-character name is legal (the temporary names are short); a grid's table named
  // after it would be longer than the file system allows: refused before the run.
  const std::string stem(250, 'n');
  const auto longest = run_stokeslux("run " + kExample + " --histories 1000 -q --out " +
                                     (dir / (stem + ".json")).string());
  EXPECT_EQ(longest.status, 0) << longest.output;
  EXPECT_TRUE(fs::exists(dir / (stem + ".json")));
  EXPECT_TRUE(fs::exists(dir / (stem + ".csv")));
  const std::string office = std::string(STOKESLUX_SOURCE_DIR) + "/examples/office/office.yaml";
  const auto grid = run_stokeslux("run " + office + " --histories 1000 -q --out " +
                                  (dir / (std::string(250, 'g') + ".json")).string());
  EXPECT_EQ(grid.status, 2) << grid.output;
  EXPECT_NE(grid.output.find("more than the 255 its folder allows"), std::string::npos)
      << grid.output;
  EXPECT_EQ(entries(dir).size(), 3u);
  fs::remove_all(dir);
}

TEST(RunCommand, ASignalWhileWritingPublishesNothing) {
  const fs::path dir = temp_path("signal_writing");
  // A "python" that sends SIGTERM to stokeslux while the grid's pictures are drawn.
  const auto r = run_office_with_python(dir, "term_parent.sh",
                                        "#!/bin/sh\nkill -TERM $PPID\nexec sleep 20\n", 1000);
  EXPECT_EQ(r.status, 143) << r.output;
  EXPECT_NE(r.output.find("nothing written"), std::string::npos) << r.output;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"term_parent.sh"}) << r.output;
  fs::remove_all(dir);
}

TEST(RunCommand, ThreadsThatCannotStartAreRefusedNotFatal) {
#ifdef STOKESLUX_SANITIZED_TESTS
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the cap leaves";
#else
  // Under a 4 GB address-space cap 1,000 threads' stacks do not fit: libgomp would end the
  // process with exit 1; the run refuses it first, naming how many can start.
  const std::string cmd = "sh -c 'ulimit -v 4000000 && exec " + std::string(STOKESLUX_EXE) +
                          " run " + kExample + " --histories 1000 -q --threads 1000' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe.get()))
    out.append(buf, n);
  const int raw = pclose(pipe.release());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2) << out;
  EXPECT_NE(out.find("1000 worker threads cannot start here: only "), std::string::npos) << out;
#endif
}

TEST(RunCommand, LinksAtTheOutputsAreReplacedNotWrittenThrough) {
  // A link planted where the results and the checkpoint go (a shared folder): the files
  // it names keep their contents; the run's files replace the links.
  const fs::path dir = temp_path("links");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "victim") << "precious";
  for (const char* name : {"r.json", "r.csv", "run.ckpt"})
    fs::create_symlink(dir / "victim", dir / name);
  const auto r =
      run_stokeslux("run " + kExample + " --histories 1000 -q --out " + (dir / "r.json").string() +
                    " --checkpoint " + (dir / "run.ckpt").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream victim(dir / "victim");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(victim)), std::istreambuf_iterator<char>()),
            "precious");
  for (const char* name : {"r.json", "r.csv", "run.ckpt"}) {
    EXPECT_FALSE(fs::is_symlink(dir / name)) << name;
    EXPECT_GT(fs::file_size(dir / name), 8u) << name;
  }
  // Nothing but the outputs: no temporary file or staging folder is left.
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"r.csv", "r.json", "run.ckpt", "victim"}));
  fs::remove_all(dir);
}

TEST(RunCommand, ASecondSignalWhilePlottingQuitsAndTheNextRunCleansUp) {
  const fs::path dir = temp_path("second_signal");
  // A "python" that sends Ctrl-C twice while the pictures are drawn: the second quits at
  // once (exit 130), leaving its staging folder, which the next run into the folder removes.
  const auto r = run_office_with_python(
      dir, "int_twice.sh",
      "#!/bin/sh\nkill -INT $PPID\nsleep 0.3\nkill -INT $PPID\nexec sleep 5 >/dev/null 2>&1\n",
      1000);
  EXPECT_EQ(r.status, 130) << r.output;
  std::vector<std::string> left = entries(dir);
  EXPECT_EQ(std::count_if(left.begin(), left.end(),
                          [](const std::string& n) { return n.rfind("office", 0) == 0; }),
            0)
      << r.output;
  const auto next =
      run_stokeslux("run " + kExample + " --histories 1000 -q --out " + (dir / "r.json").string());
  EXPECT_EQ(next.status, 0) << next.output;
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"int_twice.sh", "r.csv", "r.json"}));
  fs::remove_all(dir);
}

TEST(RunCommand, TheCheckpointResumedFromIsAnInputOfTheResults) {
  const fs::path dir = temp_path("resume_clash");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto first = run_stokeslux("run " + kExample + " --histories 1024 -q --checkpoint " +
                                   (dir / "r.csv").string());
  ASSERT_EQ(first.status, 0) << first.output;
  const auto size = fs::file_size(dir / "r.csv");
  // --out r.json writes the table r.csv: the checkpoint it resumes from.
  const auto again = run_stokeslux(
      "run " + kExample + " --histories 2048 -q --resume " + (dir / "r.csv").string() +
      " --checkpoint " + (dir / "next.ckpt").string() + " --out " + (dir / "r.json").string());
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("r.csv: cannot write the results over an input"), std::string::npos)
      << again.output;
  EXPECT_EQ(fs::file_size(dir / "r.csv"), size);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"r.csv"});
  fs::remove_all(dir);
}

}  // namespace
