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

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::histories:
      return "histories";
    case StopReason::target_rel_error:
      return "target_rel_error";
    case StopReason::time_limit:
      return "time_limit";
  }
  return "?";
}

Estimate relative_difference(const DetectorResult& d) {
  const double s = d.scalar.mean;
  if (s == 0) return {};
  const double r = d.diff.mean / s;
  return {r, std::hypot(d.diff.err / s, r * d.scalar.err / s)};
}

double relative_error(const DetectorResult& d, bool polarized) {
  const Estimate& e = polarized ? d.pol : d.scalar;
  return e.mean != 0 ? std::fabs(e.err / e.mean) : 0;
}

double figure_of_merit(double rel_error, double seconds) {
  return rel_error > 0 && seconds > 0 ? 1 / (rel_error * rel_error * seconds) : 0;
}

}  // namespace stokeslux
