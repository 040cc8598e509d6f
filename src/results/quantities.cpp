#include "results/quantities.h"

namespace stokeslux {

const std::vector<Quantity>& reported_quantities() {
  static const std::vector<Quantity> q = {
      {"E_pol", nullptr, Quantity::polarized, [](const DetectorResult& d) { return d.pol; }, 9},
      {"E_scalar", nullptr, Quantity::scalar, [](const DetectorResult& d) { return d.scalar; }, 9},
      {"dE", nullptr, Quantity::both, [](const DetectorResult& d) { return d.diff; }, 6},
      {"rel_diff", nullptr, Quantity::both,
       [](const DetectorResult& d) { return relative_difference(d); }, 6},
      {"E_direct", nullptr, Quantity::always, [](const DetectorResult& d) { return d.direct; }, 9},
      {"E_indirect", nullptr, Quantity::always, [](const DetectorResult& d) { return d.indirect; },
       9},
      {"E_pol_local", nullptr, Quantity::local_pol,
       [](const DetectorResult& d) { return d.local_pol; }, 9},
      {"E_scalar_local", nullptr, Quantity::local_scalar,
       [](const DetectorResult& d) { return d.local_scalar; }, 9},
      {"missed_by_local", "missed", Quantity::local,
       [](const DetectorResult& d) { return d.missed; }, 6},
      {"E_mirror", nullptr, Quantity::mirror, [](const DetectorResult& d) { return d.mirror; }, 9},
      {"dE_angular", nullptr, Quantity::mirror, [](const DetectorResult& d) { return d.angular; },
       6},
  };
  return q;
}

bool in_json(const Quantity& q, const RunResult& r) {
  const TransportOptions& t = r.settings.transport;
  switch (q.needs) {
    case Quantity::polarized:
      return t.polarized;
    case Quantity::scalar:
      return t.scalar;
    case Quantity::both:
      return t.polarized && t.scalar;
    case Quantity::local_pol:
      return r.reports_local_part() && t.polarized;
    case Quantity::local_scalar:
      return r.reports_local_part() && t.scalar;
    case Quantity::local:
      return r.reports_local_part();
    case Quantity::mirror:
      return t.mirror_model;
    default:
      return true;
  }
}

bool in_csv(const Quantity& q, const RunResult& r) {
  switch (q.needs) {
    case Quantity::local_pol:
    case Quantity::local_scalar:
    case Quantity::local:
      return r.has_local_part;
    case Quantity::mirror:
      return r.settings.transport.mirror_model;
    default:
      return true;
  }
}

}  // namespace stokeslux
