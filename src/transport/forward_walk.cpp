#include "transport/forward_walk.h"

namespace stokeslux {

std::vector<int> light_primitives(const Scene& scene) {
  std::vector<int> out(scene.lights.size(), -1);
  for (std::size_t i = 0; i < scene.primitives.size(); ++i)
    if (scene.primitives[i].light >= 0) out[scene.primitives[i].light] = static_cast<int>(i);
  return out;
}

}  // namespace stokeslux
