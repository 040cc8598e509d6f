#pragma once
// The polarization-blind "standard modelling" compared with in simulation.compare_mirror:
// every Fresnel specular lobe replaced by a mirror of constant reflectance at every angle,
// with the same share, as a model reweighted on the scalar paths (scene/reweighted_model.h).

#include <vector>

#include "optics/material.h"

namespace stokeslux {

std::vector<Material> constant_mirror_model(const std::vector<Material>& materials,
                                            double reflectance);

}  // namespace stokeslux
