// Calculation grids: their points and their EN 12464-1 metrics.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/scene_file.h"
#include "run/runner.h"

namespace stokeslux {
namespace {

const char* kRoom = R"(
materials: {wall: {type: mix, specular_fraction: 0.3, ior: 1.5, diffuse_reflectance: 0.6}}
surfaces: [{type: box, min: [0, 0, 0], max: [2, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.6, 0.5, 0.999], normal: [0, 0, -1], radius: 0.1, flux: 1000}]
detectors:
  - {name: centre, position: [1, 0.5, 0], normal: [0, 0, 1]}
  - {type: grid, name: work, corner: [0.1, 0.1, 0.4], u: [1.8, 0, 0], v: [0, 0.8, 0], nx: 6, ny: 4}
  - {type: grid, name: wall, corner: [2, 0.1, 0.1], u: [0, 0.8, 0], v: [0, 0, 0.8], nx: 3, ny: 3}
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
  EXPECT_NEAR(w.normal.x, 1, 1e-15);  // u x v = y x z = x: facing out of the room!
}

TEST(Grid, MetricsEqualThoseComputedFromItsPoints) {
  const SceneFile f = load_scene_text(
      kRoom, "room.yaml", {{"detectors.2.u", "[0, 0, 0.8]"}, {"detectors.2.v", "[0, 0.8, 0]"}});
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

}  // namespace
}  // namespace stokeslux
