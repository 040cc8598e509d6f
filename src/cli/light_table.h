#pragma once
// The luminaire report on the console: a line per light (scene/light_report.h).

#include <string>

#include "scene/scene.h"

namespace stokeslux {

std::string light_table(const Scene& scene);

}  // namespace stokeslux
