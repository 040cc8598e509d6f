#include "run/progress_reporter.h"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace stokeslux {

ProgressReporter::ProgressReporter(std::string label, std::FILE* out)
    : label_(std::move(label)), out_(out), tty_(::isatty(::fileno(out)) != 0) {}

void ProgressReporter::operator()(const Progress& p) {
  const bool bounded = p.total < (std::uint64_t(1) << 53);
  if (!tty_ && p.elapsed - last_print_ < 5) return;
  last_print_ = p.elapsed;
  // The fraction done by whichever stopping rule is nearest.
  double frac = bounded && p.total ? double(p.done) / double(p.total) : 0;
  if (p.target_rel_error > 0 && p.rel_error > 0 && std::isfinite(p.rel_error))
    frac = std::max(frac, std::min(1.0, std::pow(p.target_rel_error / p.rel_error, 2)));
  if (p.time_limit > 0) frac = std::max(frac, std::min(1.0, p.elapsed / p.time_limit));
  const double left = frac > 0 ? p.elapsed * (1 - frac) / frac : 0;
  std::string line = fmt::format("{}{:3.0f}% {}", label_, 100 * frac, p.done);
  if (bounded) line += fmt::format("/{}", p.total);
  if (!p.label.empty())
    line = fmt::format("{}camera {}: {:3.0f}% {}/{} {}", label_, p.label, 100 * frac, p.done,
                       p.total, p.unit);
  else if (std::isnan(p.rel_error))
    line += " histories";  // the first round not yet merged
  else if (std::isfinite(p.rel_error))
    line += fmt::format(" histories, max rel. error {:.3g} %", 100 * p.rel_error);
  else
    line += " histories, a detector not yet scored";
  if (p.target_rel_error > 0) {
    line += fmt::format(" (target {:.3g} %", 100 * p.target_rel_error);
    line += p.predicted > p.done ? fmt::format(", ~{} histories to go)", p.predicted - p.done)
                                 : std::string(")");
  }
  line += fmt::format(", {} elapsed, ~{} left", format_duration(p.elapsed), format_duration(left));
  if (!p.stage.empty()) line = fmt::format("{}{}: {}", label_, p.stage, line.substr(label_.size()));
  if (tty_) {
    fmt::print(out_, "\r{:<110}", line);
    drawn_ = true;
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
}

void ProgressReporter::finish() {
  if (tty_ && drawn_) fmt::print(out_, "\n");
  drawn_ = false;
}

}  // namespace stokeslux
