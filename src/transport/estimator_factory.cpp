#include "transport/estimator_factory.h"

#include "transport/backward.h"
#include "transport/complete.h"
#include "transport/local_estimate.h"

namespace stokeslux {

std::unique_ptr<Estimator> make_estimator(EstimatorKind kind, const Scene& scene,
                                          const TransportOptions& options) {
  if (const std::string why = estimator_unavailable_reason(kind); !why.empty())
    throw UnavailableEstimator(why);
  switch (kind) {
    case EstimatorKind::complete:
      return std::make_unique<CompleteEstimator>(scene, options);
    case EstimatorKind::backward:
      return std::make_unique<BackwardEstimator>(scene, options);
    default:
      return std::make_unique<LocalEstimator>(scene, options);
  }
}

}  // namespace stokeslux
