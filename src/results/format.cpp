#include "results/format.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace stokeslux {

std::string format_with_error(double mean, double err) {
  if (std::isnan(err)) return fmt::format("{:.6g} ± unknown", mean);  // one sample
  if (!(err > 0)) return fmt::format("{:.6g} ± 0", mean);
  const int decimals = 1 - static_cast<int>(std::floor(std::log10(err)));
  // Round-off (a dE of 1e-15 lx where nothing differs) in exponent form, not as a row of
  // zeros.
  if (decimals > 12) return fmt::format("{:.2g} ± {:.2g}", mean, err);
  return fmt::format("{:.{}f} ± {:.{}f}", mean, std::max(decimals, 0), err, std::max(decimals, 0));
}

std::string format_duration(double s) {
  if (s < 60) return fmt::format("{:.1f} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", int(s / 60), int(std::fmod(s, 60)));
  return fmt::format("{} h {:02d} min", int(s / 3600), int(std::fmod(s, 3600) / 60));
}

}  // namespace stokeslux
