#include "transport/light_vertices.h"

#include <cmath>

namespace stokeslux {

bool light_sent(const Scene& scene, const LightVertex& z, const Vec3& w, bool pol_on,
                bool scalar_on, Stokes& pol, double& scalar) {
  const double cos_w = dot(w, z.sf.n);
  if (z.lambertian) {
    if (cos_w * z.side >= 0) return false;  // behind the surface: no reflection there
    const double c = std::fabs(cos_w);
    if (pol_on) pol = unpolarized(z.pol_out * c, make_frame(w, z.sf.n));
    scalar = scalar_on ? z.scalar_out * c : 0;
    return true;
  }
  // Any other non-delta lobe: its Mueller BRDF towards w, through the interaction step (as
  // the local estimate scores a detector).
  const double c = std::fabs(cos_w);
  const LobeValue f = scene.materials[z.material].eval(z.sf, z.d_in, w);
  if (pol_on) {
    pol = interact(z.Q, z.sf, w, f.m);
    for (double& x : pol.L)
      x *= c;
  }
  scalar = scalar_on ? f.scalar * z.q * c : 0;
  return (pol_on && pol.L[0] != 0) || scalar != 0;
}

}  // namespace stokeslux
