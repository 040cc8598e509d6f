#include "scene/light_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/rng.h"
#include "core/sampling.h"
#include "scene/photometry.h"
#include "scene/scene.h"

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 random_unit(Rng& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform();
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A downlight's table: cos(gamma) cd up to 80 degrees, dark above (gamma counts from the
// nadir).
std::shared_ptr<const Photometry> downlight() {
  std::vector<double> gamma, cd;
  for (int g = 0; g <= 180; g += 5) {
    gamma.push_back(g);
    cd.push_back(g <= 80 ? 100 * std::cos(g * kPi / 180) + 5 : 0);
  }
  return std::make_shared<const Photometry>(std::vector<double>{0}, gamma,
                                            std::vector<std::vector<double>>{cd});
}

// 1,000 lights of every placed kind spread through a 20 x 20 x 5 m volume: point lights,
// luminaires aimed anywhere, and rects and discs facing anywhere, fluxes over two decades.
std::vector<Light> thousand_lights() {
  Rng rng(17, 0);
  const auto table = downlight();
  std::vector<Light> lights;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 c{20 * rng.uniform(), 20 * rng.uniform(), 5 * rng.uniform()};
    const double flux = 10 * std::pow(100.0, rng.uniform());
    Vec3 a, b;
    orthonormal_basis(random_unit(rng), a, b);
    switch (i % 4) {
      case 0:
        lights.push_back(Light::point(c, flux));
        break;
      case 1:
        lights.push_back(Light::luminaire(c, a, b, table, flux));
        break;
      case 2:
        lights.push_back(Light::rect(c, 0.3 * a, 0.1 * b, flux));
        break;
      default:
        lights.push_back(Light::disc(c, cross(a, b), 0.2, flux));
    }
  }
  return lights;
}

// Roughly what light l gives a surface at p with normal n (its centre's intensity towards p,
// the inverse square, the cosine at p).
double contribution(const Light& l, const Vec3& p, const Vec3& n) {
  const Vec3 d = p - l.center;
  const Vec3 w = normalize(d);
  const double intensity =
      l.has_area() ? l.flux / kPi * std::max(0.0, dot(w, l.normal)) : l.flux * l.emission_kernel(w);
  return intensity * std::fabs(dot(w, n)) / length_squared(d);
}

// Whether light l can send anything to a surface at p with normal n: a point on it (its
// centre or a corner of its box) on its emitting side, a luminaire's intensity towards p.
bool can_reach(const Light& l, const Vec3& p, const Vec3& n) {
  const Vec3 w = normalize(p - l.center);
  if (std::fabs(dot(w, n)) < 1e-9) return false;
  switch (l.kind) {
    case LightKind::point:
      return true;
    case LightKind::luminaire:
      return l.emission_kernel(w) > 0;
    default:
      for (double s : {-1.0, 0.0, 1.0})
        for (double t : {-1.0, 0.0, 1.0}) {
          const Vec3 q = l.kind == LightKind::rect
                             ? l.center + s * l.half_u * l.u_axis + t * l.half_v * l.v_axis
                             : l.center + s * l.radius * l.u_axis + t * l.radius * l.v_axis;
          if (dot(p - q, l.normal) > 1e-9) return true;
        }
      return false;
  }
}

TEST(LightTree, ChoosesEveryLightWithTheProbabilityItGives) {
  const std::vector<Light> lights = thousand_lights();
  LightTree tree;
  tree.build(lights);
  ASSERT_EQ(tree.size(), 1000);
  Rng rng(5, 1);
  const Vec3 points[] = {{10, 10, 2.5}, {0.5, 19, 0.1}, {30, -4, 2}};
  for (const Vec3& p : points) {
    const Vec3 n = random_unit(rng);
    // The last entry: no light (a node was chosen whose lights all turn out dark at p).
    std::vector<double> pmf(lights.size() + 1);
    double sum = 0;
    for (std::size_t i = 0; i < lights.size(); ++i)
      sum += pmf[i] = tree.pmf(p, n, static_cast<int>(i));
    EXPECT_LE(sum, 1 + 1e-12);
    // Lights facing every way: a node may look bright from p while each of its two
    // children is dark there, and then no light is chosen (a sample lost, no bias).
    EXPECT_GT(sum, 0.75);
    pmf.back() = std::max(0.0, 1 - sum);
    constexpr int kDraws = 1'000'000;
    std::vector<double> count(pmf.size(), 0);
    for (int k = 0; k < kDraws; ++k) {
      double q;
      const int i = tree.sample(p, n, rng.uniform(), q);
      if (i < 0) {
        ASSERT_EQ(q, 0);
        count.back() += 1;
        continue;
      }
      ASSERT_EQ(q, pmf[i]);  // the same products as pmf()
      count[i] += 1;
    }
    // Chi-square over the lights expected at least 20 times, the rest pooled.
    double chi2 = 0, rest_count = 0, rest_expected = 0;
    int bins = 0;
    for (std::size_t i = 0; i < pmf.size(); ++i) {
      const double e = kDraws * pmf[i];
      if (e >= 20) {
        chi2 += (count[i] - e) * (count[i] - e) / e;
        ++bins;
      } else {
        rest_count += count[i];
        rest_expected += e;
      }
    }
    if (rest_expected >= 20) {
      chi2 += (rest_count - rest_expected) * (rest_count - rest_expected) / rest_expected;
      ++bins;
    }
    const double dof = bins - 1;
    ASSERT_GT(dof, 100);  // the choice is spread, not one light
    EXPECT_LT(chi2, dof + 6 * std::sqrt(2 * dof)) << p.x;
    EXPECT_GT(chi2, dof - 6 * std::sqrt(2 * dof)) << p.x;
  }
}

TEST(LightTree, NeverLeavesOutALightThatCanReachThePoint) {
  const std::vector<Light> lights = thousand_lights();
  LightTree tree;
  tree.build(lights);
  double flux = 0;
  for (const Light& l : lights)
    flux += l.flux;
  Rng rng(8, 2);
  int reachable = 0, left_out = 0, favoured = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p{24 * rng.uniform() - 2, 24 * rng.uniform() - 2, 7 * rng.uniform() - 1};
    const Vec3 n = random_unit(rng);
    int strongest = -1;
    double best = 0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      if (!can_reach(lights[i], p, n)) continue;
      ++reachable;
      left_out += !(tree.pmf(p, n, static_cast<int>(i)) > 0);
      const double c = contribution(lights[i], p, n);
      if (c > best) best = c, strongest = static_cast<int>(i);
    }
    // The light that gives p the most is chosen more often than by its flux.
    if (strongest >= 0) favoured += tree.pmf(p, n, strongest) > lights[strongest].flux / flux;
  }
  EXPECT_GT(reachable, 50000);
  EXPECT_EQ(left_out, 0);
  EXPECT_GT(favoured, 150);
}

// A hall of 1,000 downlights (50 x 20 under a 100 m x 40 m ceiling at 5.9 m): one light's
// direct illuminance at a work-plane point, chosen by the tree, varies ten times less than
// chosen by flux (16 to 50 times less where this was written) (the variance of one sample: sum of
// E_i^2 / p_i, less E^2).
TEST(LightTree, InAHallOfAThousandDownlightsTheNearOnesAreChosen) {
  const auto table = downlight();
  std::vector<Light> lights;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 20; ++j)
      lights.push_back(
          Light::luminaire({(i + 0.5) * 2, (j + 0.5) * 2, 5.9}, {1, 0, 0}, {0, 1, 0}, table, 10));
  LightTree tree;
  tree.build(lights);
  const Vec3 up{0, 0, 1};
  for (const Vec3& p : {Vec3{50.3, 20.1, 0.8}, Vec3{2.1, 1.7, 0.8}, Vec3{80, 38, 0.8}}) {
    double e = 0, by_tree = 0, by_flux = 0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const double c = contribution(lights[i], p, up);
      const double q = tree.pmf(p, up, static_cast<int>(i));
      e += c;
      if (c > 0) {
        ASSERT_GT(q, 0);
        by_tree += c * c / q;
      }
      by_flux += c * c * lights.size();
    }
    const double v_tree = by_tree - e * e, v_flux = by_flux - e * e;
    EXPECT_LT(v_tree, v_flux / 10) << p.x << " " << v_tree / v_flux;
  }
}

TEST(LightTree, ALightFacingAwayOrDarkThereIsNeverChosen) {
  std::vector<Light> lights;
  lights.push_back(Light::rect({0, 0, 3}, {0.5, 0, 0}, {0, 0.5, 0}, 1000));  // faces +z
  lights.push_back(Light::disc({2, 0, 3}, {0, 0, -1}, 0.3, 1000));           // faces down
  lights.push_back(Light::luminaire({4, 0, 3}, {1, 0, 0}, {0, 1, 0}, downlight(), 1000));
  LightTree tree;
  tree.build(lights);
  const Vec3 floor{1, 0, 0}, up{0, 0, 1};
  EXPECT_EQ(tree.pmf(floor, up, 0), 0);  // below a face looking up
  EXPECT_GT(tree.pmf(floor, up, 1), 0);
  EXPECT_GT(tree.pmf(floor, up, 2), 0);
  // Above the lights: the downlight is dark there (nothing beyond 85 degrees from the
  // nadir), the disc faces away; only the rect remains (the node that holds the other two
  // may still be chosen, and then nothing is).
  const Vec3 above{3, 0, 5};
  EXPECT_GT(tree.pmf(above, up, 0), 0);
  EXPECT_EQ(tree.pmf(above, up, 1), 0);
  EXPECT_EQ(tree.pmf(above, up, 2), 0);
  // Nothing reaches a point behind all three: no light is chosen.
  std::vector<Light> two(lights.begin() + 1, lights.end());
  LightTree down;
  down.build(two);
  double q;
  EXPECT_EQ(down.sample(above, up, 0.5, q), -1);
  EXPECT_EQ(q, 0);
}

TEST(LightTree, AConesUnionHoldsBothCones) {
  Rng rng(3, 3);
  for (int k = 0; k < 20000; ++k) {
    DirectionCone a{random_unit(rng), 2 * rng.uniform() - 1};
    DirectionCone b{random_unit(rng), k % 3 ? std::cos(0.3 * rng.uniform()) : 1.0};
    const DirectionCone u = cone_union(a, b);
    for (const DirectionCone& c : {a, b}) {
      // Directions on the cone's rim, the farthest from any other axis.
      Vec3 t, s;
      orthonormal_basis(c.w, t, s);
      const double sin_c = std::sqrt(std::max(0.0, 1 - c.cos_theta * c.cos_theta));
      for (int j = 0; j < 8; ++j) {
        const double phi = 2 * kPi * j / 8;
        const Vec3 d = c.cos_theta * c.w + sin_c * (std::cos(phi) * t + std::sin(phi) * s);
        ASSERT_GE(dot(d, u.w), u.cos_theta - 1e-12) << k;
      }
    }
  }
}

// In a scene the lights at infinity keep their shares of the flux; the placed lights share
// the rest by the tree, and next-event estimation's samples follow light_choice().
TEST(LightTree, ASceneWithTheSunGivesTheTreeThePlacedLightsShare) {
  Scene s;
  s.materials.push_back(Material::lambert(0.5));
  s.primitives.push_back(make_rect({5, 5, 0}, {5, 0, 0}, {0, 5, 0}, 0, true));
  const auto table = downlight();
  for (int i = 0; i < 10; ++i)
    s.lights.push_back(Light::luminaire({i + 0.5, 5, 3}, {1, 0, 0}, {0, 1, 0}, table, 500));
  s.lights.push_back(Light::sun_light(normalize(Vec3{1, 0, 1}), 50000, {0, 0, 1}));
  s.lights.push_back(Light::rect({8, 8, 2.9}, {0.3, 0, 0}, {0, -0.3, 0}, 2000));
  s.build();
  ASSERT_TRUE(s.tree_selects());
  const Vec3 x{2, 5, 0}, n{0, 0, 1};
  std::vector<double> choice(s.lights.size());
  double sum = 0;
  for (std::size_t i = 0; i < s.lights.size(); ++i)
    sum += choice[i] = s.light_choice(static_cast<int>(i), x, n);
  EXPECT_NEAR(sum, 1, 1e-12);
  EXPECT_EQ(choice[10], s.lights[10].flux / s.total_flux());
  EXPECT_GT(choice[1] + choice[2], 5 * (choice[8] + choice[9]));  // near ones first
  Rng rng(9, 4);
  std::vector<double> count(s.lights.size(), 0);
  constexpr int kDraws = 1'000'000;
  for (int k = 0; k < kDraws; ++k) {
    const LightPoint lp = s.sample_light_point(x, n, rng.uniform(), rng.uniform(), rng.uniform());
    ASSERT_GE(lp.light, 0);
    const Light& l = s.lights[lp.light];
    const double expected = l.at_infinity() ? 0
                            : l.has_area()  ? choice[lp.light] / l.area()
                                            : choice[lp.light];
    if (!l.at_infinity()) {
      ASSERT_DOUBLE_EQ(lp.pdf_area, expected);
    }
    count[lp.light] += 1;
  }
  double chi2 = 0;
  for (std::size_t i = 0; i < count.size(); ++i) {
    const double e = kDraws * choice[i];
    chi2 += (count[i] - e) * (count[i] - e) / e;
  }
  EXPECT_LT(chi2, 11 + 6 * std::sqrt(22.0));
}

}  // namespace
}  // namespace stokeslux
