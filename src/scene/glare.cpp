#include "scene/glare.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace stokeslux {

double guth_position_index(double sigma, double tau) {
  const double a = (35.2 - 0.31889 * tau - 1.22 * std::exp(-2 * tau / 9)) * 1e-3;
  const double b = (21 + 0.26667 * tau - 0.002963 * tau * tau) * 1e-5;
  return std::exp(a * sigma + b * sigma * sigma);
}

void view_angles(const Vec3& s, const Vec3& view, const Vec3& up, double& sigma, double& tau) {
  constexpr double kDeg = 180 / std::numbers::pi;
  const double c = std::clamp(dot(s, view), -1.0, 1.0);
  sigma = std::acos(c) * kDeg;
  const Vec3 across = s - c * view;  // the source's offset from the line of sight
  const double sin_sigma = length(across);
  const Vec3 vertical = normalize(up - dot(up, view) * view);
  // On the line of sight the plane is undefined, and p = 1 whatever tau is.
  tau = sin_sigma > 1e-12
            ? std::acos(std::clamp(std::fabs(dot(across, vertical)) / sin_sigma, 0.0, 1.0)) * kDeg
            : 0.0;
}

GlareView glare_view(const Scene& scene, const GlareObserver& o) {
  const PointDetector& eye = scene.detectors[o.detector];
  GlareView out;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    GlareSource g;
    g.light = static_cast<int>(i);
    if (light.at_infinity()) {
      g.seen = GlareSource::Seen::daylight;
      out.sources.push_back(g);
      continue;
    }
    const Vec3 to_eye = eye.position - light.center;
    g.distance = length(to_eye);
    const Vec3 w = to_eye / g.distance;  // leaving the light towards the eye
    view_angles(-w, eye.normal, o.up, g.sigma, g.tau);
    if (g.sigma >= 90) {
      g.seen = GlareSource::Seen::behind_eye;
      out.sources.push_back(g);
      continue;
    }
    double area = 0;  // projected towards the eye
    if (light.has_area()) {
      area = light.area() * std::max(0.0, dot(w, light.normal));
      g.luminance = area > 0 ? light.radiance() : 0;
    } else {
      area = light.opening.projected_area(light.to_local(w));
      g.luminance = area > 0 ? light.flux * light.emission_kernel(w) / area : 0;
    }
    const SegmentTransmission t = scene.transmission(eye.position, light.center, -1, true);
    if (t.blocked) {
      g.seen = GlareSource::Seen::hidden;
    } else if (!(g.luminance > 0)) {
      g.seen = GlareSource::Seen::dark;
      g.luminance = 0;
    } else {
      if (!t.identity) g.luminance *= t.scalar;
      g.solid_angle = area / (g.distance * g.distance);
      g.position_index = guth_position_index(g.sigma, g.tau);
      g.term = g.luminance * g.luminance * g.solid_angle / (g.position_index * g.position_index);
      out.sum += g.term;
      if (g.solid_angle < kUgrMinSolidAngle || g.solid_angle > kUgrMaxSolidAngle)
        ++out.outside_validity;
    }
    out.sources.push_back(g);
  }
  return out;
}

double unified_glare_rating(double sum, double background_luminance) {
  if (!(sum > 0) || !(background_luminance > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 8 * std::log10(0.25 * sum / background_luminance);
}

}  // namespace stokeslux
