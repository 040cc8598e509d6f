#include "scene/mirror_plane.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace stokeslux {

void MirrorPlane::index_triangles() {
  double lo_u = 1e300, lo_v = 1e300, hi_u = -1e300, hi_v = -1e300;
  for (const auto& c : corners)
    for (int k = 0; k < 3; ++k) {
      lo_u = std::min(lo_u, c[2 * k]);
      hi_u = std::max(hi_u, c[2 * k]);
      lo_v = std::min(lo_v, c[2 * k + 1]);
      hi_v = std::max(hi_v, c[2 * k + 1]);
    }
  // About two triangles per cell.
  const double extent = std::max({hi_u - lo_u, hi_v - lo_v, 1e-12});
  const int n = std::clamp(static_cast<int>(std::sqrt(corners.size() / 2.0)) + 1, 1, 512);
  cell = extent / n * (1 + 1e-9);
  u0 = lo_u;
  v0 = lo_v;
  nu = std::max(1, static_cast<int>(std::ceil((hi_u - lo_u) / cell)));
  nv = std::max(1, static_cast<int>(std::ceil((hi_v - lo_v) / cell)));
  cells.assign(static_cast<std::size_t>(nu) * nv, {});
  for (std::size_t t = 0; t < corners.size(); ++t) {
    const auto& c = corners[t];
    const double a = std::min({c[0], c[2], c[4]}), b = std::max({c[0], c[2], c[4]});
    const double e = std::min({c[1], c[3], c[5]}), f = std::max({c[1], c[3], c[5]});
    const int i0 = std::clamp(static_cast<int>((a - u0) / cell), 0, nu - 1);
    const int i1 = std::clamp(static_cast<int>((b - u0) / cell), 0, nu - 1);
    const int j0 = std::clamp(static_cast<int>((e - v0) / cell), 0, nv - 1);
    const int j1 = std::clamp(static_cast<int>((f - v0) / cell), 0, nv - 1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        cells[static_cast<std::size_t>(i) * nv + j].push_back(static_cast<int>(t));
  }
}

int MirrorPlane::triangle_at(const Vec3& p) const {
  const Vec3 d = p - point;
  const double u = dot(d, axis_u), v = dot(d, axis_v);
  const int i = static_cast<int>(std::floor((u - u0) / cell));
  const int j = static_cast<int>(std::floor((v - v0) / cell));
  if (i < 0 || j < 0 || i >= nu || j >= nv) return -1;
  for (int t : cells[static_cast<std::size_t>(i) * nv + j]) {
    const auto& c = corners[t];
    // Barycentric coordinates in the plane; a hair of tolerance so that shared edges are
    // never missed by both neighbours.
    const double x1 = c[2] - c[0], y1 = c[3] - c[1], x2 = c[4] - c[0], y2 = c[5] - c[1];
    const double det = x1 * y2 - x2 * y1;
    if (det == 0) continue;
    const double px = u - c[0], py = v - c[1];
    const double b1 = (px * y2 - x2 * py) / det, b2 = (x1 * py - px * y1) / det;
    const double eps = 1e-12;
    if (b1 >= -eps && b2 >= -eps && b1 + b2 <= 1 + eps) return triangle_ids[t];
  }
  return -1;
}

std::vector<MirrorPlane> build_mirror_planes(const std::vector<Primitive>& primitives,
                                             const std::vector<TriangleMesh>& meshes,
                                             const std::vector<bool>& specular,
                                             const std::vector<bool>& transmits) {
  std::vector<MirrorPlane> planes;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Primitive& p = primitives[i];
    if (!p.planar() || p.material < 0 || !specular[p.material]) continue;
    MirrorPlane m;
    m.primitive = static_cast<int>(i);
    m.material = p.material;
    m.point = p.center;
    m.normal = p.normal;
    m.front_only = !p.two_sided && !transmits[p.material];
    planes.push_back(m);
  }
  // Triangles: one plane per material and (sign-normalized) plane, to 1e-7.
  std::map<std::tuple<int, long, long, long, long>, std::size_t> index;
  const long n_prims = static_cast<long>(primitives.size());
  long global = 0;
  for (const TriangleMesh& mesh : meshes)
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t, ++global) {
      const int mat = mesh.materials[t];
      if (mat < 0 || !specular[mat]) continue;
      Vec3 n = mesh.normals[t];
      if (n.x < 0 || (n.x == 0 && (n.y < 0 || (n.y == 0 && n.z < 0)))) n = -n;
      const Vec3& a = mesh.vertices[mesh.triangles[t][0]];
      auto q = [](double x) { return std::lround(x * 1e7); };
      const auto key = std::make_tuple(mat, q(n.x), q(n.y), q(n.z), q(dot(n, a)));
      auto [it, fresh] = index.try_emplace(key, planes.size());
      if (fresh) {
        MirrorPlane m;
        m.material = mat;
        m.point = a;
        m.normal = n;
        Vec3 b;
        orthonormal_basis(n, m.axis_u, b);
        m.axis_v = b;
        planes.push_back(m);
      }
      MirrorPlane& m = planes[it->second];
      std::array<double, 6> c{};
      for (int k = 0; k < 3; ++k) {
        const Vec3 d = mesh.vertices[mesh.triangles[t][k]] - m.point;
        c[2 * k] = dot(d, m.axis_u);
        c[2 * k + 1] = dot(d, m.axis_v);
      }
      m.corners.push_back(c);
      m.triangle_ids.push_back(static_cast<int>(n_prims + global));
    }
  for (MirrorPlane& m : planes)
    if (m.primitive < 0) m.index_triangles();
  return planes;
}

}  // namespace stokeslux
