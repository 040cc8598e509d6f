#pragma once
// A stokeslux material from an MTL material (a mesh's `materials: from_mtl`), for OBJ
// files exported by modelling tools, whose MTL describes colours rather than optics:
//  - d < 1 (or Tr > 0): a thin pane (thin_dielectric) of index Ni (1.5 where Ni is not
//    above 1), clear;
//  - Ks not black: glossy paint (coated_diffuse): a coating of index Ni (1.5 where not
//    given) with GGX roughness sqrt(2 / (Ns + 2)) (the Beckmann width matching a Phong
//    exponent, Walter et al. 2007), over a Lambertian base of Kd's luminance;
//  - otherwise Lambertian with the luminance-weighted reflectance of Kd (Rec. 709 weights
//    0.2126 R + 0.7152 G + 0.0722 B).
// `description` says which, for the luminaire-style report of `check`.

#include <string>

#include "io/obj_file.h"
#include "optics/material.h"

namespace stokeslux {

Material material_from_mtl(const MtlMaterial& m, std::string& description);

}  // namespace stokeslux
