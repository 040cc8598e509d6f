#include "results/checks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace stokeslux {

namespace {

constexpr double kMaxRelError = 0.05;
constexpr double kMaxVov = 0.1;
constexpr double kMinTailSlope = 3;
constexpr double kMaxTailSlope = 10;
constexpr std::size_t kMinTailPoints = 10;
// The largest kTailSize scores are the distribution's tail only in a long run: in a short
// one they are its top few per cent, whose slope is that of the body (bounded scores
// showed slopes of 2.5-3 at 3,000 histories and none below 3 at 50,000).
constexpr std::uint64_t kMinTailHistories = 50000;
// A history-to-history spread below this fraction of the mean is round-off: the score is a
// constant (a real estimate's spread is of the order of its mean; 1e-6 would take 10^12
// histories of a score that varies to show up in R).
constexpr double kExactSpread = 1e-6;

// Least-squares slope of y against x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
  }
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - sx / n) * (x[i] - sx / n);
    sxy += (x[i] - sx / n) * (y[i] - sy / n);
  }
  return sxx > 0 ? sxy / sxx : 0;
}

}  // namespace

double bin_rel_error(const TallyArray& t, std::size_t bin, std::uint64_t n, Checked c,
                     bool per_history) {
  const double mean = t.mean(bin, t.channel(c), n);
  const double err = per_history ? t.sum(bin, t.channel(c)).standard_error(n)
                                 : t.standard_error(bin, t.channel(c), n);
  return mean != 0 ? std::fabs(err / mean) : 0;
}

void ErrorHistory::chunk_merged(std::uint64_t chunks, std::uint64_t n, double t,
                                const TallyArray& total) {
  if (chunks % step_ != 0) return;
  n_.push_back(n);
  t_.push_back(t);
  for (std::size_t b = 0; b < bins_; ++b)
    r_.push_back(static_cast<float>(bin_rel_error(total, b, n, Checked::E, true)));
  for (std::size_t b = 0; b < diff_bins_; ++b)
    r_.push_back(static_cast<float>(bin_rel_error(total, b, n, Checked::dE, true)));
  if (n_.size() < kMaxSnapshots) return;
  // Keep every second snapshot (those at multiples of the doubled step).
  const std::size_t row = bins_ + diff_bins_;
  std::size_t kept = 0;
  for (std::size_t i = 1; i < n_.size(); i += 2, ++kept) {
    n_[kept] = n_[i];
    t_[kept] = t_[i];
    std::copy_n(r_.begin() + static_cast<std::ptrdiff_t>(i * row), row,
                r_.begin() + static_cast<std::ptrdiff_t>(kept * row));
  }
  n_.resize(kept);
  t_.resize(kept);
  r_.resize(kept * row);
  step_ *= 2;
}

void ErrorHistory::write(ByteWriter& out) const {
  out.put<std::uint64_t>(bins_);
  out.put<std::uint64_t>(diff_bins_);
  out.put(step_);
  out.put_vector(n_);
  out.put_vector(t_);
  out.put_vector(r_);
}

void ErrorHistory::read(ByteReader& in) {
  if (in.get<std::uint64_t>() != bins_ || in.get<std::uint64_t>() != diff_bins_)
    throw BadBytes("the error history is of other bins");
  step_ = in.get<std::uint64_t>();
  n_ = in.get_vector<std::uint64_t>(kMaxSnapshots);
  t_ = in.get_vector<double>(kMaxSnapshots);
  r_ = in.get_vector<float>(kMaxSnapshots * (bins_ + diff_bins_));
  if (step_ == 0 || (step_ & (step_ - 1)) != 0 || t_.size() != n_.size() ||
      r_.size() != n_.size() * (bins_ + diff_bins_))
    throw BadBytes("the error history does not fit together");
  // Snapshots in the order they were taken, at finite times (a checkpoint is user input).
  for (std::size_t i = 0; i < n_.size(); ++i)
    if (!std::isfinite(t_[i]) || t_[i] < 0 || (i > 0 && (n_[i] < n_[i - 1] || t_[i] < t_[i - 1])))
      throw BadBytes("the error history is out of order");
}

float ErrorHistory::rel_error(std::size_t i, std::size_t bin, Checked c) const {
  const std::size_t row = bins_ + diff_bins_;
  if (c == Checked::E) return r_[i * row + bin];
  return bin < diff_bins_ ? r_[i * row + bins_ + bin] : std::numeric_limits<float>::quiet_NaN();
}

TallyChecks check_tally(const TallyArray& t, std::size_t bin, std::uint64_t n, double seconds,
                        double traced_seconds, const ErrorHistory& history, Checked which) {
  TallyChecks c;
  const int w = static_cast<int>(which);
  const SampleSum& s = t.sum(bin, t.channel(which));
  const double dn = static_cast<double>(n);
  c.mean = t.mean(bin, t.channel(which), n);
  // Scored by a history, or computed exactly (a detector lit only by point-like lights'
  // direct light has a mean without variance).
  c.scored = s.sum != 0 || s.sum2 != 0 || c.mean != 0;
  c.R = bin_rel_error(t, bin, n, which);
  c.fom = figure_of_merit(c.R, seconds);
  c.r_ok = c.scored && c.R < kMaxRelError;
  // VOV from the power sums about the origin, moved to the mean.
  if (n > 1) {
    const double m = s.sum / dn;
    const PowerSums& p = t.power_sums(bin);
    const double c2 = s.sum2 - dn * m * m;
    const double c4 = p.sum4[w] - 4 * m * p.sum3[w] + 6 * m * m * s.sum2 - 3 * dn * m * m * m * m;
    c.vov = c2 > 0 ? std::max(0.0, c4 / (c2 * c2) - 1 / dn) : 0;
  }
  c.vov_ok = c.scored && c.vov < kMaxVov;
  // Hill's estimate of the tail index over the largest positive scores.
  std::vector<double> top = t.largest(bin, which);
  std::erase_if(top, [](double x) { return !(x > 0); });
  std::sort(top.begin(), top.end(), std::greater<>());
  if (n < kMinTailHistories) {
    c.tail_slope = 0;  // not judged
  } else if (top.size() > kMinTailPoints) {
    const std::size_t k = top.size() - 1;
    double logs = 0;
    for (std::size_t i = 0; i < k; ++i)
      logs += std::log(top[i] / top[k]);
    c.tail_points = static_cast<int>(k);
    c.tail_slope =
        logs > 0 ? std::min(kMaxTailSlope, 1 + static_cast<double>(k) / logs) : kMaxTailSlope;
  } else if (bin >= TallyArray::kTailBins) {
    c.tail_slope = kMaxTailSlope;  // past the bins whose scores are kept: not judged
  }
  c.tail_ok = n < kMinTailHistories || c.tail_slope >= kMinTailSlope;
  // Trends over the snapshots in the second half (and the end itself), of the per-history
  // R (bin_rel_error).
  std::vector<double> ln_n, ln_r, ln_fom;
  const auto point = [&](double hist, double r, double sec) {
    if (!(r > 0) || !(sec > 0)) return;
    ln_n.push_back(std::log(hist));
    ln_r.push_back(std::log(r));
    ln_fom.push_back(-2 * std::log(r) - std::log(sec));
  };
  for (std::size_t i = 0; i < history.size(); ++i)
    if (2 * history.histories(i) >= n && history.histories(i) < n)
      point(static_cast<double>(history.histories(i)), history.rel_error(i, bin, which),
            history.seconds(i));
  point(dn, bin_rel_error(t, bin, n, which, true), traced_seconds);
  c.trend_points = static_cast<int>(ln_n.size());
  if (c.trends_judged()) {
    c.r_decline = fitted_slope(ln_n, ln_r);
    c.fom_trend = fitted_slope(ln_n, ln_fom);
  }
  c.r_decline_ok = c.r_decline >= -0.75 && c.r_decline <= -0.25;
  c.fom_trend_ok = std::fabs(c.fom_trend) <= 0.5;
  // An exact result: every history scored the same (a detector lit only through point-like
  // lights' direct light and mirror images, which draw no random number), so its variance is
  // round-off alone. A Monte Carlo score spreads by its own size from history to history;
  // one whose spread is below kExactSpread of the mean (or, for dE, of E) is a constant, and
  // its VOV, tail and trends are those of round-off: nothing to converge.
  const double spread = s.standard_error(n) * std::sqrt(dn);
  const double scale =
      which == Checked::dE
          ? std::max(std::fabs(c.mean), std::fabs(t.mean(bin, t.channel(Checked::E), n)))
          : std::fabs(c.mean);
  c.exact = c.scored && n > 0 && spread <= kExactSpread * scale;
  if (c.exact) {
    c.trend_points = 0;
    c.tail_ok = c.vov_ok = c.r_ok = true;
    c.tail_slope = kMaxTailSlope;
  }
  const bool trends_ok = !c.trends_judged() || (c.r_decline_ok && c.fom_trend_ok);
  if (which == Checked::dE) {
    // dE = 0 in every history: nothing to check. Else R's size is not a criterion.
    c.passed = !c.scored || (c.vov_ok && c.tail_ok && trends_ok);
    return c;
  }
  c.passed = c.scored && c.r_ok && c.vov_ok && c.tail_ok && trends_ok;
  return c;
}

}  // namespace stokeslux
