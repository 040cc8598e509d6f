#include "scene/mesh.h"

#include <map>
#include <utility>

namespace stokeslux {

std::size_t TriangleMesh::open_edges() const {
  std::map<std::pair<unsigned, unsigned>, int> uses;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const unsigned a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::size_t open = 0;
  for (const auto& [edge, n] : uses)
    open += n == 1;
  return open;
}

}  // namespace stokeslux
