#pragma once
// A bounding-volume hierarchy over the mirror planes with cones of normals, for the
// one-reflection mirror-image connections of point-like lights: a plane can show light
// from L to x only where its normal is the half vector of the directions to x and to L,
// so a node whose normals all stay further from every half vector its bounding sphere
// allows cannot contribute and is skipped with everything under it. A glossy curved mesh
// of 10^4 triangles then costs a few dozen candidates per connection instead of 10^4.
//
// The bound: for points p within a sphere (c, r), the unit direction to x turns from the
// one from c by at most asin(r / |x - c|) (and to L likewise), so u + v moves by at most e,
// the sum of the two chords, and the half vector turns by at most asin(e / |u0 + v0|). All
// in cosines. Where u + v is short (x and L on nearly opposite sides), a plane must have x
// and L on the same side of it: a second bound (mirror_tree.cpp) culls those.
//
// For a point-like light the query is answered from a grid over the scene instead
// (candidate_grid.h): each cell keeps, found once by the same cones with every sphere
// widened by the cell's reach, the leaves that may reflect the light to any point of the
// cell, and a query tests those leaves' own cones at its point. They include every leaf
// the tree would hand out at the point itself, in the same order, so the results are the
// same; a walk vertex then tests a few dozen leaves instead of descending the tree through
// a few hundred nodes (a faceted ball reflects a point light into separate spots, and a
// node's cone must span the gaps between its facets').

#include <memory>
#include <vector>

#include "scene/candidate_grid.h"
#include "scene/mirror_plane.h"

namespace stokeslux {

class MirrorTree {
 public:
  static constexpr std::size_t kMinPlanes = 16;  // up to this many, no tree (empty())
  void build(const std::vector<MirrorPlane>& planes, const std::vector<Primitive>& primitives);
  bool empty() const { return nodes_.empty(); }

  // Calls visit(plane index) for every plane that may reflect light from L to x; returns
  // the number of nodes tested or cell candidates handed out (work, for balancing
  // estimators). With `fixed` the index of a point given to prepare_points() (L must be
  // that point), the tighter cones of reflected directions are used, through the grid
  // where x is inside it. visit must not query the tree itself.
  template <class Visit>
  long for_each_candidate(const Vec3& x, const Vec3& L, Visit&& visit, int fixed = -1) const;

  // For light points that do not move (point-like lights): per node, the cone of the
  // directions in which its planes can reflect light from the point. A plane reflects
  // light from L to x only along such a direction, so the test at x has one spread (that
  // of x's direction over the node) instead of two. Skipped (false) when it would take
  // more than `max_entries` node-point pairs (56 bytes each). With a box [lo, hi] (lo <=
  // hi), each point also gets a grid of cells over it (at most 2^18 cells a point and 2^22
  // in all, lists of at most 2^24 entries in all).
  bool prepare_points(const std::vector<Vec3>& points, std::size_t max_entries = 1000000,
                      const Vec3* lo = nullptr, const Vec3* hi = nullptr);

 private:
  struct Node {
    Vec3 center;
    double radius = 0;
    Vec3 axis;  // normals (as lines: n and -n alike) lie within the cone about it
    double cos_cone = 1, sin_cone = 0;
    int left = -1, right = -1;
    int first = 0, count = 0;  // leaves: order_[first, first + count)
  };
  bool may_reflect(const Node& n, const Vec3& x, const Vec3& L) const;
  // The reflected directions of node k for a fixed point: within the cone about `axis`
  // (cos_cone <= -1: unbounded).
  // The node's sphere is copied in, so that the traversal reads one record per test.
  struct DirectionCone {
    Vec3 center;
    double radius = 0;
    Vec3 axis;
    double cos_cone = -1, sin_cone = 0;
    double wide_sin2 = 2;  // sin^2(pi - angle) for a cone wider than 90 degrees, else 2
  };
  // Depth first over the nodes that pass test(k), right child first; leaf(k) for every
  // leaf reached. Returns the nodes tested.
  template <class Test, class Leaf>
  long traverse(Test&& test, Leaf&& leaf) const;
  // Whether the cone's planes may reflect light to some point within `extra` of x.
  static bool may_reach(const DirectionCone& c, const Vec3& x, double extra = 0);
  int build_node(std::vector<int>& items, int lo, int hi);
  // Every leaf (a node whose planes are visited together) whose cone for prepared point
  // `fixed` may reach within `extra` of x, in the order of the traversal; returns the
  // nodes tested.
  long collect(int fixed, const Vec3& x, double extra, std::vector<int>& out) const;
  // The leaves of x's cell, through the grid of prepared point `fixed`; nullptr where
  // there is no grid or x is outside it.
  const std::vector<int>* cell_candidates(int fixed, const Vec3& x) const;

  struct Grids {
    std::atomic<long> budget{1L << 24};  // list entries left, over every grid
    std::vector<std::unique_ptr<CandidateGrid>> per_point;
  };

  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Vec3> centers_, normals_;
  std::vector<double> radii_;
  std::vector<DirectionCone> point_cones_;  // point i, node k at [i * nodes_.size() + k]
  std::shared_ptr<Grids> grids_;            // shared by copies: lists depend on the tree only
};

template <class Visit>
long MirrorTree::for_each_candidate(const Vec3& x, const Vec3& L, Visit&& visit, int fixed) const {
  if (nodes_.empty()) return 0;
  if (fixed >= 0)
    if (const std::vector<int>* list = cell_candidates(fixed, x)) {
      // The cell's nodes, each tried at x itself as the tree would.
      const DirectionCone* cones = &point_cones_[fixed * nodes_.size()];
      for (int k : *list)
        if (may_reach(cones[k], x))
          for (int i = nodes_[k].first; i < nodes_[k].first + nodes_[k].count; ++i)
            visit(order_[i]);
      return static_cast<long>(list->size());
    }
  const DirectionCone* cones =
      fixed >= 0 && !point_cones_.empty() ? &point_cones_[fixed * nodes_.size()] : nullptr;
  return traverse(
      [&](int k) { return cones ? may_reach(cones[k], x) : may_reflect(nodes_[k], x, L); },
      [&](int k) {
        for (int i = nodes_[k].first; i < nodes_[k].first + nodes_[k].count; ++i)
          visit(order_[i]);
      });
}

template <class Test, class Leaf>
long MirrorTree::traverse(Test&& test, Leaf&& leaf) const {
  int stack[64];
  int top = 0;
  long tested = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int k = stack[--top];
    ++tested;
    if (!test(k)) continue;
    const Node& n = nodes_[k];
    // A node deeper than any balanced tree of 2^60 planes is handed out whole.
    if (n.left < 0 || top + 2 > 64) {
      leaf(k);
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return tested;
}

}  // namespace stokeslux
