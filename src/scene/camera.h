#pragma once
// Cameras: images of the luminance and its polarization. A pixel is estimated by backward
// walks from the camera's position through points of the pixel (a box filter), each
// carrying the whole Mueller product of its path, so the pixel gets the Stokes vector of
// the luminance arriving along its ray, in the camera's frame: reference axis x = the
// image's right, y = the image's up, the light travelling towards the camera (right-handed:
// right x up = towards the camera). S1 > 0: more light polarized along the image's
// horizontal; the angle of linear polarization 1/2 atan2(S2, S1) counts from the image's
// right towards its up.
//
// Projections: perspective (fov the full horizontal angle, square pixels) and fisheye
// (equidistant, 180 degrees across the image's smaller side: the angle from the view
// direction grows linearly with the distance from the centre; pixels outside the circle
// see nothing).

#include <string>

#include "core/frame.h"
#include "core/vec3.h"

namespace stokeslux {

constexpr std::size_t kMaxCameraPixels = std::size_t(1) << 22;

struct Camera {
  std::string name;
  Vec3 position;
  Vec3 forward{0, 1, 0}, right{1, 0, 0}, up{0, 0, 1};  // unit, right-handed: right x up = -forward
  enum class Projection { perspective, fisheye } projection = Projection::perspective;
  double fov = 60;  // degrees, perspective: the full horizontal angle
  int width = 320, height = 240;
  int samples = 64;  // per pixel

  // Aims the camera at `look_at` with `up_hint` the image's up (any vector not parallel to
  // the view). False if the view is degenerate.
  bool aim(const Vec3& look_at, const Vec3& up_hint);
  // The direction into the scene through image point (x, y), x in [0, width) to the right,
  // y in [0, height) downwards from the top row; false outside a fisheye's circle.
  bool ray(double x, double y, Vec3& dir) const;
  // The Stokes frame of the light arriving along -dir at the camera.
  Frame pixel_frame(const Vec3& dir) const;
  std::size_t pixels() const { return static_cast<std::size_t>(width) * height; }
};

}  // namespace stokeslux
