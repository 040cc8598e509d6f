#pragma once
// The collisions of one history's forward paths, kept so that other walks of the same
// history can gather the light they send on: complete's near passes, where a detector's
// near-field vertex takes the indirect light arriving there from the history's light paths
// (shared light subpaths) instead of walking on alone (docs/physics.md, complete: near
// fields, "shared light paths").
//
// A collision z with Stokes weight Q (flux) arriving along d_in sends towards a point y,
// along unit w = (y - z) / |y - z|, the intensity of eq. 20's kernel,
//   [R rho(z; d_in -> w) R] Q cos(at z),
// and y receives it as illuminance times cos(at y) / |y - z|^2: the local estimate of the
// light arriving at y, with y in the role of a detector.

#include <vector>

#include "optics/interaction.h"
#include "scene/scene.h"

namespace stokeslux {

struct LightVertex {
  Vec3 point;
  SurfaceFrame sf;
  int primitive = -1;
  int material = -1;
  int light = -1;    // the light the path started at
  Vec3 d_in;         // the arriving direction of travel
  Stokes Q;          // the arriving Stokes weight (flux)
  double q = 0;      // its scalar twin
  double ratio = 0;  // the reweighted model's weight / q (0: off)
  // A Lambertian-only surface sends the same depolarized intensity per cosine every way
  // on its lit side: f Q0 and f q, computed once.
  bool lambertian = false;
  double pol_out = 0, scalar_out = 0;
  double side = 0;  // dot(d_in, n): the lit side is where dot(w, n) has the other sign
};

// What a light vertex sends towards unit direction w: its Stokes vector (intensity per
// unit cosine already times the cosine at the vertex) and the scalar twin. False when it
// sends nothing that way.
bool light_sent(const Scene& scene, const LightVertex& z, const Vec3& w, bool pol_on,
                bool scalar_on, Stokes& pol, double& scalar);

}  // namespace stokeslux
