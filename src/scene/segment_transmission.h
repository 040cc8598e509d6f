#pragma once
// What a shadow ray reports (Scene::transmission): blocked, or what the thin
// direction-preserving sheets it crosses (window panes' transmission, polarizers,
// retarders) do to light travelling along the segment, as one Mueller matrix in a frame
// of its own, and its scalar twin. With no sheet on the way it is the identity.

#include "optics/interaction.h"

namespace stokeslux {

struct SegmentTransmission {
  bool blocked = false;
  bool identity = true;          // nothing crossed: m is the identity and scalar 1
  Mueller m{Mueller::NoInit{}};  // meaningful only when !identity
  double scalar = 1;
  Frame frame;  // frame.dir: the light's direction along the segment; m acts in this frame

  // The light's Stokes vector (travelling along frame.dir) after the segment, expressed in
  // this transmission's frame.
  Stokes apply(const Stokes& s) const { return identity ? s : pass_through(s, frame, m); }
};

}  // namespace stokeslux
