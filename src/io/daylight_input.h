#pragma once
// The scene file's lights at infinity (README, "Daylight"):
//   {type: sky, model: uniform | cie_overcast | cie_general, cie_type: 1..15,
//    sun: SUN, zenith_luminance: cd/m^2 | diffuse_horizontal_illuminance: lx,
//    dop_max: 0..1, north: [0, 1, 0], up: [0, 0, 1]}
//   {type: sun, position: SUN, direct_normal_illuminance: lx, north, up}
// with SUN either {azimuth, altitude} in degrees (azimuth from north through east) or
// {latitude, longitude, date: YYYY-MM-DD, time: HH:MM[:SS], timezone: hours | IANA name}.

#include "io/yaml_reader.h"
#include "scene/lights.h"

namespace stokeslux {

Light read_sky_light(const YamlReader& r, const YAML::Node& node, const std::string& path);
Light read_sun_light(const YamlReader& r, const YAML::Node& node, const std::string& path);

}  // namespace stokeslux
