#include "results/quantities.h"

#include <string_view>

#include <fmt/format.h>

namespace stokeslux {

namespace {

std::string no_note(const RunResult&) {
  return {};
}

}  // namespace

const std::vector<Quantity>& reported_quantities() {
  using Q = Quantity;
  static const std::vector<Quantity> q = {
      {"E_pol", nullptr, Q::polarized, [](const DetectorResult& d) { return d.pol; }, 9, "E_pol",
       Q::lux, nullptr, true, no_note},
      {"E_scalar", nullptr, Q::scalar, [](const DetectorResult& d) { return d.scalar; }, 9,
       "E_scalar", Q::lux, nullptr, true, no_note},
      {"dE", nullptr, Q::both, [](const DetectorResult& d) { return d.diff; }, 6, "dE", Q::lux,
       nullptr, true,
       [](const RunResult&) { return std::string("dE = E_pol - E_scalar on the same paths."); }},
      {"rel_diff", nullptr, Q::both, [](const DetectorResult& d) { return relative_difference(d); },
       6, "dE / E_scalar", Q::percent, nullptr, true, no_note},
      {"E_direct", nullptr, Q::always, [](const DetectorResult& d) { return d.direct; }, 9,
       "E_direct", Q::lux, nullptr, true,
       [](const RunResult&) {
         return std::string("E_direct is the light reaching a detector straight from a light.");
       }},
      {"E_indirect", nullptr, Q::always, [](const DetectorResult& d) { return d.indirect; }, 9,
       "E_indirect", Q::lux, nullptr, false, no_note},
      {"E_pol_local", nullptr, Q::local_pol, [](const DetectorResult& d) { return d.local_pol; }, 9,
       "E_pol local", Q::lux, nullptr, true, no_note},
      {"E_scalar_local", nullptr, Q::local_scalar,
       [](const DetectorResult& d) { return d.local_scalar; }, 9, "E_scalar local", Q::lux, nullptr,
       true, no_note},
      {"missed_by_local", "missed", Q::local, [](const DetectorResult& d) { return d.missed; }, 6,
       "missed by local", Q::percent_of, "E", true,
       [](const RunResult& r) {
         return fmt::format(
             "E_pol and E_scalar are the {} estimate; \"local\" is the paper's pure local\n"
             "estimate on the same histories, which misses every path whose last reflection\n"
             "before the detector is specular (\"missed\", in % of the {} {}).",
             estimator_name(r.settings.estimator), estimator_name(r.settings.estimator),
             r.settings.transport.polarized ? "E_pol" : "E_scalar");
       }},
      {"E_mirror", nullptr, Q::reweighted, [](const DetectorResult& d) { return d.reweighted; }, 9,
       "E_mirror", Q::lux, nullptr, true,
       [](const RunResult& r) {
         return fmt::format(
             "E_mirror is the polarization-blind mirror model on the same paths: every Fresnel "
             "lobe\nreplaced by a constant reflectance {} at every angle; E_scalar - E_mirror (in "
             "% of\nE_mirror) is the effect of Fresnel's angular dependence.",
             r.settings.compare_mirror);
       }},
      {"dE_angular", nullptr, Q::reweighted,
       [](const DetectorResult& d) { return d.reweighted_diff; }, 6, "E_scalar - E_mirror",
       Q::percent_of, "E_mirror", true, no_note},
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
    case Quantity::reweighted:
      return t.reweighted;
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
    case Quantity::reweighted:
      return r.settings.transport.reweighted;
    default:
      return true;
  }
}

std::vector<const Quantity*> table_quantities(const RunResult& r) {
  std::vector<const Quantity*> out;
  for (const Quantity& q : reported_quantities())
    if (q.tabled && in_json(q, r)) out.push_back(&q);
  return out;
}

std::string table_heading(const Quantity& q) {
  switch (q.shown) {
    case Quantity::percent:
      return std::string(q.label) + " (%)";
    case Quantity::percent_of:
      return fmt::format("{} (% of {})", q.label, q.of);
    default:
      return std::string(q.label) + " (lx)";
  }
}

Estimate table_value(const Quantity& q, const DetectorResult& d, const RunResult& r) {
  const Estimate e = q.get(d);
  if (q.shown == Quantity::percent) return {100 * e.mean, 100 * e.err};
  if (q.shown != Quantity::percent_of) return e;
  double whole = 0;
  if (std::string_view(q.of) == "E") {
    whole = r.settings.transport.polarized ? d.pol.mean : d.scalar.mean;
  } else {
    for (const Quantity& w : reported_quantities())
      if (std::string_view(w.key) == q.of) whole = w.get(d).mean;
  }
  if (whole == 0) return {};
  return {100 * e.mean / whole, 100 * e.err / whole};
}

}  // namespace stokeslux
