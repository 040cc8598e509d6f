#include "scene/scene.h"

#include <cmath>

namespace stokeslux {

double Scene::total_flux() const {
  double sum = 0;
  for (const Light& l : lights)
    sum += l.flux;
  return sum;
}

int Scene::pick_light(double u) const {
  if (lights.size() == 1) return 0;
  double target = u * total_flux();
  for (std::size_t i = 0; i + 1 < lights.size(); ++i) {
    target -= lights[i].flux;
    if (target < 0) return static_cast<int>(i);
  }
  return static_cast<int>(lights.size()) - 1;
}

LightPoint Scene::sample_light_point(double u_light, double u1, double u2) const {
  LightPoint p;
  p.light = pick_light(u_light);
  const Light& l = lights[p.light];
  p.point = l.sample_point(u1, u2);
  p.delta = !l.has_area();
  p.pdf_area = p.delta ? light_choice(p.light) : light_pdf_area(p.light);
  return p;
}

Hit Scene::intersect(const Ray& ray, int skip, double t_min) const {
  Hit hit;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    if (static_cast<int>(i) == skip && primitives[i].planar()) continue;
    if (stokeslux::intersect(primitives[i], ray, t_min, kInfinity, hit))
      hit.primitive = static_cast<int>(i);
  }
  return hit;
}

bool Scene::occluded(const Vec3& from, const Vec3& to, int skip) const {
  const Vec3 delta = to - from;
  const double dist = length(delta);
  const Ray ray{from, delta / dist};
  // The end point usually lies on a surface (a detector on the floor): stop just short.
  const double t_max = dist * (1 - 1e-9);
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    if (static_cast<int>(i) == skip && primitives[i].planar()) continue;
    if (hit_distance(primitives[i], ray, 1e-9, t_max) != kInfinity) return true;
  }
  return false;
}

}  // namespace stokeslux
