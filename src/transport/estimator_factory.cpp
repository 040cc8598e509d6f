#include "transport/estimator_factory.h"

#include "transport/local_estimate.h"

namespace stokeslux {

std::unique_ptr<Estimator> make_estimator(EstimatorKind kind, const Scene& scene,
                                          const TransportOptions& options) {
  if (const std::string why = estimator_unavailable_reason(kind); !why.empty())
    throw UnavailableEstimator(why);
  return std::make_unique<LocalEstimator>(scene, options);
}

}  // namespace stokeslux
