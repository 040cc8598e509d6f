// Calculation grids: their points and their EN 12464-1 metrics.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "io/grid_csv.h"
#include "io/results_json.h"
#include "io/scene_file.h"
#include "run/runner.h"
#include "scene/scene_check.h"

namespace stokeslux {
namespace {

const char* kRoom = R"(
materials: {wall: {type: mix, specular_fraction: 0.3, ior: 1.5, diffuse_reflectance: 0.6}}
surfaces: [{type: box, min: [0, 0, 0], max: [2, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.6, 0.5, 0.999], normal: [0, 0, -1], radius: 0.1, flux: 1000}]
detectors:
  - {name: centre, position: [1, 0.5, 0], normal: [0, 0, 1]}
  - {type: grid, name: work, corner: [0.1, 0.1, 0.4], u: [1.8, 0, 0], v: [0, 0.8, 0], nx: 6, ny: 4}
  - {type: grid, name: wall, corner: [2, 0.1, 0.1], u: [0, 0, 0.8], v: [0, 0.8, 0], nx: 3, ny: 3}
simulation: {histories: 30000, seed: 4}
)";

TEST(Grid, PointsAtCellCentresWithTheNormalOfUCrossV) {
  const SceneFile f = load_scene_text(kRoom, "room.yaml");
  ASSERT_EQ(f.scene.detectors.size(), 1u + 24 + 9);
  ASSERT_EQ(f.scene.grids.size(), 2u);
  const DetectorGrid& g = f.scene.grids[0];
  EXPECT_EQ(g.first, 1u);
  const PointDetector& p = f.scene.detectors[g.first + 2 * g.ny + 1];  // (i, j) = (2, 1)
  EXPECT_EQ(p.name, "work/2/1");
  EXPECT_NEAR(p.position.x, 0.1 + 2.5 / 6 * 1.8, 1e-12);
  EXPECT_NEAR(p.position.y, 0.1 + 1.5 / 4 * 0.8, 1e-12);
  EXPECT_NEAR(p.normal.z, 1, 1e-15);
  const PointDetector& w = f.scene.detectors[f.scene.grids[1].first];
  EXPECT_NEAR(w.normal.x, -1, 1e-15);  // u x v = z x y = -x: facing into the room
  // With u and v the other way round the wall grid would face into its wall and see its
  // back: every point is 0, and a grid with no point to measure is refused.
  try {
    load_scene_text(kRoom, "room.yaml",
                    {{"detectors.2.u", "[0, 0.8, 0]"}, {"detectors.2.v", "[0, 0, 0.8]"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid wall has no point left to measure"),
              std::string::npos)
        << e.what();
  }
}

TEST(Grid, MetricsEqualThoseComputedFromItsPoints) {
  const SceneFile f = load_scene_text(kRoom, "room.yaml");
  RunSettings s;
  s.simulation = f.settings;
  const RunResult r = run_simulation(f.scene, s);
  ASSERT_EQ(r.grids.size(), 2u);
  for (std::size_t g = 0; g < r.grids.size(); ++g) {
    const DetectorGrid& grid = f.scene.grids[g];
    for (bool pol : {true, false}) {
      const GridMetrics& m = pol ? r.grids[g].pol : r.grids[g].scalar;
      double sum = 0, lo = 1e300, hi = -1e300;
      for (int k = 0; k < grid.nx * grid.ny; ++k) {
        const DetectorResult& d = r.detectors[grid.first + k];
        const double e = pol ? d.pol.mean : d.scalar.mean;
        sum += e;
        lo = std::min(lo, e);
        hi = std::max(hi, e);
      }
      const double avg = sum / (grid.nx * grid.ny);
      EXPECT_EQ(m.min.mean, lo) << grid.name;
      EXPECT_EQ(m.max.mean, hi) << grid.name;
      EXPECT_NEAR(m.u0.mean, lo / avg, 1e-9) << grid.name;
      EXPECT_GT(m.avg.err, 0);
      EXPECT_GT(m.u0.err, 0);
      EXPECT_GT(lo, 0);  // every point is lit (the wall grid now faces into the room)
    }
    // The average is checked like a detector: a smooth average of many points passes.
    const TallyChecks& c = r.grids[g].checks;
    EXPECT_TRUE(c.scored) << grid.name;
    EXPECT_NEAR(c.R, r.grids[g].pol.avg.err / r.grids[g].pol.avg.mean, 1e-9) << grid.name;
    EXPECT_TRUE(c.passed) << grid.name << " R " << c.R << " VOV " << c.vov << " decline "
                          << c.r_decline << " FOM " << c.fom_trend;
  }
}

// The grid average's error is that of the per-history average over the points, which
// carries their correlation (one history lights many points at once): it must match the
// spread of the average over independent seeds, which the points' errors combined as if
// independent (sqrt(sum err^2) / n) underestimate.
TEST(Grid, AverageErrorMatchesTheSpreadOverSeeds) {
  const SceneFile f = load_scene_text(kRoom, "room.yaml");
  const int seeds = 20;
  std::vector<double> avg;
  double reported = 0, independent = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    RunSettings s;
    s.simulation = f.settings;
    s.simulation.seed = 100 + seed;
    s.simulation.histories = 8192;
    const RunResult r = run_simulation(f.scene, s);
    const GridMetrics& m = r.grids[0].pol;
    avg.push_back(m.avg.mean);
    reported += m.avg.err / seeds;
    const DetectorGrid& g = f.scene.grids[0];
    double sum2 = 0;
    for (int k = 0; k < g.nx * g.ny; ++k)
      sum2 += r.detectors[g.first + k].pol.err * r.detectors[g.first + k].pol.err;
    independent += std::sqrt(sum2) / (g.nx * g.ny) / seeds;
  }
  double mean = 0, var = 0;
  for (double a : avg)
    mean += a / seeds;
  for (double a : avg)
    var += (a - mean) * (a - mean) / (seeds - 1);
  const double spread = std::sqrt(var);
  // The spread of 20 values is known to about 16 %: within 4 of those.
  EXPECT_NEAR(spread / reported, 1, 0.65) << spread << " vs " << reported;
  EXPECT_GT(reported, 1.5 * independent);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The daylight factors of a grid (EN 17037): 100 E / E_out for the average, the median
// point and the point 95 % of the points reach (the 5th percentile), each with its error.
TEST(Grid, DaylightFactorsAreTheAverageMedianAndFifthPercentilePoints) {
  DetectorGrid g;
  g.nx = 4;
  g.ny = 5;
  g.first = 2;  // after two detectors of their own
  std::vector<DetectorResult> points(22);
  // Grid points with E = 20, 19, ..., 1 lx (errors a tenth), in no sorted order of index.
  for (int i = 0; i < 20; ++i) {
    const double e = 20 - ((i * 7) % 20);
    points[2 + i].pol = {e, e / 10};
    points[2 + i].scalar = {e / 2, e / 20};
  }
  points[0].pol = {1e6, 1};  // not grid points: left out
  points[1].pol = {-5, 1};
  const GridMetrics none = grid_metrics(g, points, {10.5, 0.1}, true);
  EXPECT_FALSE(none.has_df);
  const GridMetrics m = grid_metrics(g, points, {10.5, 0.1}, true, 200);
  ASSERT_TRUE(m.has_df);
  EXPECT_DOUBLE_EQ(m.df_avg.mean, 100 * 10.5 / 200);
  EXPECT_DOUBLE_EQ(m.df_avg.err, 100 * 0.1 / 200);
  // Sorted: 1, 2, ..., 20; the median of 20 is the 10th (index 9), the 5th percentile the
  // first (index floor(0.05 x 19) = 0).
  EXPECT_DOUBLE_EQ(m.df_median.mean, 100 * 10.0 / 200);
  EXPECT_DOUBLE_EQ(m.df_median.err, 100 * 1.0 / 200);
  EXPECT_DOUBLE_EQ(m.df_95.mean, 100 * 1.0 / 200);
  EXPECT_DOUBLE_EQ(m.df_95.err, 100 * 0.1 / 200);
  const GridMetrics s = grid_metrics(g, points, {5.25, 0.05}, false, 200);
  EXPECT_DOUBLE_EQ(s.df_median.mean, 100 * 5.0 / 200);
}

// Points that cannot measure the work plane: inside a block standing on the floor (an
// outward box up to 0.45 m, the plane at 0.4 m: 4 points) and 3 mm under a desk top (4
// points). They are found when the scene is read, said in one warning, left out of the
// metrics (which are those of the other 16 points), marked in the CSV and listed in the
// JSON; a target run does not wait for them.
// An empty room facing inwards needs no rays about its grid points (none can be inside an
// object), a solid block does: a grid inside an outward box alone is all left out.
TEST(Grid, AnEmptyRoomsPointsNeedNoRaysABlocksDo) {
  const auto scene = [](const char* facing, const char* u) {
    return fmt::format(R"(
materials: {{wall: {{type: lambert, reflectance: 0.5}}}}
surfaces: [{{type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: {}}}]
lights: [{{type: point, position: [1, 1, 1.9], flux: 1000}}]
detectors: [{{type: grid, name: g, corner: [0.5, 0.5, 1], u: [{}, 0, 0], v: [0, 1, 0], nx: 2, ny: 1}}]
)",
                       facing, u);
  };
  const SceneFile room = load_scene_text(scene("inward", "1"), "room.yaml");
  EXPECT_TRUE(inside_an_empty_room(room.scene));
  EXPECT_EQ(room.scene.grids[0].left_out_count, 0u);
  // A solid block: its grid's first point, inside it, is left out; the second, beyond it,
  // is kept.
  const SceneFile block = load_scene_text(scene("outward", "3"), "block.yaml");
  EXPECT_FALSE(inside_an_empty_room(block.scene));
  EXPECT_EQ(block.scene.grids[0].left_out_count, 1u);
  EXPECT_TRUE(block.scene.grids[0].is_left_out(0));
  EXPECT_EQ(grid_check_rays(1000), 64);
  EXPECT_EQ(grid_check_rays(500'000), 8);
  EXPECT_EQ(grid_check_rays(1'000'000), 4);
}

TEST(Grid, PointsInsideSolidsAreLeftOutOfTheMetrics) {
  std::string text = kRoom;
  text.replace(text.find("surfaces: ["), 11,
               "surfaces: [{type: box, min: [0.5, 0.3, 0], max: [1.0, 0.7, 0.45], material: "
               "wall, facing: outward}, {type: rect, center: [1.6, 0.3, 0.403], u: [0.3, 0, 0], "
               "v: [0, 0.2, 0], material: wall}, ");
  const SceneFile f = load_scene_text(text, "furnished.yaml");
  const DetectorGrid& g = f.scene.grids[0];
  EXPECT_EQ(g.left_out_count, 8u);
  EXPECT_EQ(g.counted(), 16u);
  EXPECT_EQ(f.scene.grids[1].left_out_count, 0u);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("grid work: 8 of its 24 points are inside a solid or face into "
                               "a surface closer than 5 mm (first: work/1/1)"),
            std::string::npos)
      << f.warnings[0];
  for (std::size_t k = 0; k < g.points(); ++k) {
    const Vec3 p = f.scene.detectors[g.first + k].position;
    const bool in_block = p.x > 0.5 && p.x < 1 && p.y > 0.3 && p.y < 0.7;
    const bool under_desk = p.x > 1.3 && p.x < 1.9 && p.y > 0.1 && p.y < 0.5;
    EXPECT_EQ(g.is_left_out(k), in_block || under_desk) << k;
  }
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.histories = 20000;
  const RunResult r = run_simulation(f.scene, s);
  const GridMetrics& m = r.grids[0].pol;
  double sum = 0, lo = 1e300;
  for (std::size_t k = 0; k < g.points(); ++k) {
    if (g.is_left_out(k)) continue;
    sum += r.detectors[g.first + k].pol.mean;
    lo = std::min(lo, r.detectors[g.first + k].pol.mean);
  }
  EXPECT_NEAR(m.avg.mean, sum / 16, 1e-9 * m.avg.mean);
  EXPECT_EQ(m.min.mean, lo);
  EXPECT_GT(lo, 50);  // a lit point: the dark ones are out
  EXPECT_NEAR(m.u0.mean, lo / m.avg.mean, 1e-12);
  const std::string csv = grid_csv(f.scene, r, 0);
  EXPECT_NE(csv.find("# left_out: 8"), std::string::npos);
  EXPECT_NE(csv.find(",excluded\n"), std::string::npos);
  std::size_t marked = 0;
  for (std::size_t at = csv.find(",1\n"); at != std::string::npos; at = csv.find(",1\n", at + 1))
    ++marked;
  EXPECT_EQ(marked, 8u);
  const nlohmann::ordered_json j = results_to_json(f.scene, r, "furnished.yaml");
  EXPECT_EQ(j["grids"][0]["points_counted"], 16);
  EXPECT_EQ(j["grids"][0]["left_out"].size(), 8u);
  EXPECT_EQ(j["grids"][0]["left_out"][0], 1 * 4 + 1);  // work/1/1
  // A target on every detector is reached though the points inside never score.
  s.simulation.histories = 1 << 20;
  s.simulation.target_rel_error = 0.2;
  EXPECT_EQ(run_simulation(f.scene, s).stop_reason, StopReason::target_rel_error);
}

// A grid's exclude regions: a box (the first column of points, x = 0.25) and a polygon
// (a triangle over the corner x > 1.6, y < 0.5: points (5, 0) and (5, 1)). A grid with no
// point left is an error, and a point detector may not take a grid point's name.
TEST(Grid, ExcludeRegionsAndNames) {
  const SceneFile f = load_scene_text(
      kRoom, "room.yaml",
      {{"detectors.1.exclude",
        "[{min: [0, 0, 0], max: [0.3, 1, 1]}, {polygon: [[1.6, 0, 0.4], [2, 0, 0.4], [2, 0.5, "
        "0.4], [1.6, 0.5, 0.4]]}]"}});
  const DetectorGrid& g = f.scene.grids[0];
  EXPECT_EQ(g.left_out_count, 6u);
  for (int j = 0; j < 4; ++j)
    EXPECT_TRUE(g.is_left_out(static_cast<std::size_t>(j)));
  EXPECT_TRUE(g.is_left_out(5 * 4 + 0));
  EXPECT_TRUE(g.is_left_out(5 * 4 + 1));
  EXPECT_FALSE(g.is_left_out(5 * 4 + 2));
  EXPECT_TRUE(f.warnings.empty());  // regions asked for are not warned of
  const auto error = [](const std::vector<Override>& o) {
    try {
      load_scene_text(kRoom, "room.yaml", o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({{"detectors.1.exclude", "[{min: [0, 0, 0], max: [2, 1, 1]}]"}})
                .find("grid work has no point left to measure"),
            std::string::npos);
  const std::string clash = error({{"detectors.0.name", "work/0/0"}});
  EXPECT_NE(clash.find("detectors.0.name: 'work/0/0' is a name of the form work/i/j"),
            std::string::npos)
      << clash;
  EXPECT_NE(error({{"detectors.1.exclude", "[{polygon: [[0, 0, 0], [1, 0, 0]]}]"}})
                .find("3 to 10000 corners"),
            std::string::npos);
}

}  // namespace
}  // namespace stokeslux
