#pragma once
// Builds the estimator a run asks for.

#include <memory>
#include <stdexcept>

#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

// Thrown for an estimator that this build does not provide (estimator_unavailable_reason).
struct UnavailableEstimator : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::unique_ptr<Estimator> make_estimator(EstimatorKind kind, const Scene& scene,
                                          const TransportOptions& options);

}  // namespace stokeslux
