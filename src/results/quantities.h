#pragma once
// The per-detector quantities the outputs report, one table that every writer reads: the
// JSON (its keys), the CSV (its columns, in this order) and whatever else lists results.
// Adding a quantity here adds it to each of them.

#include <vector>

#include "results/results.h"

namespace stokeslux {

struct Quantity {
  const char* key;      // JSON key; the CSV column unless csv_key is set
  const char* csv_key;  // nullptr: key
  // What the run must compute for the quantity to exist (else the JSON leaves it out and
  // the CSV leaves its cells empty).
  enum Needs { always, polarized, scalar, both, local_pol, local_scalar, local, mirror } needs;
  Estimate (*get)(const DetectorResult&);
  int digits;  // significant digits of the mean in the CSV
};

// In CSV order: E_pol, E_scalar, dE, rel_diff, E_direct, E_indirect, E_pol_local,
// E_scalar_local, missed_by_local, E_mirror, dE_angular.
const std::vector<Quantity>& reported_quantities();

// Whether run r computed q, as the JSON counts it (the local estimate's part only where it
// is a part, not the whole estimate) and as the CSV does (whose rows keep every column,
// with E_pol, E_scalar, dE and rel_diff always filled: zeros where not computed).
bool in_json(const Quantity& q, const RunResult& r);
bool in_csv(const Quantity& q, const RunResult& r);

}  // namespace stokeslux
