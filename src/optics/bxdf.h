#pragma once
// What every scattering lobe shares (in the manner of pbrt-v4's base/bxdf.h): flags that
// say what a lobe does, the transport mode, and the records of evaluation and sampling.
//
// Direction conventions: d_in is the direction the light travels when it arrives, d_out
// the direction it travels when it leaves. Mueller matrices map Stokes components in the
// frame (d_in, SurfaceFrame::axis(d_in)) to components in (d_out, axis(d_out)). Paths are
// traced either with the light (forward, photons carrying flux) or against it (backward,
// from a detector, carrying importance); samplers take the tracing direction `dir` and
// return the next tracing direction, and always report the light's own Mueller matrix.

#include "core/mueller.h"
#include "core/vec3.h"

namespace stokeslux {

enum BxdfFlags : unsigned {
  kReflection = 1u,    // light leaves on the side it arrived
  kTransmission = 2u,  // light leaves on the other side
  kDelta = 4u,         // a single direction (no density): never hit by a connection
  kNull = 8u,          // direction-preserving transmission (thin sheets): shadow rays pass it
};

// Which quantity a path carries. Radiance changes by (n_t / n_i)^2 across a refracting
// interface; flux does not. Forward photon paths carry flux, backward paths from a
// detector carry importance and so collect radiance.
enum class TransportMode { flux, radiance };

// A lobe's value for a pair of directions: the Mueller matrix (per steradian for a
// non-delta lobe, a BRDF; per unit flux for a delta lobe) and its scalar twin, what a
// polarization-blind program uses in its place.
struct LobeValue {
  Mueller m;
  double scalar = 0;
};

// One sampled scattering event. weight is the Mueller matrix of the light (in the frames
// above) times |cos| of the sampled direction over its density (non-delta), or the delta
// matrix over its probability; scalar_weight is its twin.
struct BxdfSample {
  Vec3 direction;                     // the next tracing direction
  Mueller weight{Mueller::NoInit{}};  // written by every sampler that returns valid
  double scalar_weight = 0;
  unsigned flags = 0;  // of the sampled lobe
  int lobe = -1;       // its index in the material
  bool valid = false;  // false: the path ends here (absorbed, or no lobe)

  bool delta() const { return flags & kDelta; }
};

}  // namespace stokeslux
