#pragma once
// Running sums for the mean and standard error of per-history scores (OpenMC-style
// tallies: mean and standard deviation of the mean).

#include <cmath>
#include <cstdint>

namespace stokeslux {

struct SampleSum {
  double sum = 0, sum2 = 0;

  void add(double x) {
    sum += x;
    sum2 += x * x;
  }
  void merge(const SampleSum& o) {
    sum += o.sum;
    sum2 += o.sum2;
  }
  double mean(std::uint64_t n) const { return n ? sum / static_cast<double>(n) : 0; }
  // Standard error of the mean from the per-history sample variance.
  double standard_error(std::uint64_t n) const {
    if (n < 2) return 0;
    const double dn = static_cast<double>(n);
    const double m = sum / dn;
    const double var = (sum2 / dn - m * m) * dn / (dn - 1);
    return var > 0 ? std::sqrt(var / dn) : 0;
  }
};

}  // namespace stokeslux
