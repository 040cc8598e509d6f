#include "scene/mirror_model.h"

namespace stokeslux {

std::vector<Material> constant_mirror_model(const std::vector<Material>& materials,
                                            double reflectance) {
  std::vector<Material> out;
  for (const Material& m : materials) {
    Material t = m;
    for (int k = 0; k < t.count; ++k)
      if (auto* s = std::get_if<SpecularLobe>(&t.lobes[k]);
          s && s->model == SpecularLobe::Model::fresnel) {
        s->model = SpecularLobe::Model::mirror;
        s->reflectance = reflectance;
      }
    t.refresh();
    out.push_back(t);
  }
  return out;
}

}  // namespace stokeslux
