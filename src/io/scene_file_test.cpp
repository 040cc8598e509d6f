// Scene files: the happy path, and every kind of bad input reported with file, line and
// column.

#include "io/scene_file.h"

#include "io/input_error.h"
#include "io/obj_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace stokeslux {
namespace {

const char* kGood = R"(materials:
  wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}
  glass: {type: fresnel, ior: "0.96+6.69i"}
  paint: {type: lambert, reflectance: 0.7}
  chrome: {type: mirror, reflectance: 0.5}
  satin: {type: mix, specular: mirror, specular_fraction: 0.3, specular_reflectance: 0.9, diffuse_reflectance: 0.4}
surfaces:
  - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}
  - {type: rect, center: [0.5, 0.5, 0.3], u: [0.2, 0, 0], v: [0, 0.1, 0], material: glass}
  - {type: disc, center: [0.2, 0.2, 0.5], normal: [0, 0, 1], radius: 0.1, material: paint}
  - {type: sphere, center: [0.5, 0.5, 0.5], radius: 0.1, material: chrome, facing: outward}
lights:
  - {type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}
detectors:
  - {name: centre, position: [0.5, 0.5, 0], normal: [0, 0, 1]}
  - {position: [0.25, 0.5, 0], normal: [0, 0, 2]}
simulation:
  histories: 1e5
  seed: 3
  polarization: on
  estimator: local
  roulette_threshold: 0.2
  roulette_depth: 2
  max_bounces: 50
  target_rel_error: 0.01
  time_limit: 30
)";

TEST(SceneFile, ReadsEveryShapeMaterialLightAndDetector) {
  const SceneFile f = load_scene_text(kGood, "good.yaml");
  EXPECT_EQ(f.scene.materials.size(), 5u);
  EXPECT_EQ(f.scene.material_names[1], "glass");
  EXPECT_EQ(std::get<SpecularLobe>(f.scene.materials[1].lobes[0]).ior, Complex(0.96, 6.69));
  const auto& satin = std::get<SpecularLobe>(f.scene.materials[4].lobes[0]);
  EXPECT_EQ(satin.model, SpecularLobe::Model::mirror);
  EXPECT_EQ(satin.reflectance, 0.9);
  // 6 box faces, rect, disc, sphere, and the light's body.
  ASSERT_EQ(f.scene.primitives.size(), 10u);
  EXPECT_EQ(f.scene.primitives[9].light, 0);
  EXPECT_EQ(f.scene.primitives[9].material, -1);
  EXPECT_EQ(f.scene.detectors[1].name, "P1");
  EXPECT_EQ(f.scene.detectors[1].normal.z, 1);  // normalized
  EXPECT_EQ(f.settings.histories, 100000u);
  EXPECT_EQ(f.settings.seed, 3u);
  EXPECT_TRUE(f.settings.transport.polarized);
  EXPECT_FALSE(f.settings.transport.scalar);
  EXPECT_EQ(f.settings.transport.roulette_threshold, 0.2);
  EXPECT_EQ(f.settings.transport.roulette_depth, 2);
  EXPECT_EQ(f.settings.transport.max_bounces, 50);
  EXPECT_EQ(f.settings.target_rel_error, 0.01);
  EXPECT_EQ(f.settings.time_limit, 30);
  EXPECT_EQ(f.settings.max_histories(), 100000u);  // histories given: the cap
}

// A light above the ceiling of a closed room shines on the ceiling's back: warned (89 %:
// the rest passes beside the room, some 68 degrees and more from the nadir). The
// paper room's disc, 0.1 mm below its ceiling but facing down, is not.
// With no estimator key a run uses `complete`; `local`, the paper's method, says once which
// materials' light it misses (light whose last reflection is specular) and which estimator
// finds it; a scene without specular surfaces gets no such word.
TEST(SceneFile, TheDefaultEstimatorIsCompleteAndLocalSaysWhatItMisses) {
  const char* text = R"(
materials:
  wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}
  paint: {type: lambert, reflectance: 0.7}
  unused: {type: fresnel, ior: 1.5}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors: [{name: centre, position: [0.5, 0.5, 0], normal: [0, 0, 1]}]
)";
  const SceneFile f = load_scene_text(text, "room.yaml");
  EXPECT_EQ(f.settings.estimator, EstimatorKind::complete);
  EXPECT_TRUE(f.warnings.empty());
  const SceneFile local = load_scene_text(text, "room.yaml", {{"simulation.estimator", "local"}});
  ASSERT_EQ(local.warnings.size(), 1u);
  EXPECT_EQ(local.warnings[0],
            "estimator local misses the light whose last reflection before a detector is "
            "specular (materials 'wall'): estimator complete (the default) or backward finds it");
  const SceneFile matte = load_scene_text(
      text, "room.yaml", {{"simulation.estimator", "local"}, {"surfaces.0.material", "paint"}});
  EXPECT_TRUE(matte.warnings.empty());
}

TEST(SceneFile, ALightWhoseFluxCannotLeaveIsWarnedOf) {
  const char* room = R"(materials: {wall: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights:
  - {type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}
  - {type: point, position: [0.5, 0.5, 0.5], flux: 100}
detectors: [{name: centre, position: [0.5, 0.5, 0], normal: [0, 0, 1]}]
)";
  const auto blocked = [](const SceneFile& f) {
    int n = 0;
    for (const std::string& w : f.warnings)
      n += w.find("stopped at once") != std::string::npos;
    return n;
  };
  EXPECT_EQ(blocked(load_scene_text(room, "room.yaml")), 0);
  const SceneFile above =
      load_scene_text(room, "room.yaml", {{"lights.0.center", "[0.5, 0.5, 1.2]"}});
  ASSERT_EQ(blocked(above), 1);
  bool named = false;
  for (const std::string& w : above.warnings)
    named = named || w.find("lights.0 (disc): 89 %") != std::string::npos;
  EXPECT_TRUE(named) << above.warnings.back();
  // A point light 5 mm under the ceiling: the quarter of its flux within 60 degrees of the
  // zenith hits it within 1 cm, not enough to warn.
  const SceneFile plate =
      load_scene_text(room, "room.yaml", {{"lights.1.position", "[0.5, 0.5, 0.995]"}});
  EXPECT_EQ(blocked(plate), 0);  // at most half: no warning
}

// materials: from_mtl builds a material per usemtl name from the MTL file: Kd's luminance
// for a Lambertian, Ks/Ns as glossy paint, d < 1 as a thin pane.
TEST(SceneFile, MaterialsFromTheMtlFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stokeslux_mtl";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "room.mtl") << "newmtl paint\nKd 0.8 0.6 0.4\n"
                                     "newmtl glass\nKd 0 0 0\nNi 1.52\nd 0.1\n"
                                     "newmtl gloss\nKd 0.5 0.5 0.5\nKs 0.3 0.3 0.3\nNs 200\n";
  std::ofstream(dir / "room.obj") << "mtllib room.mtl\nv 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\n"
                                     "v 0 0 3\nv 4 0 3\nv 4 4 3\nv 0 4 3\n"
                                     "usemtl paint\nf 1 2 3 4\nusemtl gloss\nf 5 8 7 6\n"
                                     "f 1 5 6 2\nf 2 6 7 3\nf 4 3 7 8\nusemtl glass\nf 1 4 8 5\n";
  std::ofstream(dir / "room.yaml")
      << "surfaces: [{type: mesh, file: room.obj, materials: from_mtl}]\n"
         "lights: [{type: point, position: [2, 2, 2.5], flux: 1000}]\n"
         "detectors: [{name: c, position: [2, 2, 0.8], normal: [0, 0, 1]}]\n";
  const SceneFile f = load_scene_file((dir / "room.yaml").string());
  ASSERT_EQ(f.scene.materials.size(), 3u);
  ASSERT_EQ(f.mtl_materials.size(), 3u);
  EXPECT_EQ(f.mtl_materials[0], "mtl:paint: lambert reflectance 0.628");
  EXPECT_EQ(f.mtl_materials[1],
            "mtl:gloss: coated_diffuse ior 1.5 roughness 0.0995 diffuse_reflectance 0.5");
  EXPECT_EQ(f.mtl_materials[2], "mtl:glass: thin_dielectric ior 1.52 (d 0.1)");
  EXPECT_TRUE(f.scene.materials[2].transmits());
  EXPECT_FALSE(f.scene.materials[0].transmits());
  std::filesystem::remove_all(dir);
}

// The message of the InputError that f() throws (a failure, and "", if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

// The triangle limit is the scene's, over all its meshes, and counts what faces make; a file
// of one endless line (a sparse gigabyte of NULs) is refused at its first megabyte.
TEST(SceneFile, MeshLimitsCountTrianglesOfAllMeshesAndRefuseEndlessLines) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "stokeslux_obj_limits";
  fs::create_directories(dir);
  std::ofstream(dir / "quads.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "f 1 2 3 4\nf 1 2 3 4\nf 1 2 3 4\n";
  const auto material = [](const std::string&, const std::string&, const MtlMaterial*) {
    return 0;
  };
  EXPECT_EQ(read_obj((dir / "quads.obj").string(), {}, material, 6).triangles.size(), 6u);
  const std::string over =
      input_error([&] { read_obj((dir / "quads.obj").string(), {}, material, 5); });
  EXPECT_NE(
      over.find("quads.obj:7: more than 5 triangles (the limit, over all the scene's meshes)"),
      std::string::npos)
      << over;
  const fs::path sparse = dir / "sparse.obj";
  std::ofstream(sparse).close();
  fs::resize_file(sparse, std::uintmax_t(1) << 30);
  const std::string endless = input_error([&] { read_obj(sparse.string(), {}, material); });
  EXPECT_NE(endless.find("sparse.obj:1: a line longer than 1048576 bytes"), std::string::npos)
      << endless;
  fs::remove_all(dir);
}

// A text read again (a sweep's next value) is checked once, but its errors still name the
// line and column: 2:21 is specular_fraction in `wall`, which `lambert` does not know.
TEST(SceneFile, ATextReadAgainKeepsItsLinesAndColumns) {
  const auto load = [] {
    load_scene_text(kGood, "good.yaml", {{"materials.wall.type", "lambert"}});
  };
  const std::string first = input_error(load), again = input_error(load);
  EXPECT_NE(first.find("good.yaml:2:21"), std::string::npos) << first;
  EXPECT_EQ(first, again);
}

// Files read whole are refused by their size before they are read: a sparse file of NULs
// takes no memory and no time.
TEST(SceneFile, FilesReadWholeAreRefusedByTheirSizeFirst) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "stokeslux_big_inputs";
  fs::create_directories(dir);
  const fs::path scene = dir / "big.yaml", ies = dir / "big.ies";
  for (const fs::path& p : {scene, ies}) {
    std::ofstream(p).close();
    fs::resize_file(p, std::uintmax_t(300) << 20);
  }
  const std::string big = input_error([&] { load_scene_file(scene.string()); });
  EXPECT_NE(big.find("300 MB, more than the 256 MB a scene file may have"), std::string::npos)
      << big;
  std::ofstream(dir / "room.yaml") << "lights: [{type: luminaire, file: big.ies, position: [0, 0, "
                                      "1]}]\ndetectors: [{name: p, position: [0, 0, 0], normal: "
                                      "[0, 0, 1]}]\n";
  const std::string table = input_error([&] { load_scene_file((dir / "room.yaml").string()); });
  EXPECT_NE(table.find("more than the 64 MB a photometric file may have"), std::string::npos)
      << table;
  fs::remove_all(dir);
}

TEST(SceneFile, InwardBoxFacesPointIntoTheBox) {
  const SceneFile f = load_scene_text(kGood, "good.yaml");
  const Vec3 centre{0.5, 0.5, 0.5};
  for (int i = 0; i < 6; ++i) {
    const Primitive& p = f.scene.primitives[i];
    EXPECT_GT(dot(centre - p.center, p.normal), 0) << i;
    EXPECT_FALSE(p.two_sided);
  }
  const SceneFile out = load_scene_text(kGood, "good.yaml", {{"surfaces.0.facing", "outward"}});
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(dot(centre - out.scene.primitives[i].center, out.scene.primitives[i].normal), 0);
}

TEST(SceneFile, OverridesReplaceAndCreateKeys) {
  const SceneFile f = load_scene_text(kGood, "good.yaml",
                                      {{"materials.wall.specular_fraction", "0.2"},
                                       {"surfaces.2.radius", "0.3"},
                                       {"simulation.estimator", "local"},
                                       {"lights.0.flux", "500"}});
  EXPECT_EQ(f.scene.materials[0].share[0], 0.2);
  EXPECT_EQ(f.scene.primitives[7].radius, 0.3);
  EXPECT_EQ(f.scene.lights[0].flux, 500);
  const SceneFile g = load_scene_text(
      "lights: [{type: disc, center: [0,0,1], normal: [0,0,-1], radius: 0.1, flux: 1}]\n"
      "detectors: [{position: [0,0,0], normal: [0,0,1]}]\n",
      "tiny.yaml", {{"simulation.histories", "42"}});
  EXPECT_EQ(g.settings.histories, 42u);
}

struct BadCase {
  const char* what;
  std::vector<Override> overrides;
  const char* location;  // expected at the start of the message
  const char* message;   // expected somewhere in it
};

// Each case's overrides make `text` fail with a message that starts at c.location and
// contains c.message.
template <std::size_t N>
void expect_bad_cases(const char* text, const char* name, const BadCase (&cases)[N]) {
  for (const BadCase& c : cases) {
    try {
      load_scene_text(text, name, c.overrides);
      ADD_FAILURE() << c.what << ": no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(c.location, 0), 0u) << c.what << ": " << m;
      EXPECT_NE(m.find(c.message), std::string::npos) << c.what << ": " << m;
    }
  }
}

TEST(SceneFile, SpecularSplitIsAutoOrAPassCount) {
  EXPECT_EQ(load_scene_text(kGood, "good.yaml").settings.transport.specular_split, 0);
  EXPECT_EQ(load_scene_text(kGood, "good.yaml", {{"simulation.specular_split", "auto"}})
                .settings.transport.specular_split,
            0);
  EXPECT_EQ(load_scene_text(kGood, "good.yaml", {{"simulation.specular_split", "0.25"}})
                .settings.transport.specular_split,
            0.25);
}

TEST(SceneFile, EveryBadInputNamesFileLineAndColumn) {
  const BadCase cases[] = {
      {"unknown key",
       {{"materials.wall.colour", "red"}},
       "--set materials.wall.colour=red",
       "unknown key 'colour'"},
      {"unknown material type",
       {{"materials.paint.type", "velvet"}},
       "--set materials.paint.type=velvet",
       "unknown value 'velvet'"},
      {"unknown surface type",
       {{"surfaces.1.type", "cone"}},
       "--set surfaces.1.type=cone",
       "unknown value 'cone'"},
      {"wrong type",
       {{"surfaces.2.radius", "big"}},
       "--set surfaces.2.radius=big",
       "expected a number"},
      {"wrong shape",
       {{"surfaces.2.center", "[1, 2]"}},
       "--set surfaces.2.center=[1, 2]",
       "three numbers"},
      {"non-finite", {{"lights.0.flux", ".nan"}}, "--set lights.0.flux=.nan", "finite"},
      {"negative radius",
       {{"surfaces.2.radius", "-0.1"}},
       "--set surfaces.2.radius=-0.1",
       "positive"},
      {"zero normal",
       {{"detectors.0.normal", "[0, 0, 0]"}},
       "--set detectors.0.normal=[0, 0, 0]",
       "zero vector"},
      {"unknown material",
       {{"surfaces.1.material", "gold"}},
       "--set surfaces.1.material=gold",
       "unknown material 'gold'"},
      {"reflectance above 1",
       {{"materials.paint.reflectance", "1.5"}},
       "--set materials.paint.reflectance=1.5",
       "[0, 1]"},
      {"bad ior", {{"materials.glass.ior", "1.5+"}}, "--set materials.glass.ior=1.5+", "malformed"},
      {"fractional histories",
       {{"simulation.histories", "10.5"}},
       "--set simulation.histories=10.5",
       "whole number"},
      {"zero histories",
       {{"simulation.histories", "0"}},
       "--set simulation.histories=0",
       "must be in"},
      {"bad polarization",
       {{"simulation.polarization", "maybe"}},
       "--set simulation.polarization=maybe",
       "on, off, both"},
      {"unknown estimator",
       {{"simulation.estimator", "exact"}},
       "--set simulation.estimator=exact",
       "local, complete, backward, direct"},
      {"split of zero",
       {{"simulation.specular_split", "0"}},
       "--set simulation.specular_split=0",
       "must be in"},
      {"split too large",
       {{"simulation.specular_split", "100"}},
       "--set simulation.specular_split=100",
       "must be in"},
      {"split not a number",
       {{"simulation.specular_split", "many"}},
       "--set simulation.specular_split=many",
       "expected a number"},
      {"chain depth too large",
       {{"simulation.specular_chain_depth", "9"}},
       "--set simulation.specular_chain_depth=9",
       "must be in"},
      {"out of range index",
       {{"surfaces.9.radius", "1"}},
       "--set surfaces.9.radius=1",
       "out of range"},
  };
  expect_bad_cases(kGood, "good.yaml", cases);
}

// Errors inside the file itself carry file:line:column (1-based).
void expect_error_at(const std::string& text, const std::string& location,
                     const std::string& message) {
  try {
    load_scene_text(text, "scene.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(location, 0), 0u) << m;
    EXPECT_NE(m.find(message), std::string::npos) << m;
  }
}

std::string with_line(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SceneFile, LineAndColumnOfErrorsInTheFile) {
  expect_error_at(with_line("radius: 0.1, material: paint", "radius: 0, material: paint"),
                  "scene.yaml:10:70:", "surfaces.2.radius: must be positive");
  expect_error_at(with_line("reflectance: 0.7", "reflectence: 0.7"),
                  "scene.yaml:4:26:", "unknown key 'reflectence'");
  expect_error_at(with_line("material: paint}", "material: pain}"),
                  "scene.yaml:10:85:", "unknown material 'pain'");
  expect_error_at(with_line("radius: 0.05, flux: 1000", "radius: 0.05"),
                  "scene.yaml:13:5:", "lights.0: missing key 'flux'");
  expect_error_at(with_line("max: [1, 1, 1]", "max: [1, 0, 1]"),
                  "scene.yaml:8:38:", "positive size");
  expect_error_at(with_line("normal: [0, 0, 2]", "normal: [0, 0, .inf]"),
                  "scene.yaml:16:47:", "finite");
  expect_error_at(with_line("histories: 1e5", "histories: many"),
                  "scene.yaml:18:14:", "expected a number");
  expect_error_at(with_line("u: [0.2, 0, 0]", "u: [0, 0, 0]"),
                  "scene.yaml:9:46:", "must not be zero");
  expect_error_at(with_line("facing: outward}", "facing: sideways}"),
                  "scene.yaml:11:84:", "inward, outward");
  expect_error_at(with_line("  chrome:", "  paint:"), "scene.yaml:5:3:", "duplicate material");
  expect_error_at("lights: [}\n", "scene.yaml:1:", "YAML syntax error");
  expect_error_at("- just\n- a list\n", "scene.yaml:1:1:", "must be a map");
  expect_error_at("detectors: []\nlights: []\n", "scene.yaml:2:9:", "at least one light");
  expect_error_at(with_line("lights:", "lamps:"), "scene.yaml:12:1:", "unknown key 'lamps'");
}

TEST(SceneFile, UnreadableFiles) {
  try {
    load_scene_file("/nonexistent/scene.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml: cannot read"),
              std::string::npos);
  }
  try {
    load_scene_file(std::filesystem::temp_directory_path().string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos);
  }
}

TEST(SceneFile, ReadsFromDisk) {
  const auto path = std::filesystem::temp_directory_path() / "stokeslux_scene_file_test.yaml";
  std::ofstream(path) << kGood;
  EXPECT_EQ(load_scene_file(path.string()).scene.detectors.size(), 2u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The materials of issue 10: each is read, and each bad value is a file:line:col error.
const char* kOptics = R"(materials:
  metal: {type: rough_fresnel, ior: aluminium, roughness: 0.3}
  pane: {type: thin_dielectric, ior: 1.52, absorptance: 0.02}
  glass: {type: dielectric, ior: 1.5, ior_outside: 1}
  film: {type: polarizer, axis: [1, 0, 0], transmittance: 0.9, extinction: 0.001}
  plate: {type: retarder, axis: [1, 1, 0], retardance: 90}
  paint: {type: coated_diffuse, ior: 1.5, roughness: 0, diffuse_reflectance: 0.6}
  satin: {type: mix, specular_fraction: 0.3, ior: gold, diffuse_reflectance: 0.5, roughness: 0.2}
surfaces:
  - {type: rect, center: [0, 0, 0.5], u: [1, 0, 0], v: [0, 1, 0], material: film}
  - {type: box, min: [-1, -1, 0], max: [1, 1, 0.2], material: glass, facing: outward}
lights:
  - {type: point, position: [0, 0, 1], flux: 1000}
detectors:
  - {name: d, position: [0, 0, 0], normal: [0, 0, 1]}
)";

TEST(SceneFile, ReadsTheMaterialsWherePolarizationMatters) {
  const SceneFile f = load_scene_text(kOptics, "optics.yaml");
  ASSERT_EQ(f.scene.materials.size(), 7u);
  EXPECT_EQ(std::get<GgxLobe>(f.scene.materials[0].lobes[0]).ior, Complex(1.02, 6.56));
  EXPECT_TRUE(f.scene.materials[1].has_null());
  EXPECT_TRUE(f.scene.materials[2].transmits());
  EXPECT_EQ(std::get<SheetLobe>(f.scene.materials[3].lobes[0]).extinction, 0.001);
  EXPECT_NEAR(std::get<SheetLobe>(f.scene.materials[4].lobes[0]).retardance, std::numbers::pi / 2,
              1e-15);
  EXPECT_EQ(f.scene.materials[5].count, 2);
  EXPECT_EQ(std::get<GgxLobe>(f.scene.materials[6].lobes[0]).ior, Complex(0.66, 2.53));
}

TEST(SceneFile, BadOpticalValuesNameFileLineAndColumn) {
  const BadCase cases[] = {
      {"unknown metal",
       {{"materials.metal.ior", "unobtainium"}},
       "--set materials.metal.ior",
       "unknown metal"},
      {"negative roughness",
       {{"materials.metal.roughness", "-0.1"}},
       "--set materials.metal",
       "roughness"},
      {"non-finite roughness",
       {{"materials.metal.roughness", ".inf"}},
       "--set materials.metal",
       "finite"},
      {"zero ior", {{"materials.glass.ior", "0"}}, "--set materials.glass.ior", "positive"},
      {"negative ior", {{"materials.pane.ior", "-1.5"}}, "--set materials.pane.ior", "positive"},
      {"complex dielectric",
       {{"materials.glass.ior", "1.5+0.1i"}},
       "--set materials.glass.ior",
       "real refractive index"},
      {"extinction above 1",
       {{"materials.film.extinction", "1.5"}},
       "--set materials.film",
       "extinction"},
      {"extinction below 0",
       {{"materials.film.extinction", "-0.5"}},
       "--set materials.film",
       "extinction"},
      {"axis along the normal",
       {{"materials.film.axis", "[0, 0, 1]"}},
       "--set materials.film.axis",
       "parallel to the normal"},
      {"absorptance 1",
       {{"materials.pane.absorptance", "1"}},
       "--set materials.pane",
       "absorptance"},
  };
  expect_bad_cases(kOptics, "optics.yaml", cases);
  // In the file: the position of the offending value.
  std::string text = kOptics;
  text.replace(text.find("ior: aluminium"), 14, "ior: bronze");
  try {
    load_scene_text(text, "optics.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("optics.yaml:2:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

TEST(SceneFile, CamerasAreCheckedWithTheirLines) {
  const std::string head =
      "lights: [{type: disc, center: [0, 0, 1], normal: [0, 0, -1], radius: 0.1, flux: 1}]\n"
      "detectors:\n";
  const SceneFile ok = load_scene_text(
      head +
          "  - {type: camera, name: v, position: [0, 0, 0], look_at: [0, 2, 0], fov: 90, "
          "width: 40, height: 30, samples: 4, projection: perspective}\n",
      "scene.yaml");
  ASSERT_EQ(ok.scene.cameras.size(), 1u);
  const Camera& c = ok.scene.cameras[0];
  EXPECT_EQ(c.width, 40);
  EXPECT_EQ(c.samples, 4);
  EXPECT_NEAR(c.forward.y, 1, 1e-15);
  EXPECT_NEAR(c.right.x, 1, 1e-15);  // right = forward x up
  EXPECT_NEAR(c.up.z, 1, 1e-15);
  EXPECT_TRUE(ok.scene.detectors.empty());
  const auto bad = [&](const std::string& camera, const std::string& at, const std::string& why) {
    expect_error_at(head + "  - {type: camera, name: v, " + camera + "}\n", at, why);
  };
  bad("position: [0, 0, 0], look_at: [0, 0, 0]", "scene.yaml:3:", "look somewhere");
  bad("position: [0, 0, 0], look_at: [0, 0, 2]", "scene.yaml:3:", "not along `up`");
  bad("position: [0, 0, 0], look_at: [0, 1, 0], projection: fisheye, fov: 90",
      "scene.yaml:3:", "180 degrees");
  bad("position: [0, 0, 0], look_at: [0, 1, 0], width: 0", "scene.yaml:3:", "width");
  bad("position: [0, 0, 0], look_at: [0, 1, 0], width: 4000, height: 4000",
      "scene.yaml:3:", "more than");
  bad("position: [0, 0, 0], look_at: [0, 1, 0], samples: 0", "scene.yaml:3:", "samples");
  bad("position: [0, 0, 0], look_at: [0, 1, 0], zoom: 2", "scene.yaml:3:", "zoom");
}

TEST(SceneFile, ASecondYamlDocumentIsRefused) {
  expect_error_at(
      "lights: [{type: point, position: [0, 0, 1], flux: 1}]\n"
      "detectors: [{position: [0, 0, 0], normal: [0, 0, 1]}]\n---\nlights: []\n",
      "scene.yaml:3:", "one YAML document");
  expect_error_at("lights: []\n...\ndetectors: []\n", "scene.yaml:3:1:", "one YAML document");
}

// yaml-cpp's LoadAll looped for ever, allocating gigabytes, on a ',' it could not place
// (found by fuzzing); deep nesting gave "bad file".
TEST(SceneFile, YamlTheParserCannotPlaceIsASyntaxErrorAtItsPlace) {
  expect_error_at(",\n", "scene.yaml:1:1:", "',' cannot stand here");
  expect_error_at(", normal: [0, 0, -1]\nlights: []\n", "scene.yaml:1:1:", "cannot stand here");
  expect_error_at(std::string(3000, '[') + std::string(3000, ']'),
                  "scene.yaml:1:", "YAML nesting deeper than");
}

// Finite but extreme values used to give NaN results (exit 1, "a bug"): the limits refuse
// them at their place in the file.
TEST(SceneFile, ExtremeMagnitudesAreRefusedWithTheirLines) {
  expect_error_at(with_line("radius: 0.05, flux: 1000", "radius: 0.05, flux: 1.7e308"),
                  "scene.yaml:13:", "at most 1e+12 lm");
  expect_error_at(with_line("radius: 0.05, flux: 1000", "radius: 1e-320, flux: 1000"),
                  "scene.yaml:13:", "must be in [1e-06, 1000000], got 1e-320");
  expect_error_at(with_line("ior: 1.5", "ior: 1e300"), "scene.yaml:2:", "outside the range");
  expect_error_at(with_line("center: [0.5, 0.5, 0.9999]", "center: [0.5, 0.5, 1e7]"),
                  "scene.yaml:13:", "within 1e+06 m");
  expect_error_at(with_line("u: [0.2, 0, 0]", "u: [1e-9, 0, 0]"),
                  "scene.yaml:9:", "half-extent must be at least");
  expect_error_at(with_line("time_limit: 30", "time_limit: 1e300"), "scene.yaml:", "time_limit");
}

// Invalid UTF-8 in a name used to run the whole simulation and then fail writing the JSON.
TEST(SceneFile, NamesMustBeUtf8) {
  const std::string head = "lights: [{type: point, position: [0, 0, 1], flux: 1}]\ndetectors:\n";
  expect_error_at(head + "  - {name: \"a\xff\xfe\", position: [0, 0, 0], normal: [0, 0, 1]}\n",
                  "scene.yaml:3:", "not valid UTF-8");
  expect_error_at(head + "  - {name: \"\xc0\xaf\", position: [0, 0, 0], normal: [0, 0, 1]}\n",
                  "scene.yaml:3:", "not valid UTF-8");  // an overlong '/'
  const SceneFile f = load_scene_text(head +
                                          "  - {name: \"B\xc3\xbcro \xe2\x80\x93 Platz\", "
                                          "position: [0, 0, 0], normal: [0, 0, 1]}\n",
                                      "scene.yaml");
  EXPECT_EQ(f.scene.detectors[0].name, "B\xc3\xbcro \xe2\x80\x93 Platz");
}

}  // namespace
}  // namespace stokeslux
