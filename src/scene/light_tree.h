#pragma once
// Which light next-event estimation aims at from a point: a binary tree over the lights
// with a position (area and point-like lights), each node bounding its lights' positions,
// the directions they emit in and the intensity they can send (the design of pbrt-v4's
// BVH light sampler, after Conty Estevez and Kulla, "Importance Sampling of Many Lights
// with Adaptive Tree Splitting", 2018). From the root down, a child is chosen in
// proportion to its importance at the point: a bound on the illuminance its lights could
// give a surface there (intensity, over the squared distance, times the cosines at both
// ends widened by the node's angular size). Near lights that face the point are chosen
// often, lights far away or turned away seldom, and none that can reach the point never,
// so the estimate stays unbiased: the light's probability is the product of the choices
// on its way down, and the same function gives it back for multiple importance sampling.
// A hall of 1,000 luminaires chooses in ten steps.

#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "scene/lights.h"

namespace stokeslux {

// A cone of directions: the axis w (unit) and the cosine of its half-angle (-1: every
// direction; above 1: none, an empty cone).
struct DirectionCone {
  Vec3 w{0, 0, 1};
  double cos_theta = 2;
  bool empty() const { return cos_theta > 1; }
};
// The smallest cone of this construction holding both (pbrt-v4's DirectionCone Union).
DirectionCone cone_union(const DirectionCone& a, const DirectionCone& b);

// What a node knows of its lights.
struct LightBounds {
  Vec3 lo, hi;  // the box of the emitting points
  // A bound on the intensity (cd) any of them sends in any direction, summed over them.
  double phi = 0;
  // Every light's main emitting direction lies in `axis` (an area light's normal; a
  // luminaire's lit directions), and light leaves at most theta_e beyond it: pi / 2 for a
  // Lambertian face (its cosine), 0 for a point-like light (its distribution is the cone).
  // Nothing outside has importance, so no light is chosen where it sends nothing.
  DirectionCone axis;
  double cos_theta_e = 1;
  // Derived by prepare(): the box's bounding sphere, the cone's sine.
  Vec3 center;
  double radius = 0, sin_theta_o = 0;
  void prepare();
  // The importance at point p for a surface of normal n (unit; either side receives).
  double importance(const Vec3& p, const Vec3& n) const;
};
LightBounds bounds_union(const LightBounds& a, const LightBounds& b);
// A light's bounds; phi = 0 for one that sends nothing (or a light at infinity).
LightBounds light_bounds(const Light& l);

class LightTree {
 public:
  // Over the lights with a position; the lights at infinity are left out.
  void build(const std::vector<Light>& lights);
  void clear() {
    nodes_.clear();
    trail_.clear();
    held_.clear();
    count_ = 0;
  }
  // How many lights the tree holds.
  int size() const { return count_; }
  // A light for point p with normal n by u in [0, 1), and its probability; -1 (pmf 0) when
  // no light can reach p.
  int sample(const Vec3& p, const Vec3& n, double u, double& pmf) const;
  // The probability with which sample() picks `light` at p.
  double pmf(const Vec3& p, const Vec3& n, int light) const;

 private:
  struct Node {
    LightBounds bounds;
    int light = -1;   // a leaf's light
    int second = -1;  // an interior node's second child (the first follows it)
  };
  int build_node(std::vector<std::pair<LightBounds, int>>& items, std::size_t lo, std::size_t hi,
                 std::uint64_t trail, int depth);
  // At interior node `index`, the probability of taking its first child at p (its share of
  // the two children's importance); -1 where neither has any.
  double first_share(int index, const Vec3& p, const Vec3& n) const;
  std::vector<Node> nodes_;
  // Per light, its way down from the root (bit d set where the second child was taken at
  // depth d), and whether the tree holds it at all (a light that sends nothing is left out).
  std::vector<std::uint64_t> trail_;
  std::vector<char> held_;
  int count_ = 0;
};

}  // namespace stokeslux
