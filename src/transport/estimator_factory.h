#pragma once
// Builds the estimator a run asks for.

#include <memory>

#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

std::unique_ptr<Estimator> make_estimator(EstimatorKind kind, const Scene& scene,
                                          const TransportOptions& options);

}  // namespace stokeslux
