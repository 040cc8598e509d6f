#include "scene/simulation.h"

#include <cmath>

#include "scene/results.h"

namespace stokeslux {

const char* estimator_name(EstimatorKind k) {
  switch (k) {
    case EstimatorKind::local:
      return "local";
    case EstimatorKind::complete:
      return "complete";
    case EstimatorKind::backward:
      return "backward";
    case EstimatorKind::direct:
      return "direct";
  }
  return "?";
}

const char* polarization_name(PolarizationMode m) {
  switch (m) {
    case PolarizationMode::on:
      return "on";
    case PolarizationMode::off:
      return "off";
    case PolarizationMode::both:
      return "both";
  }
  return "?";
}

std::string estimator_unavailable_reason(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::local:
    case EstimatorKind::complete:
    case EstimatorKind::backward:
      return {};
    case EstimatorKind::direct:
      break;
  }
  return std::string("estimator '") + estimator_name(kind) +
         "' is not available yet; use 'local', 'complete' or 'backward'";
}

Estimate relative_difference(const DetectorResult& d) {
  const double s = d.scalar.mean;
  if (s == 0) return {};
  const double r = d.diff.mean / s;
  return {r, std::hypot(d.diff.err / s, r * d.scalar.err / s)};
}

}  // namespace stokeslux
