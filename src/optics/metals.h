#pragma once
// Named metals: complex refractive indices n + i k at 555 nm (the peak of the photopic
// luminous efficiency V(lambda)), usable wherever a scene file takes an `ior`.
//   aluminium 1.02 + 6.56i, silver 0.25 + 3.61i, gold 0.66 + 2.53i, copper 0.90 + 2.60i:
//     Hagemann, Gudat and Kunz, "Optical constants from the far infrared to the x-ray
//     region", DESY report SR-74/7 (1974), interpolated linearly in wavelength;
//   chromium 2.94 + 4.24i: the Lorentz-Drude model of Rakic, Djurisic, Elazar and Majewski,
//     Appl. Opt. 37, 5271 (1998), evaluated at 2.234 eV.
// A polished sample reflects somewhat less than these give (oxide layers, roughness); they
// are a physically consistent default, not a measurement of a particular reflector.

#include <string>
#include <string_view>

#include "optics/fresnel.h"

namespace stokeslux {

// The index of a named metal (also "aluminum"), or nullptr.
const Complex* named_metal(std::string_view name);
// The names, comma-separated, for messages.
std::string metal_names();

}  // namespace stokeslux
