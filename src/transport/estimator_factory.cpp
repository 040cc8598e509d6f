#include "transport/estimator_factory.h"

#include "transport/backward.h"
#include "transport/complete.h"
#include "transport/direct.h"
#include "transport/local_estimate.h"

namespace stokeslux {

std::unique_ptr<Estimator> make_estimator(EstimatorKind kind, const Scene& scene,
                                          const TransportOptions& options) {
  switch (kind) {
    case EstimatorKind::complete:
      return std::make_unique<CompleteEstimator>(scene, options);
    case EstimatorKind::backward:
      return std::make_unique<BackwardEstimator>(scene, options);
    case EstimatorKind::direct:
      return std::make_unique<DirectEstimator>(scene, options);
    case EstimatorKind::local:
      break;
  }
  return std::make_unique<LocalEstimator>(scene, options);
}

}  // namespace stokeslux
