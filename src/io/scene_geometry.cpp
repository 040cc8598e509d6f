#include "io/scene_geometry.h"

#include <cmath>
#include <numbers>

#include "scene/light_report.h"

namespace stokeslux {

namespace {

nlohmann::ordered_json point(const Vec3& p) {
  return {p.x, p.y, p.z};
}

// A circle of radius r about c in the plane with unit normal n.
nlohmann::ordered_json circle(const Vec3& c, const Vec3& n, double r) {
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  nlohmann::ordered_json poly = nlohmann::ordered_json::array();
  for (int i = 0; i < 32; ++i) {
    const double a = 2 * std::numbers::pi * i / 32;
    poly.push_back(point(c + r * (std::cos(a) * t + std::sin(a) * b)));
  }
  return poly;
}

}  // namespace

nlohmann::ordered_json scene_geometry_json(const Scene& scene) {
  nlohmann::ordered_json surfaces = nlohmann::ordered_json::array();
  for (const Primitive& p : scene.primitives) {
    if (p.light >= 0) continue;
    switch (p.kind) {
      case ShapeKind::rect: {
        const Vec3 u = p.half_u * p.u_axis, v = p.half_v * p.v_axis;
        surfaces.push_back(
            nlohmann::ordered_json::array({point(p.center - u - v), point(p.center + u - v),
                                           point(p.center + u + v), point(p.center - u + v)}));
        break;
      }
      case ShapeKind::disc:
        surfaces.push_back(circle(p.center, p.normal, p.radius));
        break;
      default:  // a sphere: its outline seen from above and from the side
        surfaces.push_back(circle(p.center, {0, 0, 1}, p.radius));
        surfaces.push_back(circle(p.center, {0, 1, 0}, p.radius));
    }
  }
  std::size_t total = 0;
  for (const TriangleMesh& m : scene.meshes)
    total += m.triangles.size();
  const std::size_t step = total > kMaxTriangles ? (total + kMaxTriangles - 1) / kMaxTriangles : 1;
  std::size_t n = 0;
  for (const TriangleMesh& m : scene.meshes)
    for (const auto& t : m.triangles)
      if (n++ % step == 0)
        surfaces.push_back(nlohmann::ordered_json::array(
            {point(m.vertices[t[0]]), point(m.vertices[t[1]]), point(m.vertices[t[2]])}));
  nlohmann::ordered_json lights = nlohmann::ordered_json::array();
  for (const Light& l : scene.lights)
    lights.push_back({{"type", light_kind_name(l.kind)}, {"position", point(l.center)}});
  const std::vector<int> grid_of = grid_of_detectors(scene);
  nlohmann::ordered_json grids = nlohmann::ordered_json::array();
  for (const DetectorGrid& g : scene.grids) {
    grids.push_back({{"name", g.name},
                     {"outline", nlohmann::ordered_json::array(
                                     {point(g.corner), point(g.corner + g.u),
                                      point(g.corner + g.u + g.v), point(g.corner + g.v)})}});
  }
  nlohmann::ordered_json detectors = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < scene.detectors.size(); ++k)
    if (grid_of[k] < 0)
      detectors.push_back({{"name", scene.detectors[k].name},
                           {"position", point(scene.detectors[k].position)},
                           {"normal", point(scene.detectors[k].normal)}});
  nlohmann::ordered_json j;
  j["surfaces"] = surfaces;
  j["triangles_drawn_every"] = step;
  j["lights"] = lights;
  j["detectors"] = detectors;
  j["grids"] = grids;
  return j;
}

}  // namespace stokeslux
