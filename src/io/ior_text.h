#pragma once
// Refractive indices as users write them: "1.5" for a dielectric, "0.96+6.69i" (or with j)
// for a metal, or a metal's name (optics/metals.h). Shared by the command line and scene files.

#include <string>
#include <string_view>

#include "optics/fresnel.h"

namespace stokeslux {

struct IorParse {
  Complex value;
  std::string error;  // empty on success
};

// Parses and checks physical sense: finite, real part > 0, imaginary part >= 0 (a negative
// extinction coefficient would be a medium that amplifies light).
IorParse parse_ior(std::string_view text);

// Checks an already numeric index the same way; returns the error or an empty string.
std::string check_ior(Complex n);

}  // namespace stokeslux
