#pragma once
// A second scalar model of the scene's materials, scored on the paths of the scalar
// transport by per-lobe reweighting (the mirror model of simulation.compare_mirror is one:
// scene/mirror_model.h). The model may change only what the delta reflection lobes
// reflect, never which lobes a material has nor their shares, so it samples the same lobes
// with the same densities: a path's weight under it is the scalar weight times, for each
// delta reflection the path took, the ratio of the two lobes' reflectance at that
// incidence. Both models then ride the same paths, and their difference has the small,
// paired variance of dE.

#include <vector>

#include "optics/material.h"

namespace stokeslux {

class ReweightedModel {
 public:
  ReweightedModel() = default;  // off
  // `model`: index for index the materials `base` with the same lobe kinds and shares.
  // Throws std::invalid_argument where they differ in more than delta reflectances.
  ReweightedModel(std::vector<Material> base, std::vector<Material> model);

  bool active() const { return !model_.empty(); }
  const std::vector<Material>& materials() const { return model_; }

  // The model's weight as a multiple of the scalar one after delta lobe k of material m
  // at incidence cosine cos_i (1 for lobes the model leaves alone).
  double factor(int m, int k, double cos_i) const;
  // The same for the sum of a material's delta reflection lobes (what a mirror-image
  // connection through a facet of material m carries).
  double factor_reflection(int m, double cos_i) const;

 private:
  std::vector<Material> base_, model_;
};

}  // namespace stokeslux
