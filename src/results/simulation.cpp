#include "results/simulation.h"

#include <algorithm>
#include <cmath>

#include "results/results.h"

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
    case StopReason::unscored:
      return "unscored";
    case StopReason::interrupted:
      return "interrupted";
  }
  return "?";
}

const char* target_quantity_name(TargetQuantity q) {
  switch (q) {
    case TargetQuantity::primary:
      return "E";
    case TargetQuantity::pol:
      return "E_pol";
    case TargetQuantity::scalar:
      return "E_scalar";
    case TargetQuantity::diff:
      return "dE";
  }
  return "?";
}

Estimate relative_difference(const DetectorResult& d) {
  const double s = d.scalar.mean;
  if (s == 0) return {};
  // Var(D / S) = (Var D - 2 r Cov(D, S) + r^2 Var S) / S^2 to first order, r = D / S.
  const double r = d.diff.mean / s;
  const double var =
      d.diff.err * d.diff.err - 2 * r * d.cov_diff_scalar + r * r * d.scalar.err * d.scalar.err;
  return {r, std::sqrt(std::max(0.0, var)) / std::fabs(s)};
}

double relative_error(const DetectorResult& d, bool polarized) {
  const Estimate& e = polarized ? d.pol : d.scalar;
  return e.mean != 0 ? std::fabs(e.err / e.mean) : 0;
}

double figure_of_merit(double rel_error, double seconds) {
  return rel_error > 0 && seconds > 0 ? 1 / (rel_error * rel_error * seconds) : 0;
}

}  // namespace stokeslux
