#include "scene/reweighted_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stokeslux {

namespace {

// A delta reflection lobe's scalar reflectance at incidence cosine c; < 0: not one.
double reflectance(const Lobe& lobe, double c) {
  if (const auto* s = std::get_if<SpecularLobe>(&lobe)) return s->at_cosine(c).scalar;
  return -1;
}

}  // namespace

ReweightedModel::ReweightedModel(std::vector<Material> base, std::vector<Material> model)
    : base_(std::move(base)), model_(std::move(model)) {
  if (base_.size() != model_.size())
    throw std::invalid_argument("a reweighted model needs one material per scene material");
  for (std::size_t m = 0; m < base_.size(); ++m) {
    const Material &a = base_[m], &b = model_[m];
    bool same = a.count == b.count && a.adaptive == b.adaptive;
    for (int k = 0; same && k < a.count; ++k)
      same = a.lobes[k].index() == b.lobes[k].index() && a.share[k] == b.share[k];
    if (!same)
      throw std::invalid_argument("reweighted model: material " + std::to_string(m) +
                                  " differs in its lobes or their shares");
  }
}

double ReweightedModel::factor(int m, int k, double cos_i) const {
  const double c = std::fabs(cos_i);
  const double f = reflectance(base_[m].lobes[k], c);
  if (f < 0) return 1;
  return f > 0 ? reflectance(model_[m].lobes[k], c) / f : 0;
}

double ReweightedModel::factor_reflection(int m, double cos_i) const {
  const double c = std::fabs(cos_i);
  const Material &a = base_[m], &b = model_[m];
  double fa = 0, fb = 0;
  for (int k = 0; k < a.count; ++k) {
    const double ra = reflectance(a.lobes[k], c);
    if (ra < 0) continue;
    fa += a.share[k] * ra;
    fb += b.share[k] * reflectance(b.lobes[k], c);
  }
  return fa > 0 ? fb / fa : 1;
}

}  // namespace stokeslux
