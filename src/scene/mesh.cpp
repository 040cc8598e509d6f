#include "scene/mesh.h"

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace stokeslux {

std::size_t TriangleMesh::open_edges() const {
  // Vertices are welded by position (to 0.1 micrometre): OBJ exporters often repeat the
  // shared corners of faces.
  using Key = std::tuple<long long, long long, long long>;
  std::map<Key, unsigned> weld;
  std::vector<unsigned> id(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Key k{std::llround(vertices[i].x * 1e7), std::llround(vertices[i].y * 1e7),
                std::llround(vertices[i].z * 1e7)};
    id[i] = weld.emplace(k, static_cast<unsigned>(weld.size())).first->second;
  }
  std::map<std::pair<unsigned, unsigned>, int> uses;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const unsigned a = id[t[k]], b = id[t[(k + 1) % 3]];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::size_t open = 0;
  for (const auto& [edge, n] : uses)
    open += n == 1;
  return open;
}

}  // namespace stokeslux
