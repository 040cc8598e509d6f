#pragma once
// The per-detector quantities the outputs report, one table that every writer reads: the
// JSON (its keys), the CSV (its columns, in this order), the console and Markdown tables
// (their columns and headings, and the legend under a Markdown table). Adding a quantity
// here adds it to each of them.

#include <string>
#include <vector>

#include "results/results.h"

namespace stokeslux {

struct Quantity {
  const char* key;      // JSON key; the CSV column unless csv_key is set
  const char* csv_key;  // nullptr: key
  // What the run must compute for the quantity to exist (else the JSON leaves it out and
  // the CSV leaves its cells empty).
  enum Needs { always, polarized, scalar, both, local_pol, local_scalar, local, reweighted } needs;
  Estimate (*get)(const DetectorResult&);
  int digits;  // significant digits of the mean in the CSV
  // The tables: the heading, and how the value is shown there: in its own unit (lx), as
  // a ratio in per cent, or in per cent of another quantity ("E": E_pol, or E_scalar
  // without polarized transport). tabled = false: only in the JSON and the CSV.
  const char* label;
  enum Shown { lux, percent, percent_of } shown;
  const char* of;  // shown == percent_of: that quantity's key, or "E"
  bool tabled;
  // What the Markdown legend says of the quantity (empty: nothing).
  std::string (*note)(const RunResult&);
};

// In CSV order: E_pol, E_scalar, dE, rel_diff, E_direct, E_indirect, E_pol_local,
// E_scalar_local, missed_by_local, E_mirror, dE_angular.
const std::vector<Quantity>& reported_quantities();

// Whether run r computed q, as the JSON counts it (the local estimate's part only where it
// is a part, not the whole estimate) and as the CSV does (whose rows keep every column,
// with E_pol, E_scalar, dE and rel_diff always filled: zeros where not computed).
bool in_json(const Quantity& q, const RunResult& r);
bool in_csv(const Quantity& q, const RunResult& r);

// The quantities a table of run r shows, in order (tabled and computed).
std::vector<const Quantity*> table_quantities(const RunResult& r);
// A table's heading of q, with its unit: "E_pol (lx)", "missed by local (% of E)".
std::string table_heading(const Quantity& q);
// The value a table shows for q at detector d of run r, in the heading's unit.
Estimate table_value(const Quantity& q, const DetectorResult& d, const RunResult& r);

}  // namespace stokeslux
